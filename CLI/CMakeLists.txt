# pointgi-render: the command-line renderer behind `./pointgi render`.
add_executable(pointgi-render pointgi_render.cxx)
target_link_libraries(pointgi-render PRIVATE
  PointGI::Rendering
  PointGI::Filters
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
  VTK::nlohmannjson
  OpenEXR::OpenEXR)
vtk_module_autoinit(
  TARGETS pointgi-render
  MODULES VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType VTK::RenderingUI)

# pointgi-scene: the analytic scene description (JSON) behind the accuracy references.
add_executable(pointgi-scene pointgi_scene.cxx)
target_link_libraries(pointgi-scene PRIVATE PointGI::Rendering VTK::CommonCore)

# pointgi-prepare (issue 7): LAS/LAZ or VTK/PLY in, normals + splat radius +
# albedo out, as the binary legacy .vtk that `./pointgi render` hands to
# pointgi-render.
add_executable(pointgi-prepare pointgi_prepare.cxx)
target_link_libraries(pointgi-prepare PRIVATE
  PointGI::Filters
  VTK::CommonCore
  VTK::CommonDataModel
  VTK::CommonSystem
  VTK::IOLegacy
  VTK::IOPLY
  VTK::IOXML)
