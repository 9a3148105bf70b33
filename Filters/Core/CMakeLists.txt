# Plain C++ algorithms (no VTK): unit-tested on their own, adapted by Filters/VTK.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_path(TETGEN_INCLUDE_DIR tetgen.h REQUIRED)
find_library(TETGEN_LIBRARY NAMES tet REQUIRED)

add_library(DualSheetCore STATIC
  dsm/ConfigurationCheck.cxx
  dsm/RegionWidth.cxx
  dsm/ConformingRefinement.cxx
  dsm/Domain.cxx
  dsm/DualFaceParameterization.cxx
  dsm/FeatureGraph.cxx
  dsm/AtomicWrite.cxx
  dsm/CellRefinement.cxx
  dsm/HarmonicPrimalization.cxx
  dsm/HermiteRBF.cxx
  dsm/HexLayout.cxx
  dsm/HexMeshTopology.cxx
  dsm/HexSmoothing.cxx
  dsm/Primalization.cxx
  dsm/LayoutPreview.cxx
  dsm/MeshExport.cxx
  dsm/MapUntangling.cxx
  dsm/HexMeshValidator.cxx
  dsm/Isolated.cxx
  dsm/OrientationField.cxx
  dsm/Parallel.cxx
  dsm/ParameterLocator.cxx
  dsm/ReferencePolyhedron.cxx
  dsm/SheetEditingTools.cxx
  dsm/SheetConfiguration.cxx
  dsm/SheetSuggestion.cxx
  dsm/TetGen.cxx
  dsm/SheetFunctions.cxx
  dsm/SurfaceCheck.cxx
  dsm/SurfaceDistance.cxx
  dsm/SurfaceIO.cxx
  dsm/Tetrahedralize.cxx
  dsm/TopologyExtraction.cxx)
add_library(DualSheet::Core ALIAS DualSheetCore)
set_target_properties(DualSheetCore PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_features(DualSheetCore PUBLIC cxx_std_17)
target_include_directories(DualSheetCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}" PRIVATE "${TETGEN_INCLUDE_DIR}")
target_link_libraries(DualSheetCore
  PUBLIC Eigen3::Eigen
  PRIVATE CGAL::CGAL nlohmann_json::nlohmann_json "${TETGEN_LIBRARY}")

# TetGen in a program of its own (dsm/Isolated.h): RunTetGen starts it by this path.
add_executable(dsm-tetgen dsm-tetgen.cxx)
target_link_libraries(dsm-tetgen PRIVATE DualSheetCore)
target_compile_definitions(DualSheetCore PRIVATE DSM_TETGEN_PROGRAM="$<TARGET_FILE:dsm-tetgen>")
find_package(Threads REQUIRED)
target_link_libraries(DualSheetCore PUBLIC Threads::Threads)
