# The fuzz harnesses (issue 17): the OFF parser, the format-dispatching parser, and the pipeline
# on small meshes. Every build replays their seed corpora and regression files (Corpus/<harness>,
# Regressions/<harness>: each input a fuzzer once crashed on) through FuzzReplay.cxx as ctests;
# scripts/fuzz.sh builds them with libFuzzer (MESHSKELETON_BUILD_FUZZERS, clang only) and fuzzes.
option(MESHSKELETON_BUILD_FUZZERS "Build the libFuzzer harnesses (clang, -fsanitize=fuzzer)" OFF)
set(_fuzz_dir "${CMAKE_CURRENT_SOURCE_DIR}")
foreach (_harness IN ITEMS OFFParser MeshFileParser Pipeline)
  if (_harness STREQUAL "Pipeline")
    set(_libraries MeshSkeletonPipeline MeshSkeletonPreparation)
  else ()
    set(_libraries MeshSkeletonIO)
  endif ()
  add_executable(FuzzReplay${_harness} Fuzz${_harness}.cxx FuzzReplay.cxx)
  target_link_libraries(FuzzReplay${_harness} PRIVATE ${_libraries})
  add_test(NAME MeshSkeleton.Fuzz.${_harness}
    COMMAND FuzzReplay${_harness} "${_fuzz_dir}/Corpus/${_harness}"
      "${_fuzz_dir}/Regressions/${_harness}")
  if (MESHSKELETON_BUILD_FUZZERS)
    add_executable(Fuzz${_harness} Fuzz${_harness}.cxx)
    target_link_libraries(Fuzz${_harness} PRIVATE ${_libraries})
    target_compile_options(Fuzz${_harness} PRIVATE -fsanitize=fuzzer)
    target_link_options(Fuzz${_harness} PRIVATE -fsanitize=fuzzer)
  endif ()
endforeach ()
