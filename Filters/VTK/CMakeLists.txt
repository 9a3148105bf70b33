set(classes
  vtkBoundaryOffsetSheet
  vtkDualSheet
  vtkDualSheetConfigurationReader
  vtkDualSheetConfigurationWriter
  vtkDualSheetDomain
  vtkDualSheetIntersect
  vtkDualSheetRefine
  vtkHarmonicPrimalize
  vtkHermiteRBFFunction
  vtkHexLayoutExtract
  vtkHexLayoutPreview
  vtkHexMeshValidator
  vtkHexVertexMove
  vtkOFFReader
  vtkSketchRBFFunction)

vtk_module_add_module(DualSheet::Filters
  FORCE_STATIC
  CLASSES ${classes}
  SOURCES DualSheetConversion.cxx
  PRIVATE_HEADERS DualSheetConversion.h LazySheet.h)
vtk_module_link(DualSheet::Filters PRIVATE DualSheet::Core)
