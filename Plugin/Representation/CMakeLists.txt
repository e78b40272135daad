set(classes
  vtkPointGIRepresentation)

vtk_module_add_module(PointGI::ParaViewRepresentation
  CLASSES ${classes})
paraview_add_server_manager_xmls(
  XMLS PointGI.xml)
