paraview_add_plugin(DualSheetMeshing
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES DualSheet::Filters
  MODULE_FILES "${PROJECT_SOURCE_DIR}/Filters/VTK/vtk.module"
  SERVER_MANAGER_XML DualSheetMeshing.xml)
