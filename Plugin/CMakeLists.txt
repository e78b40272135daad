# The PointGI ParaView plugin: the rendering module (Rendering/, VTK only) and
# the ParaView representation module (Plugin/Representation/).
paraview_add_plugin(PointGI
  VERSION "${PointGI_VERSION}"
  MODULES PointGI::Rendering PointGI::ParaViewRepresentation
  MODULE_FILES
    "${PROJECT_SOURCE_DIR}/Rendering/vtk.module"
    "${CMAKE_CURRENT_SOURCE_DIR}/Representation/vtk.module"
  XML_DOCUMENTATION OFF)
