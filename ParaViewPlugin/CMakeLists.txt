# The ParaView plugin: client-server wrapping of MeshSkeleton::Filters (built once by the top-level
# project) and the server-manager XML that puts its classes into ParaView.
#
# The XML of the filters is written at build time by WritePluginXML from the templates *.xml.in:
# the properties that several proxies share are written once, in Properties/*.xml, and included;
# every default and range (@Name@) is the value of the filter's Get<Name>(), so that it is written
# once, in the core's parameters. Editing a template or a snippet, or a filter's default, rewrites
# the XML and rebuilds the plugin.
set(_meshskeleton_xmls "${CMAKE_CURRENT_SOURCE_DIR}/MeshSkeletonReaders.xml"
  "${CMAKE_CURRENT_SOURCE_DIR}/MeshSkeletonWriters.xml")
file(GLOB _meshskeleton_snippets CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Properties/*.xml")
foreach (_meshskeleton_name IN ITEMS MeshSkeletonFilters MeshSkeletonMDS MeshSkeletonSkeleton)
  set(_meshskeleton_xml "${CMAKE_CURRENT_BINARY_DIR}/${_meshskeleton_name}.xml")
  add_custom_command(
    OUTPUT  "${_meshskeleton_xml}"
    COMMAND WritePluginXML "${CMAKE_CURRENT_SOURCE_DIR}/${_meshskeleton_name}.xml.in"
            "${CMAKE_CURRENT_SOURCE_DIR}/Properties" "${_meshskeleton_xml}"
    DEPENDS WritePluginXML "${_meshskeleton_name}.xml.in" ${_meshskeleton_snippets}
    COMMENT "Writing ${_meshskeleton_name}.xml with the filters' defaults"
    VERBATIM)
  list(APPEND _meshskeleton_xmls "${_meshskeleton_xml}")
endforeach ()
# One target writes them, and the targets of paraview_add_plugin that read them (its XML
# processing and its documentation) wait for it: a custom command's output must not be built by
# several targets at once.
add_custom_target(MeshSkeletonPluginXML DEPENDS ${_meshskeleton_xmls})

paraview_add_plugin(MeshSkeleton
  VERSION            "${PROJECT_VERSION}"
  MODULES            MeshSkeleton::Filters
  SERVER_MANAGER_XML ${_meshskeleton_xmls})
add_dependencies(MeshSkeleton_server_manager_xml_content MeshSkeletonPluginXML)
if (TARGET MeshSkeleton_doc)
  add_dependencies(MeshSkeleton_doc MeshSkeletonPluginXML)
endif ()

# The generator calls the filters through the wrapping the plugin is built with (not installed).
add_executable(WritePluginXML WritePluginXML.cxx)
target_link_libraries(WritePluginXML PRIVATE MeshSkeleton_client_server
  ParaView::RemotingClientServerStream)
set_target_properties(WritePluginXML PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
