# C++ tests of the filters, in one VTK-style test driver. The variables _data, _baseline, _temp
# and MESHSKELETON_SHARED_DATA_DIR come from Testing/CMakeLists.txt.
set(_cxx_tests
  TestOFFReader
  TestMeshPreparation
  TestMeshGeodesicDistance
  TestMDSEmbedding
  TestMeshSkeleton
  TestMeshSkeletonProxy
  TestMeshRepair
  TestSkeletonRendering
  TestMeshRendering)
set(_cxx_test_sources)
foreach (_test IN LISTS _cxx_tests)
  list(APPEND _cxx_test_sources "${_test}.cxx")
endforeach ()
create_test_sourcelist(_driver_sources MeshSkeletonCxxTests.cxx ${_cxx_test_sources})
add_executable(MeshSkeletonCxxTests ${_driver_sources})
target_link_libraries(MeshSkeletonCxxTests PRIVATE
  MeshSkeleton::Filters
  MeshSkeletonCore
  MeshSkeletonTestShapes
  MeshSkeletonView
  VTK::IOImage
  VTK::CommonComputationalGeometry
  VTK::CommonTransforms
  VTK::FiltersGeneral
  VTK::FiltersSources
  VTK::InteractionStyle
  VTK::RenderingCore
  VTK::RenderingOpenGL2
  VTK::TestingRendering)
vtk_module_autoinit(TARGETS MeshSkeletonCxxTests MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle)

add_test(NAME MeshSkeleton.OFFReader
  COMMAND MeshSkeletonCxxTests TestOFFReader "${_data}" "${_temp}")
add_test(NAME MeshSkeleton.MeshPreparation COMMAND MeshSkeletonCxxTests TestMeshPreparation)
add_test(NAME MeshSkeleton.MeshGeodesicDistance COMMAND MeshSkeletonCxxTests TestMeshGeodesicDistance)
add_test(NAME MeshSkeleton.MDSEmbedding COMMAND MeshSkeletonCxxTests TestMDSEmbedding)
add_test(NAME MeshSkeleton.MeshSkeleton COMMAND MeshSkeletonCxxTests TestMeshSkeleton)
add_test(NAME MeshSkeleton.MeshSkeletonProxy COMMAND MeshSkeletonCxxTests TestMeshSkeletonProxy)
add_test(NAME MeshSkeleton.MeshRepair COMMAND MeshSkeletonCxxTests TestMeshRepair)
# Baseline images of the skeleton over its mesh: a synthetic shape, and CGAL's dino (extracted
# from the libcgal-demo package at test time).
add_test(NAME MeshSkeleton.SkeletonRendering.Synthetic
  COMMAND MeshSkeletonCxxTests TestSkeletonRendering synthetic "${_temp}"
    -V "${_baseline}/TestSkeletonRendering-synthetic.png" -T "${_temp}")
add_test(NAME MeshSkeleton.SkeletonRendering.BoxAnimal
  COMMAND MeshSkeletonCxxTests TestSkeletonRendering box-animal "${_temp}"
    -V "${_baseline}/TestSkeletonRendering-box-animal.png" -T "${_temp}")
add_test(NAME MeshSkeleton.ExtractCGALDino
  COMMAND "${CMAKE_COMMAND}" -E chdir "${_temp}" "${CMAKE_COMMAND}" -E tar xzf
    /usr/share/doc/libcgal-demo/data.tar.gz data/meshes/dino.off)
# cmake's tar deadlocks (a futex, at once) with the sanitizer runtime that scripts/sanitize.sh
# preloads for the uninstrumented interpreters; it runs no project code, so it goes without.
set_tests_properties(MeshSkeleton.ExtractCGALDino PROPERTIES FIXTURES_SETUP cgal_dino
  ENVIRONMENT "LD_PRELOAD=")
add_test(NAME MeshSkeleton.SkeletonRendering.Dino
  COMMAND MeshSkeletonCxxTests TestSkeletonRendering "${_temp}/data/meshes/dino.off" "${_temp}"
    -V "${_baseline}/TestSkeletonRendering-dino.png" -T "${_temp}")
set_tests_properties(MeshSkeleton.SkeletonRendering.Dino PROPERTIES FIXTURES_REQUIRED cgal_dino)
# Princeton benchmark models from ../shared (skipped without it, failed under CI=true): a bird
# (thin, flat wings and tail) and a humanoid (legs meeting the core at the pelvis).
foreach (_model IN ITEMS "Bird;245" "Humanoid;1")
  list(GET _model 0 _name)
  list(GET _model 1 _id)
  string(TOLOWER "${_name}" _lower)
  add_test(NAME MeshSkeleton.SkeletonRendering.${_name}
    COMMAND MeshSkeletonCxxTests TestSkeletonRendering
      "${MESHSKELETON_SHARED_DATA_DIR}/seg_benchmark/off/${_id}.off" "${_temp}"
      -V "${_baseline}/TestSkeletonRendering-${_lower}.png" -T "${_temp}")
endforeach ()
set_tests_properties(MeshSkeleton.SkeletonRendering.Synthetic MeshSkeleton.SkeletonRendering.Dino
  MeshSkeleton.SkeletonRendering.BoxAnimal MeshSkeleton.SkeletonRendering.Bird
  MeshSkeleton.SkeletonRendering.Humanoid PROPERTIES SKIP_RETURN_CODE 125 LABELS Rendering RESOURCE_LOCK xdisplay)
add_test(NAME MeshSkeleton.MeshRendering
  COMMAND MeshSkeletonCxxTests TestMeshRendering "${_data}"
    -V "${_baseline}/TestMeshRendering.png" -T "${_temp}")
set_tests_properties(MeshSkeleton.MeshRendering PROPERTIES SKIP_RETURN_CODE 125 LABELS Rendering
  RESOURCE_LOCK xdisplay)

