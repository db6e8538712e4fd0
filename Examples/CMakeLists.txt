# The examples build inside the MeshSkeleton tree; Examples/Cxx also builds on its own against an
# installed MeshSkeleton (find_package), which the FindPackage test checks.
add_subdirectory(Cxx)
