# The plugin: the server-manager XML and the filter classes of the TPTD::Filters module.
paraview_add_plugin(TPTDFilters
  VERSION "0.1"
  XML_DOCUMENTATION OFF  # the help pages need Qt's help tools (the XML's texts still show)
  MODULES TPTD::Filters
  MODULE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/Filters/vtk.module)
