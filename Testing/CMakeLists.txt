find_package(GTest REQUIRED)
set(DSM_DATA_DIR "${PROJECT_SOURCE_DIR}/Data")

# Plain C++ unit tests of Filters/Core: no pipeline.
add_executable(dsm-core-tests
  Core/TestConfiguration.cxx
  Core/TestDiagnostics.cxx
  Core/TestDomain.cxx
  Core/TestHexLayout.cxx
  Core/TestSheets.cxx
  Core/TestValidator.cxx)
target_compile_definitions(dsm-core-tests PRIVATE DSM_DATA_DIR="${DSM_DATA_DIR}")
target_link_libraries(dsm-core-tests PRIVATE DualSheet::Core GTest::gtest_main)
gtest_discover_tests(dsm-core-tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)

# pvpython: the plugin's proxies, the filter chain, and image baselines.
find_program(PVPYTHON pvpython REQUIRED)
set(python_tests
  Pipeline
  BadInput
  LayoutImage
  CommandLine)
foreach (name IN LISTS python_tests)
  add_test(NAME python.${name}
    COMMAND "${PVPYTHON}" --force-offscreen-rendering "${CMAKE_CURRENT_SOURCE_DIR}/Python/Test${name}.py"
      --plugin "${DSM_PLUGIN}" --data "${DSM_DATA_DIR}" --baselines "${CMAKE_CURRENT_SOURCE_DIR}/Baselines"
      --temp "${CMAKE_CURRENT_BINARY_DIR}/Temporary" --bin "${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")
  set_tests_properties(python.${name} PROPERTIES LABELS python TIMEOUT 600)
endforeach ()
