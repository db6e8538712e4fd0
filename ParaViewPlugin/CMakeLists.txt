# The ParaView plugin: client-server wrapping of MeshSkeleton::Filters (built once by the top-level
# project) and the server-manager XML that puts its classes into ParaView.
paraview_add_plugin(MeshSkeleton
  VERSION            "${PROJECT_VERSION}"
  MODULES            MeshSkeleton::Filters
  SERVER_MANAGER_XML MeshSkeletonReaders.xml
                     MeshSkeletonFilters.xml
                     MeshSkeletonMDS.xml
                     MeshSkeletonSkeleton.xml)
