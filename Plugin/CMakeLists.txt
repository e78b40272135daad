# The PointGI ParaView plugin: the rendering module (Rendering/, VTK only) and
# the ParaView representation module (Plugin/Representation/).
# The ParaView client (Qt): an auto-start that renders a view again while its GI
# pass accumulates progressive frames (pqPointGIProgressiveBehavior).
set(_pointgi_ui_interfaces)
set(_pointgi_ui_sources)
if (PARAVIEW_USE_QT)
  find_package(Qt5 REQUIRED COMPONENTS Core Widgets)
  set(CMAKE_AUTOMOC ON)
  paraview_plugin_add_auto_start(
    CLASS_NAME pqPointGIProgressiveBehavior
    STARTUP startup
    SHUTDOWN shutdown
    INTERFACES _pointgi_ui_interfaces
    SOURCES _pointgi_ui_sources)
  # ... and one that reads a COPC file's coarse levels first and refines (pqPointGICOPCBehavior).
  # (each call sets its INTERFACES and SOURCES variables: one pair per auto-start)
  paraview_plugin_add_auto_start(
    CLASS_NAME pqPointGICOPCBehavior
    STARTUP startup
    SHUTDOWN shutdown
    INTERFACES _pointgi_copc_interfaces
    SOURCES _pointgi_copc_sources)
  list(APPEND _pointgi_ui_interfaces ${_pointgi_copc_interfaces})
  list(APPEND _pointgi_ui_sources ${_pointgi_copc_sources})
  list(APPEND _pointgi_ui_sources
    "${CMAKE_CURRENT_SOURCE_DIR}/pqPointGIProgressiveBehavior.cxx"
    "${CMAKE_CURRENT_SOURCE_DIR}/pqPointGIProgressiveBehavior.h"
    "${CMAKE_CURRENT_SOURCE_DIR}/pqPointGICOPCBehavior.cxx"
    "${CMAKE_CURRENT_SOURCE_DIR}/pqPointGICOPCBehavior.h")
endif ()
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
  UI_INTERFACES ${_pointgi_ui_interfaces}
  SOURCES ${_pointgi_ui_sources}
  XML_DOCUMENTATION OFF)
if (PARAVIEW_USE_QT)
  target_link_libraries(PointGI PRIVATE PointGI::Rendering ParaView::pqCore ParaView::RemotingViews Qt5::Core)
endif ()
