include(GoogleTest)

# One GoogleTest executable per module: tests/<module>/**/*_test.cpp (a module's tests may sit in
# folders that mirror its sources' rooms, e.g. tests/capacity/geometry/), each test a ctest entry.
add_library(capkit_test_common INTERFACE)
target_include_directories(capkit_test_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_compile_definitions(capkit_test_common INTERFACE
  CAPKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CAPKIT_DEFAULT_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")

# capkit_add_test_suite(module libraries... [PROPERTIES name value ...]): the PROPERTIES are added to
# every test of the suite.
function(capkit_add_test_suite module)
  cmake_parse_arguments(PARSE_ARGV 1 suite "" "" "PROPERTIES")
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${module}_tests ${sources})
  target_link_libraries(${module}_tests PRIVATE ${suite_UNPARSED_ARGUMENTS} capkit_test_common capkit_warnings
                        GTest::gtest_main)
  gtest_discover_tests(${module}_tests DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 600 LABELS ${module} ${suite_PROPERTIES})
endfunction()

capkit_add_test_suite(capacity capkit::capacity Qhull::qhull_r PkgConfig::CLP PkgConfig::IPOPT)
# tests/capacity mirrors capacity/src's rooms (geometry/, lp/, algorithms/, metrics/); its helpers
# are included by room ("geometry/polytope_test_util.hpp"). qhull_test tests a private header
# (capacity/src/geometry/qhull.hpp).
target_include_directories(capacity_tests PRIVATE ${PROJECT_SOURCE_DIR}/capacity/src
                           ${CMAKE_CURRENT_SOURCE_DIR}/capacity)
if(TARGET capkit::musculoskeletal)  # multibody's test models are read by the musculoskeletal YAML reader
  capkit_add_test_suite(multibody capkit::multibody capkit::musculoskeletal capkit::capacity)
  capkit_add_test_suite(musculoskeletal capkit::musculoskeletal capkit::capacity)
endif()
if(TARGET capkit::robots)  # the human of comparison_test is a musculoskeletal model
  capkit_add_test_suite(robots capkit::robots capkit::musculoskeletal capkit::capacity)
endif()
if(TARGET capkit_studies)
  capkit_add_test_suite(studies capkit::studies capkit::musculoskeletal capkit::capacity)
endif()
if(TARGET capkit_cli)
  # The apps tests write their `capkit analyse` results under analysis-results/ (analysis_results.hpp),
  # emptied first (fixture apps_clean); then apps.analysis_schema validates every one of them against
  # the published schema and apps.analysis_schema_rejects shows that broken results fail it
  # (validate_analysis.py, Debian's python3-jsonschema).
  set(analysis_results ${CMAKE_CURRENT_BINARY_DIR}/analysis-results)
  capkit_add_test_suite(apps capkit_cli_core capkit::capacity
                        PROPERTIES FIXTURES_REQUIRED apps_clean FIXTURES_SETUP apps_results)
  target_compile_definitions(apps_tests PRIVATE CAPKIT_ANALYSIS_RESULTS_DIR="${analysis_results}")
  # The end-to-end tests run the tool itself (sweep_command_test: kill -9 and resume, shards).
  target_compile_definitions(apps_tests PRIVATE CAPKIT_CLI_EXE="$<TARGET_FILE:capkit_cli>")
  add_dependencies(apps_tests capkit_cli)
  find_package(PNG REQUIRED)  # the picture tests read back what rsvg-convert rendered (rendered_picture.hpp)
  target_link_libraries(apps_tests PRIVATE PNG::PNG)
  add_test(NAME apps.analysis_results_clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${analysis_results})
  set_tests_properties(apps.analysis_results_clean PROPERTIES FIXTURES_SETUP apps_clean LABELS apps)
  set(validate ${CAPKIT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/apps/validate_analysis.py)
  set(schema ${PROJECT_SOURCE_DIR}/docs/analysis.schema.json)
  add_test(NAME apps.analysis_schema COMMAND ${validate} ${schema} ${analysis_results})
  add_test(NAME apps.analysis_schema_rejects COMMAND ${validate} --rejects ${schema} ${analysis_results})
  set_tests_properties(apps.analysis_schema apps.analysis_schema_rejects
                       PROPERTIES FIXTURES_REQUIRED apps_results LABELS apps TIMEOUT 120)
  # The viewer pages in headless Chromium (viewer_browser_test.py, browser.py: Debian's chromium and
  # python3-websockets, installed by scripts/setup.sh); skipped, saying why, where either is missing.
  add_test(NAME apps.viewer_browser COMMAND ${CAPKIT_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/apps/viewer_browser_test.py
           $<TARGET_FILE:capkit_cli> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/viewer-pages)
  set_tests_properties(apps.viewer_browser PROPERTIES SKIP_RETURN_CODE 77 LABELS apps TIMEOUT 600)
endif()

if(TARGET capkit_cli_core AND TARGET capkit::robots)  # the fuzzer drives every file reader
  add_subdirectory(fuzz)
  capkit_add_test_suite(fuzz capkit_fuzz_core)
endif()

# The exported package: install into the build tree and build a tiny consumer with find_package.
add_test(NAME install.find_package_consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install/consumer
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install/run_consumer.cmake)
set_tests_properties(install.find_package_consumer PROPERTIES TIMEOUT 600 LABELS install)
