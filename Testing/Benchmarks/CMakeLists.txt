# Benchmarks print figures (accuracy, seconds, peak memory); they assert nothing and are not ctest
# tests. Run them from build/bin, e.g. `build/bin/BenchmarkGeodesics ico5 ico6 ico7 plane100k`.
foreach (_benchmark IN ITEMS BenchmarkGeodesics BenchmarkMDS)
  add_executable(${_benchmark} ${_benchmark}.cxx)
  target_link_libraries(${_benchmark} PRIVATE MeshSkeletonTestSupport)
endforeach ()
foreach (_benchmark IN ITEMS BenchmarkSegmentation BenchmarkSkeleton)
  add_executable(${_benchmark} ${_benchmark}.cxx)
  target_link_libraries(${_benchmark} PRIVATE MeshSkeletonTestShapes)
endforeach ()
# --write: the skeleton benchmark writes its outputs as .vtp.
target_link_libraries(BenchmarkSkeleton PRIVATE VTK::IOXML)
