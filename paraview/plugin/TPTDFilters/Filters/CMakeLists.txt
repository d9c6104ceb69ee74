# The VTK module of the plugin: two filters over tptd's volume library (tptd::volume).
vtk_module_add_module(TPTD::Filters
  FORCE_STATIC  # inside the plugin's own library: one file to load
  CLASSES vtkTPTDIntervalVolume vtkTPTDIsosurface
  SOURCES tptd_image_input.cxx tptd_mesh_output.cxx
  PRIVATE_HEADERS tptd_image_input.h tptd_mesh_output.h)
vtk_module_link(TPTD::Filters PRIVATE tptd_volume tptd_core Threads::Threads)
paraview_add_server_manager_xmls(XMLS TPTDFilters.xml)
