# MeshSkeleton's tests. Run them with `xvfb-run -a ctest` on a VTK built for GLX only (as Debian's
# is): the image tests need an X display there and are skipped (code 125) without one.
if (DEFINED _vtk_build_test)
  # Inside a VTK source tree (remote module) the tests are not wired into VTK's test system.
  return ()
endif ()

set(MESHSKELETON_SHARED_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH
  "The shared real meshes (Princeton benchmark, TOSCA, broken files); read in place, never copied")
set(_data "${CMAKE_CURRENT_SOURCE_DIR}/Data")
set(_baseline "${CMAKE_CURRENT_SOURCE_DIR}/Data/Baseline")
set(_temp "${CMAKE_CURRENT_BINARY_DIR}/Temporary")
file(MAKE_DIRECTORY "${_temp}")

# How images are rendered, read from VTK's own configuration: "x11" (GLX, needs a display, e.g.
# Xvfb) or "offscreen" (OSMesa or EGL). scripts/test reads this file to decide on xvfb-run.
find_file(_meshskeleton_gl_configure vtkRenderingOpenGLConfigure.h
  PATHS ${VTK_PREFIX_PATH}/include ${ParaView_PREFIX_PATH}/include
  PATH_SUFFIXES "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}"
    "vtk-${VTK_VERSION_MAJOR}.${VTK_VERSION_MINOR}"
  NO_CACHE)
set(_render_mode "x11")
if (_meshskeleton_gl_configure)
  file(STRINGS "${_meshskeleton_gl_configure}" _offscreen_defines
    REGEX "^#define VTK_OPENGL_HAS_(OSMESA|EGL)")
  if (_offscreen_defines)
    set(_render_mode "offscreen")
  endif ()
endif ()
file(WRITE "${CMAKE_BINARY_DIR}/MeshSkeletonRendering.txt" "${_render_mode}\n")
message(STATUS "MeshSkeleton image tests render: ${_render_mode}")

add_subdirectory(Support)
add_subdirectory(Core)
add_subdirectory(Cxx)
add_subdirectory(Fuzz)

# ---- Python: the package in /usr/bin/python3, the plugin in pvbatch -------------------------
if (MESHSKELETON_WRAP_PYTHON)
  add_test(NAME MeshSkeleton.PythonImport
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestPythonImport.py" "${_data}")
  set_tests_properties(MeshSkeleton.PythonImport PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${MESHSKELETON_PYTHON_DESTINATION}")
  # A broken vtkPolyData from Python: a VTK error and empty outputs, never a dead interpreter.
  add_test(NAME MeshSkeleton.PythonBadPolyData
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestBadPolyData.py")
  set_tests_properties(MeshSkeleton.PythonBadPolyData PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${MESHSKELETON_PYTHON_DESTINATION}")
  add_test(NAME MeshSkeleton.PythonMDSEmbedding
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestMDSEmbedding.py"
      "${MESHSKELETON_SHARED_DATA_DIR}")
  set_tests_properties(MeshSkeleton.PythonMDSEmbedding PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${MESHSKELETON_PYTHON_DESTINATION}"
    SKIP_RETURN_CODE 125)
  add_test(NAME MeshSkeleton.PythonPoseSkeletons
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestPoseSkeletons.py"
      "${MESHSKELETON_SHARED_DATA_DIR}")
  set_tests_properties(MeshSkeleton.PythonPoseSkeletons PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${MESHSKELETON_PYTHON_DESTINATION}"
    SKIP_RETURN_CODE 125)
endif ()

if (MESHSKELETON_BUILD_PLUGIN)
  find_program(MESHSKELETON_PVBATCH pvbatch HINTS "${ParaView_PREFIX_PATH}/bin")
  set(_plugin_dir "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/paraview-5.11/plugins/MeshSkeleton")
  if (MESHSKELETON_PVBATCH)
    add_test(NAME MeshSkeleton.PluginLoad
      COMMAND "${MESHSKELETON_PVBATCH}" --force-offscreen-rendering
        "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestPluginLoad.py" "${_data}"
        "${_plugin_dir}/MeshSkeleton.so")
    add_test(NAME MeshSkeleton.PluginPath
      COMMAND "${MESHSKELETON_PVBATCH}" --force-offscreen-rendering
        "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestPluginLoad.py" "${_data}")
    set_tests_properties(MeshSkeleton.PluginPath PROPERTIES ENVIRONMENT "PV_PLUGIN_PATH=${_plugin_dir}")
    # The proxies' defaults and ranges against freshly constructed filters of the Python package.
    if (MESHSKELETON_WRAP_PYTHON)
      add_test(NAME MeshSkeleton.PluginDefaults
        COMMAND "${MESHSKELETON_PVBATCH}" --force-offscreen-rendering
          "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestPluginDefaults.py" "${_plugin_dir}/MeshSkeleton.so")
      set_tests_properties(MeshSkeleton.PluginDefaults PROPERTIES
        ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${MESHSKELETON_PYTHON_DESTINATION}")
    endif ()
    add_test(NAME MeshSkeleton.SkeletonPlugin
      COMMAND "${MESHSKELETON_PVBATCH}" --force-offscreen-rendering
        "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestSkeletonPlugin.py" "${_temp}/data/meshes/dino.off"
        "${_plugin_dir}/MeshSkeleton.so" "${_temp}")
    # It shows its outputs in render views, so it needs the display like the image tests. It runs
    # alone (RUN_SERIAL). Its occasional "bad X server connection" came from Xvfb resetting when
    # the last other client disconnected: scripts/build-and-test.sh starts Xvfb with -noreset.
    set_tests_properties(MeshSkeleton.SkeletonPlugin PROPERTIES SKIP_RETURN_CODE 125
      LABELS Rendering RESOURCE_LOCK xdisplay RUN_SERIAL TRUE FIXTURES_REQUIRED cgal_dino)
  endif ()
endif ()

# ---- The plugin in the real paraview GUI (Testing/GUI): a recorded test, a baseline image -----
if (MESHSKELETON_BUILD_PLUGIN)
  find_program(MESHSKELETON_PARAVIEW paraview HINTS "${ParaView_PREFIX_PATH}/bin")
  if (MESHSKELETON_PARAVIEW)
    add_test(NAME MeshSkeleton.PluginGUI
      COMMAND "${CMAKE_COMMAND}" "-DPARAVIEW=${MESHSKELETON_PARAVIEW}"
        "-DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/GUI/MeshSkeletonGUI.xml"
        "-DDATA=${_temp}/data/meshes/dino.off" "-DBASELINE=${_baseline}/TestPluginGUI.png"
        "-DTEST_DIR=${_temp}/gui" "-DPLUGIN_DIR=${_plugin_dir}"
        -P "${CMAKE_CURRENT_SOURCE_DIR}/GUI/RunGUITest.cmake")
    set_tests_properties(MeshSkeleton.PluginGUI PROPERTIES FIXTURES_REQUIRED cgal_dino
      SKIP_REGULAR_EXPRESSION "SKIPPED:" LABELS Rendering RESOURCE_LOCK xdisplay RUN_SERIAL TRUE)
  endif ()
endif ()

# ---- The command line tool's exit statuses and messages ---------------------------------------
set(_tool "$<TARGET_FILE:mesh-skeleton>")
function (meshskeleton_tool_test name status)
  cmake_parse_arguments(PARSE_ARGV 2 _arg "" "STDOUT;STDERR;UNCHANGED;REQUIRES" "ARGS")
  set(_defines "-DEXPECTED_STATUS=${status}")
  if (DEFINED _arg_STDOUT)
    list(APPEND _defines "-DEXPECTED_STDOUT=${_arg_STDOUT}")
  endif ()
  if (DEFINED _arg_STDERR)
    list(APPEND _defines "-DEXPECTED_STDERR=${_arg_STDERR}")
  endif ()
  if (DEFINED _arg_UNCHANGED)
    list(APPEND _defines "-DUNCHANGED_FILE=${_arg_UNCHANGED}" "-DUNCHANGED_CONTENT=keep me")
  endif ()
  if (DEFINED _arg_REQUIRES)
    list(APPEND _defines "-DREQUIRES_FILE=${_arg_REQUIRES}")
  endif ()
  string(REPLACE ";" " " _command "${_tool};${_arg_ARGS}")
  add_test(NAME "MeshSkeleton.Tool.${name}"
    COMMAND "${CMAKE_COMMAND}" "-DCOMMAND=${_command}" ${_defines}
      -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckCommand.cmake")
  set_tests_properties("MeshSkeleton.Tool.${name}" PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:")
endfunction ()

meshskeleton_tool_test(Help 0 ARGS --help
  STDOUT "usage: mesh-skeleton INPUT.*--json.*--prepared.*--force.*exit status")
meshskeleton_tool_test(Report 0 ARGS "${_data}/cube-awkward.off" --report-only
  STDOUT "vertices +8.*faces +12.*genus +0.*No skeleton computed \\(--report-only\\)")
meshskeleton_tool_test(Json 0 ARGS "${_data}/cube-awkward.off" --json --report-only
  STDOUT "^{\"input\": \"[^\"]*cube-awkward.off\", \"vertices\": 8, \"faces\": 12, \"components\": 1, \"boundary_loops\": 0, .*\"genus\": 0, .*\"skeleton\": false, \"seconds\": [0-9.e-]+}\n$")
meshskeleton_tool_test(UnknownOption 2 ARGS "${_data}/cube-awkward.off" --frobnicate
  STDERR "unknown option '--frobnicate'")
meshskeleton_tool_test(NoInput 2 ARGS --json STDERR "no input file")
meshskeleton_tool_test(MissingValue 2 ARGS "${_data}/cube-awkward.off" --merge-tolerance
  STDERR "needs a value")
meshskeleton_tool_test(BadTolerance 2 ARGS "${_data}/cube-awkward.off" --merge-tolerance abc
  STDERR "needs a number")
meshskeleton_tool_test(MissingFile 1 ARGS "${_temp}/no-such-mesh.off" STDERR "^mesh-skeleton: Cannot open")
meshskeleton_tool_test(UnsupportedFormat 1 ARGS "${_data}/cube-awkward.xyz"
  STDERR "unsupported format")
meshskeleton_tool_test(BrokenFile 1 ARGS "${_data}/bad-index.off"
  STDERR "^mesh-skeleton: [^\n]*bad-index.off, line 9: vertex index 4 is out of range \\[0, 4\\)\\.\n$")
# A box's branches are its corners, too thin for node rings: each is kept as a stub, not dropped.
meshskeleton_tool_test(BoxSkeleton 0
  ARGS "${_data}/cube-awkward.off" --json -o "${_temp}/box-skeleton.vtp" --force
  STDOUT "\"skeleton\": true, .*\"ends\": [2-8], .*\"inside_fraction\": (1|0\\.99)")
meshskeleton_tool_test(ReportOnlyConflicts 2
  ARGS "${_data}/cube-awkward.off" --report-only -o "${_temp}/skeleton.vtp"
  STDERR "cannot be combined")
meshskeleton_tool_test(BadGeodesic 2 ARGS "${_data}/cube-awkward.off" --geodesic fast
  STDERR "heat, fastmarching, exact or dijkstra")
meshskeleton_tool_test(BadLandmarks 2 ARGS "${_data}/cube-awkward.off" --landmarks 2
  STDERR "needs an integer in \\[4, 4096\\]")

# The skeleton of a synthetic five-limbed shape, generated at test time (no mesh is stored here).
add_test(NAME MeshSkeleton.Tool.GenerateStar
  COMMAND WriteArticulatedShape 5 joint 60 3000 "${_temp}/star5.off")
set_tests_properties(MeshSkeleton.Tool.GenerateStar PROPERTIES FIXTURES_SETUP star5)
meshskeleton_tool_test(Skeleton 0
  ARGS "${_temp}/star5.off" --json --force -o "${_temp}/star5-skeleton.vtp"
    --segmentation "${_temp}/star5-segmentation.vtp"
  STDOUT "\"skeleton\": true, \"feature_points\": 5, \"branches\": 5, .*\"ends\": 5, .*\"stage_seconds\": {\"preparation\": [0-9.e-]+, \"geodesic\".*}, \"warnings\": \\[\\], \"seconds\"")
# The same skeleton with fast-marching geodesics in every stage.
meshskeleton_tool_test(SkeletonFastMarching 0
  ARGS "${_temp}/star5.off" --json --force --geodesic fastmarching
    -o "${_temp}/star5-skeleton-fastmarching.vtp"
  STDOUT "\"skeleton\": true, \"feature_points\": 5, \"branches\": 5, .*\"ends\": 5")
# vtkMeshSkeleton on the star split across 2 MPI ranks: rank 0 gathers it and computes.
find_program(MESHSKELETON_MPIEXEC NAMES mpiexec mpirun)
if (MESHSKELETON_WRAP_PYTHON AND MESHSKELETON_PVBATCH AND MESHSKELETON_MPIEXEC)
  add_test(NAME MeshSkeleton.PythonDistributedSkeleton
    COMMAND "${MESHSKELETON_MPIEXEC}" -np 2 "${MESHSKELETON_PVBATCH}" --symmetric
      "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestDistributedSkeleton.py" "${_temp}/star5.off")
  # Open MPI refuses root unless told (CI runs as root); other MPIs ignore these.
  set_tests_properties(MeshSkeleton.PythonDistributedSkeleton PROPERTIES FIXTURES_REQUIRED star5
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${MESHSKELETON_PYTHON_DESTINATION};OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endif ()
meshskeleton_tool_test(SkeletonPicture 0
  ARGS "${_temp}/star5.off" --force --png "${_temp}/star5.png"
  STDOUT "wrote +[^\n]*star5.png")
# The skeleton in the other tools' formats, by extension and by --format.
meshskeleton_tool_test(SkeletonSWC 0 ARGS "${_temp}/star5.off" --force -o "${_temp}/star5-tool.swc"
  STDOUT "wrote +[^\n]*star5-tool.swc")
meshskeleton_tool_test(SkeletonFormatCSV 0
  ARGS "${_temp}/star5.off" --force --format csv -o "${_temp}/star5-tool.txt"
  STDOUT "wrote +[^\n]*star5-tool.txt")
meshskeleton_tool_test(BadFormat 2 ARGS "${_data}/cube-awkward.off" --format obj
  STDERR "--format takes vtp, swc, tgf, json or csv, not 'obj'")
# Bad and awkward inputs (issue 17), each made by the test: exit status, one line, bounded memory.
add_test(NAME MeshSkeleton.Tool.BadInputs
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestBadInputs.py" "${_tool}"
    "${_temp}/bad-inputs" "${_temp}/star5.off")
# A 100-gon prism, squat and tall (issue 17, item 8), made by the test.
add_test(NAME MeshSkeleton.Tool.Prism
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestPrismSkeleton.py"
    "${_tool}" "${_temp}/prism")
# A mesh of over 2 MB restarts the tool in transparent huge pages: the same skeleton as without.
add_test(NAME MeshSkeleton.Tool.GenerateLargeStar
  COMMAND WriteArticulatedShape 5 joint 60 40000 "${_temp}/star5-40k.off")
set_tests_properties(MeshSkeleton.Tool.GenerateLargeStar PROPERTIES FIXTURES_SETUP star5-40k)
add_test(NAME MeshSkeleton.Tool.HugePageRestart
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestHugePageRestart.py"
    "${_tool}" "${_temp}/star5-40k.off" "${_temp}/huge-page-restart")
set_tests_properties(MeshSkeleton.Tool.HugePageRestart PROPERTIES FIXTURES_REQUIRED star5-40k)
# A write that fails late in the run leaves none of its outputs and every existing file as it was.
add_test(NAME MeshSkeleton.Tool.OutputsTogether
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestOutputsTogether.py"
    "${_tool}" "${_temp}/outputs-together" "${_temp}/star5.off")
set_tests_properties(MeshSkeleton.Tool.Skeleton MeshSkeleton.Tool.SkeletonFastMarching
  MeshSkeleton.Tool.SkeletonPicture MeshSkeleton.Tool.SkeletonSWC MeshSkeleton.Tool.SkeletonFormatCSV
  MeshSkeleton.Tool.BadInputs MeshSkeleton.Tool.OutputsTogether PROPERTIES FIXTURES_REQUIRED star5)
# Without a display on a GLX-only VTK the picture cannot be made: skipped, not passed.
set_tests_properties(MeshSkeleton.Tool.SkeletonPicture PROPERTIES
  SKIP_REGULAR_EXPRESSION "SKIPPED:;needs an X display" LABELS Rendering RESOURCE_LOCK xdisplay)
# The repair on generated meshes: a box-built animal (a soup of 8-vertex boxes), a star with
# holes, one decimated to 150 vertices and a coarse sphere whose holes touch at a vertex.
foreach (_shape IN ITEMS box-animal holed low-poly pinched-holes)
  add_test(NAME MeshSkeleton.Tool.Generate-${_shape}
    COMMAND WriteRepairShape ${_shape} "${_temp}/repair-${_shape}.off")
  set_tests_properties(MeshSkeleton.Tool.Generate-${_shape} PROPERTIES FIXTURES_SETUP repair-${_shape})
endforeach ()
meshskeleton_tool_test(RepairWrap 0 ARGS "${_temp}/repair-box-animal.off" --json
  STDOUT "\"components\": 11, .*\"repair\": {\"mode\": \"auto\", \"done\": \"wrap\", .*\"ends\": 6, .*\"warnings\": \\[\\]")
meshskeleton_tool_test(RepairOff 1 ARGS "${_temp}/repair-box-animal.off" --json --repair off
  STDERR "no skeleton: Component [0-9]+ has 8 vertices, fewer than MinimumComponentVertices")
meshskeleton_tool_test(RepairFillHoles 0
  ARGS "${_temp}/repair-holed.off" --json --repair fill-holes
  STDOUT "\"boundary_loops\": 6, .*\"done\": \"fill-holes\", \"filled_holes\": 6, \"open_boundary_loops\": 0, .*\"ends\": 5, .*\"warnings\": \\[\\]")
meshskeleton_tool_test(RepairLowPoly 0 ARGS "${_temp}/repair-low-poly.off" --json
  STDOUT "\"done\": \"refine\", .*\"ends\": 5,")
set_tests_properties(MeshSkeleton.Tool.RepairWrap MeshSkeleton.Tool.RepairOff
  PROPERTIES FIXTURES_REQUIRED repair-box-animal)
set_tests_properties(MeshSkeleton.Tool.RepairFillHoles PROPERTIES FIXTURES_REQUIRED repair-holed)
set_tests_properties(MeshSkeleton.Tool.RepairLowPoly PROPERTIES FIXTURES_REQUIRED repair-low-poly)
# A tiny open patch (a twisted quad: its rim is not planar and spans it) has no skeleton, and the
# one line says what it is, not only that it is small.
file(WRITE "${_temp}/open-patch.off" "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0.5\n0 1 0\n3 0 1 2\n3 0 2 3\n")
meshskeleton_tool_test(OpenPatch 1 ARGS "${_temp}/open-patch.off"
  STDERR "open-patch.off: no skeleton: The mesh is an open patch of 4 vertices: a sheet, with no inside for a curve skeleton[^;]*neither a hole nor a planar cut[^;]*: no skeleton\\.")
meshskeleton_tool_test(BadRepair 2 ARGS "${_data}/cube-awkward.off" --repair fix
  STDERR "off, fill-holes, wrap or auto")
file(WRITE "${_temp}/existing.vtp" "keep me")
meshskeleton_tool_test(KeepsExistingOutput 2
  ARGS "${_data}/cube-awkward.off" --prepared "${_temp}/existing.vtp"
  STDERR "exists; pass --force" UNCHANGED "${_temp}/existing.vtp")
# CSV writes the edges beside the nodes: an existing edges file is kept too, without --force.
file(WRITE "${_temp}/kept-edges.csv" "keep me")
meshskeleton_tool_test(KeepsExistingEdges 2 ARGS "${_data}/cube-awkward.off" -o "${_temp}/kept.csv"
  STDERR "kept-edges.csv' exists. pass --force" UNCHANGED "${_temp}/kept-edges.csv")
meshskeleton_tool_test(WritesPrepared 0
  ARGS "${_data}/cube-awkward.off" --report-only --prepared "${_temp}/prepared-cube.vtp" --force)
# The header of ../shared's broken/OutOfMemory.off, written here so that a plain clone runs it.
file(WRITE "${_temp}/out-of-memory.off" "OFF\n353535235358 3535 0\n0 0 0\n")
meshskeleton_tool_test(OutOfMemoryFile 1 ARGS "${_temp}/out-of-memory.off"
  STDERR "exceeds the supported maximum")
# An open surface as it is, and repaired: filled, it is a sphere, whose skeleton is one node.
meshskeleton_tool_test(OpenSurface 0 ARGS "${_temp}/repair-pinched-holes.off" --json --repair off
  STDOUT "\"boundary_loops\": 1, .*\"skeleton\": true, .*\"warnings\": \\[\"The mesh has 1 boundary loop")
meshskeleton_tool_test(OpenSurfaceRepaired 0 ARGS "${_temp}/repair-pinched-holes.off" --json
  STDOUT "\"done\": \"fill-holes\\+refine\", \"filled_holes\": 1, \"open_boundary_loops\": 0, .*\"skeleton_points\": 1, \"skeleton_lines\": 0, \"ends\": 1, .*\"warnings\": \\[\\]")
set_tests_properties(MeshSkeleton.Tool.OpenSurface MeshSkeleton.Tool.OpenSurfaceRepaired
  PROPERTIES FIXTURES_REQUIRED repair-pinched-holes)

# ---- C++ users: install, find_package(MeshSkeleton), build and run the example ------------
add_test(NAME MeshSkeleton.FindPackage
  COMMAND "${CMAKE_COMMAND}" "-DBUILD_DIR=${CMAKE_BINARY_DIR}" "-DSOURCE_DIR=${CMAKE_SOURCE_DIR}"
    "-DWORK_DIR=${_temp}/find-package" "-DMESH=${_data}/cube-awkward.off"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckFindPackage.cmake")
set_tests_properties(MeshSkeleton.FindPackage PROPERTIES RUN_SERIAL ON)

# ---- The skeleton writers and the convenience layer, read back by the tests' own parsers -----
if (MESHSKELETON_WRAP_PYTHON)
  add_test(NAME MeshSkeleton.PythonSkeletonWriters
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestSkeletonWriters.py"
      "${_temp}/star5.off" "${_temp}")
  add_test(NAME MeshSkeleton.PythonConvenience
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Python/TestConvenience.py"
      "${_temp}/data/meshes/dino.off" "${_temp}")
  set_tests_properties(MeshSkeleton.PythonSkeletonWriters MeshSkeleton.PythonConvenience
    PROPERTIES ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${MESHSKELETON_PYTHON_DESTINATION}")
  set_tests_properties(MeshSkeleton.PythonSkeletonWriters PROPERTIES FIXTURES_REQUIRED star5)
  set_tests_properties(MeshSkeleton.PythonConvenience PROPERTIES FIXTURES_REQUIRED cgal_dino)
endif ()

# ---- The Python example --------------------------------------------------------------------
if (MESHSKELETON_WRAP_PYTHON)
  add_test(NAME MeshSkeleton.PythonExample
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/Examples/Python/prepare_mesh.py"
      "${_data}/cube-awkward.off")
  set_tests_properties(MeshSkeleton.PythonExample PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${MESHSKELETON_PYTHON_DESTINATION}"
    PASS_REGULAR_EXPRESSION "^8 vertices, 12 triangles, 1 component\\(s\\), genus 0")
endif ()
# The convenience-layer example on CGAL's dino; the ParaView example with the default look; the
# README's gallery script (a smoke test: it renders into the build tree, no baseline).
if (MESHSKELETON_WRAP_PYTHON)
  add_test(NAME MeshSkeleton.PythonSkeletonizeExample
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/Examples/Python/skeletonize.py"
      "${_temp}/data/meshes/dino.off" "${_temp}/example-dino")
  set_tests_properties(MeshSkeleton.PythonSkeletonizeExample PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${MESHSKELETON_PYTHON_DESTINATION}"
    FIXTURES_REQUIRED cgal_dino
    PASS_REGULAR_EXPRESSION "<Skeleton: [0-9]+ nodes, [0-9]+ edges.*wrote [^\n]*example-dino.csv")
  add_test(NAME MeshSkeleton.Gallery
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_SOURCE_DIR}/scripts/render-gallery.py"
      "${CMAKE_BINARY_DIR}" "${_temp}/gallery")
  set_tests_properties(MeshSkeleton.Gallery PROPERTIES SKIP_RETURN_CODE 125 LABELS Rendering
    RESOURCE_LOCK xdisplay)
  if (MESHSKELETON_BUILD_PLUGIN AND MESHSKELETON_PVBATCH)
    add_test(NAME MeshSkeleton.ParaViewLookExample
      COMMAND "${MESHSKELETON_PVBATCH}" "${CMAKE_SOURCE_DIR}/Examples/ParaView/skeleton_look.py"
        "${_plugin_dir}/MeshSkeleton.so" "${_temp}/data/meshes/dino.off" "${_temp}/paraview-look.png")
    set_tests_properties(MeshSkeleton.ParaViewLookExample PROPERTIES
      ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${MESHSKELETON_PYTHON_DESTINATION}"
      FIXTURES_REQUIRED cgal_dino PASS_REGULAR_EXPRESSION "wrote [^\n]*paraview-look.png"
      SKIP_REGULAR_EXPRESSION "SKIPPED:" LABELS Rendering RESOURCE_LOCK xdisplay)
  endif ()
endif ()
add_subdirectory(Benchmarks)
add_subdirectory(Batch)

# ---- The tree as a VTK remote module: another project's vtk_module_build adds our top level --
add_test(NAME MeshSkeleton.AsVTKModule
  COMMAND "${CMAKE_COMMAND}" "-DSOURCE_DIR=${CMAKE_SOURCE_DIR}" "-DWORK_DIR=${_temp}/as-module"
    "-DMESH=${_data}/cube-awkward.off" -P "${CMAKE_CURRENT_SOURCE_DIR}/CheckModuleBuild.cmake")
set_tests_properties(MeshSkeleton.AsVTKModule PROPERTIES RUN_SERIAL ON)
