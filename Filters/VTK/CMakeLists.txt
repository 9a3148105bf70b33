set(classes
  vtkAddSuggestedSheet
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
  vtkSuggestSheets
  vtkHexLayoutPreview
  vtkHexMeshValidator
  vtkHexMeshWriter
  vtkHexVertexMove
  vtkOFFReader
  vtkSketchRBFFunction)

vtk_module_add_module(DualSheet::Filters
  FORCE_STATIC
  CLASSES ${classes}
  SOURCES DualSheetConversion.cxx HexMeshFormats.cxx ParallelRuns.cxx
  PRIVATE_HEADERS DualSheetConversion.h HexMeshFormats.h LazySheet.h ParallelRuns.h)
vtk_module_link(DualSheet::Filters PRIVATE DualSheet::Core)

# VTK's surface readers in a program of their own (dsm/Isolated.h): ReadSurfaceFile starts it.
add_executable(dsm-read-surface dsm-read-surface.cxx)
target_link_libraries(dsm-read-surface PRIVATE DualSheet::Filters DualSheet::Core)
set_target_properties(dsm-read-surface PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
vtk_module_definitions(DualSheet::Filters PRIVATE DSM_READ_SURFACE_PROGRAM="$<TARGET_FILE:dsm-read-surface>")
