# The PointGI ParaView plugin: the rendering module (Rendering/, VTK only) and
# the ParaView representation module (Plugin/Representation/).
paraview_add_plugin(PointGI
  VERSION "${PointGI_VERSION}"
  # The representation and its GI pass run where the rendering happens: on the
  # render servers in client-server sessions (the client loads it too).
  REQUIRED_ON_SERVER
  MODULES PointGI::Rendering PointGI::ParaViewRepresentation PointGI::Filters
  MODULE_FILES
    "${PROJECT_SOURCE_DIR}/Rendering/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/Representation/vtk.module"
    "${PROJECT_SOURCE_DIR}/Filters/vtk.module" # LiDAR reader + normal estimation (issue 7)
  # The "PointGI Scene" source (vtkPointGISceneSource). The representation's
  # XML (Plugin/Representation/PointGI.xml) comes in through its module
  # (paraview_add_server_manager_xmls in Plugin/Representation/CMakeLists.txt).
  SERVER_MANAGER_XML "${CMAKE_CURRENT_SOURCE_DIR}/PointGISources.xml"
  XML_DOCUMENTATION OFF)
