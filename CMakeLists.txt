cmake_minimum_required(VERSION 3.22)
project(capkit VERSION 0.1.0 LANGUAGES CXX)

# --- build settings --------------------------------------------------------------------------------
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
option(BUILD_SHARED_LIBS "Build capkit's libraries as shared libraries" ON)
option(CAPKIT_WERROR "Treat compiler warnings as errors (on in CI)" OFF)
option(CAPKIT_BUILD_TESTS "Build the GoogleTest suites" ON)
option(CAPKIT_BUILD_BENCHMARKS "Build the Google Benchmark suites" ON)
option(CAPKIT_BUILD_MUSCULOSKELETAL "Build the Simbody musculoskeletal layer" ON)
option(CAPKIT_BUILD_ROBOTS "Build the URDF robot layer" ON)
option(CAPKIT_BUILD_PYTHON "Build the Python module capkit (pybind11)" ON)
set(CAPKIT_PYTHON /usr/bin/python3 CACHE FILEPATH "The Python (with numpy, pytest, jsonschema) of the module and the Python tests")

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
# The programs in BINDIR and the libraries in LIBDIR find the libraries by a relative path (also
# in the layout of the pip package, setup.py: capkit/bin beside capkit/lib).
file(RELATIVE_PATH capkit_bin_to_lib /prefix/${CMAKE_INSTALL_BINDIR} /prefix/${CMAKE_INSTALL_LIBDIR})
set(CMAKE_INSTALL_RPATH "$ORIGIN/${capkit_bin_to_lib}")

add_library(capkit_warnings INTERFACE)
target_compile_options(capkit_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow=local
                       $<$<BOOL:${CAPKIT_WERROR}>:-Werror>)

# --- dependencies: their own CMake configs, or pkg-config ------------------------------------------
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Qhull REQUIRED CONFIG)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CLP REQUIRED IMPORTED_TARGET clp)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(nlohmann_json 3 REQUIRED CONFIG)
find_package(CGAL 5.5 REQUIRED CONFIG)  # header-only, inside capacity/src/geometry/alpha_wrap.cpp only

add_subdirectory(capacity)
if(CAPKIT_BUILD_MUSCULOSKELETAL AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/musculoskeletal/CMakeLists.txt)
  add_subdirectory(musculoskeletal)
endif()
if(CAPKIT_BUILD_ROBOTS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/robots/CMakeLists.txt)
  add_subdirectory(robots)
endif()
add_subdirectory(apps)

if(CAPKIT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED CONFIG)
  add_subdirectory(tests)
endif()
if(CAPKIT_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(CAPKIT_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED CONFIG)
  add_subdirectory(tests/bench)
endif()

# --- the exported CMake package: find_package(capkit) ---------------------------------------------
install(EXPORT capkitTargets NAMESPACE capkit:: FILE capkitTargets.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/capkit)
configure_package_config_file(cmake/capkitConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/capkitConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/capkit)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/capkitConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/capkitConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/capkitConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/capkit)
install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/capkit OPTIONAL)
