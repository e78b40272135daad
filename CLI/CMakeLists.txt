# pointgi-render: the command-line renderer behind `./pointgi render`.
add_executable(pointgi-render pointgi_render.cxx)
target_link_libraries(pointgi-render PRIVATE
  PointGI::Rendering
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::IOCore
  VTK::IOImage
  VTK::IOLegacy
  VTK::IOPLY
  VTK::IOXML
  VTK::InteractionStyle
  VTK::RenderingCore
  VTK::RenderingFreeType
  VTK::RenderingOpenGL2
  VTK::RenderingUI
  OpenEXR::OpenEXR)
vtk_module_autoinit(
  TARGETS pointgi-render
  MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType VTK::RenderingUI)
