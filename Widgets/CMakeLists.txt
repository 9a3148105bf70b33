# The widget representations and widgets of the sheet-editing tools; the pq*PropertyWidgets that
# put them in ParaView's panel are built with the plugin (Plugin/CMakeLists.txt).
vtk_module_add_module(DualSheet::Widgets
  FORCE_STATIC
  CLASSES
    vtkFeatureGraphEditRepresentation
    vtkFeatureGraphEditWidget
    vtkFreeformSheetRepresentation
    vtkFreeformSheetWidget
    vtkSheetStrokeRepresentation
    vtkSheetStrokeWidget
    vtkSheetToolRepresentation
    vtkSheetToolWidget
  SOURCES SurfacePicking.cxx
  PRIVATE_HEADERS SurfacePicking.h)
vtk_module_link(DualSheet::Widgets PRIVATE DualSheet::Core)
