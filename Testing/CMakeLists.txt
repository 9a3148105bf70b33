find_package(GTest REQUIRED)
set(DSM_DATA_DIR "${PROJECT_SOURCE_DIR}/Data")

# Plain C++ unit tests of Filters/Core: no pipeline.
add_executable(dsm-core-tests
  Core/TestConfiguration.cxx
  Core/TestConformingRefinement.cxx
  Core/TestDiagnostics.cxx
  Core/TestDomain.cxx
  Core/TestDualFaceParameterization.cxx
  Core/TestHarmonicPrimalization.cxx
  Core/TestHexLayout.cxx
  Core/TestIsolated.cxx
  Core/TestMapUntangling.cxx
  Core/TestParameterLocator.cxx
  Core/TestReferencePolyhedra.cxx
  Core/TestSheetEditingTools.cxx
  Core/TestSheets.cxx
  Core/TestSheetSuggestion.cxx
  Core/TestValidator.cxx)
add_executable(dsm-isolated-test-child Core/IsolatedTestChild.cxx)
target_link_libraries(dsm-isolated-test-child PRIVATE DualSheet::Core)
target_compile_definitions(dsm-core-tests PRIVATE DSM_DATA_DIR="${DSM_DATA_DIR}"
  DSM_ISOLATED_TEST_CHILD="$<TARGET_FILE:dsm-isolated-test-child>")
add_dependencies(dsm-core-tests dsm-isolated-test-child dsm-tetgen)
target_link_libraries(dsm-core-tests PRIVATE DualSheet::Core GTest::gtest_main)
gtest_discover_tests(dsm-core-tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)

# Seeded random configurations: every one that passes the checks meshes valid (issue 10).
add_executable(dsm-random-tests Core/TestRandomConfigurations.cxx)
target_compile_definitions(dsm-random-tests PRIVATE DSM_DATA_DIR="${DSM_DATA_DIR}"
  DSM_TEMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/Temporary")
add_dependencies(dsm-random-tests dsm-tetgen)
target_link_libraries(dsm-random-tests PRIVATE DualSheet::Core GTest::gtest_main)
gtest_discover_tests(dsm-random-tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS random TIMEOUT 1200)

# Perturbation sweeps (issue 10): every sheet of a shipped mechanical design moved by up to a
# quarter of a tet edge, 10 seeded variants; each that passes the checks meshes valid at 1, 2 and
# 3 per side. The floor on the variants that pass the checks is today's count.
foreach (sweep IN ITEMS "fandisk:2" "cross-plate:10" "pipe-ring:10" "pocket-plate:10" "joint:10")
  string(REPLACE ":" ";" sweep "${sweep}")
  list(GET sweep 0 model)
  list(GET sweep 1 checked)
  add_test(NAME sweep.${model}
    COMMAND "${PROJECT_SOURCE_DIR}/scripts/perturbation-sweep" --build "${CMAKE_BINARY_DIR}" --min-checked ${checked}
      "${DSM_DATA_DIR}/${model}.json")
  set_tests_properties(sweep.${model} PROPERTIES LABELS sweep TIMEOUT 1800)
endforeach ()

# The sheet tools' widget representations, driven through their actions (no GUI).
add_executable(dsm-widget-tests
  Widgets/TestFeatureGraphEditRepresentation.cxx
  Widgets/TestFreeformSheetRepresentation.cxx
  Widgets/TestSheetStrokeRepresentation.cxx)
target_compile_definitions(dsm-widget-tests PRIVATE DSM_DATA_DIR="${DSM_DATA_DIR}")
target_link_libraries(dsm-widget-tests PRIVATE DualSheet::Widgets DualSheet::Filters
  DualSheet::Core VTK::RenderingOpenGL2 VTK::InteractionStyle GTest::gtest_main)
gtest_discover_tests(dsm-widget-tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS widgets)

# Seeded mutation fuzzing of the surface readers and the configuration parser.
add_executable(dsm-fuzz-tests Fuzz/TestMutatedInputs.cxx)
target_compile_definitions(dsm-fuzz-tests PRIVATE DSM_DATA_DIR="${DSM_DATA_DIR}")
target_link_libraries(dsm-fuzz-tests PRIVATE DualSheet::Filters DualSheet::Core GTest::gtest_main)
add_dependencies(dsm-fuzz-tests dsm-read-surface)
gtest_discover_tests(dsm-fuzz-tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS fuzz)

# pvpython: the plugin's proxies, the filter chain, and image baselines.
find_program(PVPYTHON pvpython REQUIRED)
set(python_tests
  Pipeline
  BadInput
  LayoutImage
  CommandLine
  Primalize
  StateAndTrace
  SaveConfiguration
  Fandisk
  Abort
  Parallel)
set(environment "DSM_PLUGIN=${DSM_PLUGIN};DSM_DATA=${DSM_DATA_DIR};DSM_BASELINES=${CMAKE_CURRENT_SOURCE_DIR}/Baselines;DSM_TEMP=${CMAKE_CURRENT_BINARY_DIR}/Temporary;DSM_BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
list(APPEND environment "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}/Python")
foreach (name IN LISTS python_tests)
  add_test(NAME python.${name}
    COMMAND "${PVPYTHON}" --force-offscreen-rendering "${CMAKE_CURRENT_SOURCE_DIR}/Python/Test${name}.py")
  set_tests_properties(python.${name} PROPERTIES LABELS python TIMEOUT 600
    ENVIRONMENT "${environment}")
endforeach ()

# After the set-up every package it lists is installed: a name dpkg never reports installed (a
# virtual package such as libexpat-dev) made every later set-up run apt-get again.
add_test(NAME setup.EveryPackageIsInstalled COMMAND "${CMAKE_SOURCE_DIR}/scripts/setup" --missing)
set_tests_properties(setup.EveryPackageIsInstalled PROPERTIES LABELS core)

# The GUI: the plugin loads in paraview and the chain renders in its view.
find_program(PARAVIEW_GUI paraview REQUIRED)
add_test(NAME gui.LoadPluginAndRender
  COMMAND "${PARAVIEW_GUI}" "--script=${CMAKE_CURRENT_SOURCE_DIR}/Python/TestGui.py")
set_tests_properties(gui.LoadPluginAndRender PROPERTIES LABELS gui TIMEOUT 300
  ENVIRONMENT "${environment}")
add_test(NAME gui.LiveDiagnostics
  COMMAND "${PARAVIEW_GUI}" --dr "--script=${CMAKE_CURRENT_SOURCE_DIR}/Gui/GuiLiveDiagnostics.py")
set_tests_properties(gui.LiveDiagnostics PROPERTIES LABELS gui TIMEOUT 300 ENVIRONMENT "${environment}")

# GUI tests played back by ParaView's test utility (XML event scripts: menus, panel fields, Apply), each ending
# in the view compared with Testing/Baselines/<name>.png. The plugin is auto-loaded. The tools that pick on the
# boundary, a canvas or the diagnostics run a second time as gui.ClientServer.<name>: the GUI connected to a pvserver
# of 2 MPI ranks (Gui/WithServer.py), against the same baseline.
get_filename_component(plugin_dir "${DSM_PLUGIN}" DIRECTORY)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(with_server "${Python3_EXECUTABLE};${CMAKE_CURRENT_SOURCE_DIR}/Gui/WithServer.py;2")
set(playback "--dr;--data-directory=${DSM_DATA_DIR};--test-directory=${CMAKE_CURRENT_BINARY_DIR}/Temporary")
foreach (name IN ITEMS PreviewSubdivisions Smoothing InvalidConfigurationDoesNotCrash FreeformTool CylinderStroke SketchStroke FeatureGraphEdit)
  set(arguments ${playback} "--test-script=${CMAKE_CURRENT_SOURCE_DIR}/Gui/Gui${name}.xml"
    "--test-baseline=${CMAKE_CURRENT_SOURCE_DIR}/Baselines/Gui${name}.png" --exit)
  add_test(NAME gui.${name} COMMAND "${PARAVIEW_GUI}" ${arguments})
  set(tests gui.${name})
  if (name MATCHES "^(FreeformTool|CylinderStroke|SketchStroke|FeatureGraphEdit)$")
    add_test(NAME gui.ClientServer.${name} COMMAND ${with_server} "${PARAVIEW_GUI}" ${arguments})
    list(APPEND tests gui.ClientServer.${name})
  endif ()
  set_tests_properties(${tests} PROPERTIES LABELS gui TIMEOUT 300 ENVIRONMENT "${environment};PV_PLUGIN_PATH=${plugin_dir}")
endforeach ()

# Add Suggested Sheet from the plugin's toolbar: a Python set-up picks a diagnostic, the event script presses
# the button; each run passes on its image and on the line the action prints (every violation gone; the C1
# case's 17 include two D6 edges of the wedge's hex on the flat faces y = +-0.5, which the turn opens too).
foreach (case IN ITEMS D4 C1 C1File)
  if (case STREQUAL "D4")
    set(name AddSuggestedSheet)
    set(expect "diagnostic 8 \\( D4 \\): inserted [^\n]*normal \\(0, 0, 1\\)[^\n]*violations 13 -> 0")
  elseif (case STREQUAL "C1File")
    set(name AddSuggestedSheetFromFile)
    set(expect "diagnostic 0 \\( C1 \\) names a sheet with no Dual Sheet source to change; created AddSuggestedSheet1 with Diagnostic Index 0")
  else ()
    set(name AddSuggestedSheetTurn)
    set(expect "diagnostic 0 \\( C1 \\): turned sheet 2 to [^\n]*normal \\([-0-9.e]+, 1, [-0-9.e]+\\)[^\n]*violations 17 -> 0")
  endif ()
  set(arguments ${playback} "--script=${CMAKE_CURRENT_SOURCE_DIR}/Gui/GuiAddSuggestedSheet.py"
    "--test-script=${CMAKE_CURRENT_SOURCE_DIR}/Gui/GuiAddSuggestedSheet.xml"
    "--test-baseline=${CMAKE_CURRENT_SOURCE_DIR}/Baselines/Gui${name}.png" --exit)
  # One quoted argument: RunExpecting.cmake gets the command as a list.
  add_test(NAME gui.${name} COMMAND "${CMAKE_COMMAND}" "-DEXPECT=Add Suggested Sheet: ${expect}"
    "-DCOMMAND=${PARAVIEW_GUI};${arguments}" -P "${CMAKE_CURRENT_SOURCE_DIR}/Gui/RunExpecting.cmake")
  add_test(NAME gui.ClientServer.${name} COMMAND "${CMAKE_COMMAND}" "-DEXPECT=Add Suggested Sheet: ${expect}"
    "-DCOMMAND=${with_server};${PARAVIEW_GUI};${arguments}" -P "${CMAKE_CURRENT_SOURCE_DIR}/Gui/RunExpecting.cmake")
  set_tests_properties(gui.${name} gui.ClientServer.${name} PROPERTIES LABELS gui TIMEOUT 300
    ENVIRONMENT "${environment};PV_PLUGIN_PATH=${plugin_dir};DSM_GUI_CASE=${case}")
endforeach ()

# Benchmarks print tables (scripts/benchmark); they are not tests.
add_executable(dsm-benchmark-topology Benchmark/BenchmarkTopology.cxx)
target_link_libraries(dsm-benchmark-topology PRIVATE DualSheet::Filters DualSheet::Core VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel)
add_executable(dsm-benchmark-primalize Benchmark/BenchmarkPrimalize.cxx)
target_link_libraries(dsm-benchmark-primalize PRIVATE DualSheet::Filters VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel)
add_executable(dsm-benchmark-adjustment Benchmark/BenchmarkAdjustment.cxx)
target_link_libraries(dsm-benchmark-adjustment PRIVATE DualSheet::Core)
add_dependencies(dsm-benchmark-adjustment dsm-tetgen)
add_executable(dsm-benchmark-random Benchmark/BenchmarkRandomConfigurations.cxx)
target_include_directories(dsm-benchmark-random PRIVATE Core)
target_compile_definitions(dsm-benchmark-random PRIVATE DSM_DATA_DIR="${DSM_DATA_DIR}")
target_link_libraries(dsm-benchmark-random PRIVATE DualSheet::Core)
add_dependencies(dsm-benchmark-random dsm-tetgen)
