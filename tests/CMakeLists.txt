include(GoogleTest)

# One GoogleTest executable per module: tests/<module>/*_test.cpp, each test a ctest entry.
add_library(capkit_test_common INTERFACE)
target_include_directories(capkit_test_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_compile_definitions(capkit_test_common INTERFACE
  CAPKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CAPKIT_DEFAULT_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")

function(capkit_add_test_suite module)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${module}_tests ${sources})
  target_link_libraries(${module}_tests PRIVATE ${ARGN} capkit_test_common capkit_warnings GTest::gtest_main)
  gtest_discover_tests(${module}_tests DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 600 LABELS ${module})
endfunction()

capkit_add_test_suite(capacity capkit::capacity Qhull::qhull_r PkgConfig::CLP PkgConfig::IPOPT)
if(TARGET capkit::musculoskeletal)  # multibody's test models are read by the musculoskeletal YAML reader
  capkit_add_test_suite(multibody capkit::multibody capkit::musculoskeletal capkit::capacity)
  capkit_add_test_suite(musculoskeletal capkit::musculoskeletal capkit::capacity)
endif()
if(TARGET capkit::robots)  # the human of comparison_test is a musculoskeletal model
  capkit_add_test_suite(robots capkit::robots capkit::musculoskeletal capkit::capacity)
endif()
if(TARGET capkit_app)
  capkit_add_test_suite(apps capkit_app_core capkit::capacity)
endif()

# The exported package: install into the build tree and build a tiny consumer with find_package.
add_test(NAME install.find_package_consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install/consumer
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install/run_consumer.cmake)
set_tests_properties(install.find_package_consumer PROPERTIES TIMEOUT 600 LABELS install)
