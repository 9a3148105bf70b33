# The sheet tools' panels (Qt) are built here; their 3D widgets are the DualSheet::Widgets module.
set(CMAKE_AUTOMOC ON)
set(widgets "${PROJECT_SOURCE_DIR}/Widgets")
paraview_plugin_add_property_widget(
  KIND GROUP_WIDGET
  TYPE "dsm_freeform_tool"
  CLASS_NAME pqFreeformSheetPropertyWidget
  INTERFACES freeform_interfaces
  SOURCES freeform_sources)

paraview_plugin_add_property_widget(
  KIND GROUP_WIDGET
  TYPE "dsm_stroke_tool"
  CLASS_NAME pqSheetStrokePropertyWidget
  INTERFACES stroke_interfaces
  SOURCES stroke_sources)

paraview_plugin_add_property_widget(
  KIND GROUP_WIDGET
  TYPE "dsm_feature_graph_tool"
  CLASS_NAME pqFeatureGraphEditPropertyWidget
  INTERFACES feature_interfaces
  SOURCES feature_sources)

paraview_plugin_add_auto_start(
  CLASS_NAME pqDiagnosticSelectionBehavior
  INTERFACES selection_interfaces
  SOURCES selection_sources)

paraview_plugin_add_toolbar(
  CLASS_NAME pqDualSheetToolBar
  INTERFACES toolbar_interfaces
  SOURCES toolbar_sources)

paraview_add_plugin(DualSheetMeshing
  REQUIRED_ON_SERVER
  REQUIRED_ON_CLIENT
  VERSION "${PROJECT_VERSION}"
  MODULES DualSheet::Filters DualSheet::Widgets
  MODULE_FILES "${PROJECT_SOURCE_DIR}/Filters/VTK/vtk.module" "${widgets}/vtk.module"
  UI_INTERFACES ${freeform_interfaces} ${stroke_interfaces} ${feature_interfaces} ${selection_interfaces} ${toolbar_interfaces}
  SOURCES ${freeform_sources} ${stroke_sources} ${feature_sources} ${selection_sources} ${toolbar_sources}
    "${widgets}/DiagnosticPicks.cxx" "${widgets}/DiagnosticPicks.h"
    "${widgets}/pqAddSuggestedSheetReaction.cxx" "${widgets}/pqAddSuggestedSheetReaction.h"
    "${widgets}/pqDiagnosticSelectionBehavior.cxx" "${widgets}/pqDiagnosticSelectionBehavior.h"
    "${widgets}/pqDualSheetToolBar.cxx" "${widgets}/pqDualSheetToolBar.h"
    "${widgets}/pqFeatureGraphEditPropertyWidget.cxx" "${widgets}/pqFeatureGraphEditPropertyWidget.h"
    "${widgets}/pqFreeformSheetPropertyWidget.cxx" "${widgets}/pqFreeformSheetPropertyWidget.h"
    "${widgets}/pqSheetStrokePropertyWidget.cxx" "${widgets}/pqSheetStrokePropertyWidget.h"
    "${widgets}/SheetToolSupport.cxx" "${widgets}/SheetToolSupport.h"
  SERVER_MANAGER_XML DualSheetMeshing.xml)
target_include_directories(DualSheetMeshing PRIVATE "${widgets}")
add_dependencies(DualSheetMeshing dsm-tetgen dsm-read-surface) # the programs it starts (dsm/Isolated.h)
target_link_libraries(DualSheetMeshing PRIVATE ParaView::pqApplicationComponents ParaView::pqCore DualSheet::Core)
