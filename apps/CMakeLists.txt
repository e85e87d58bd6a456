# capkit::studies (namespace capkit::studies, headers "studies/<name>.hpp" from the include root apps/):
# posture sets, range checks and the rows of a sweep, shared by the `capkit` tool and the Python
# module; no command-line parsing or printing. Static (position-independent), so it is not installed.
find_package(Threads REQUIRED)
file(GLOB study_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/studies/*.cpp)
add_library(capkit_studies STATIC ${study_sources})
add_library(capkit::studies ALIAS capkit_studies)
target_include_directories(capkit_studies PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(capkit_studies PUBLIC capkit::musculoskeletal capkit::capacity Threads::Threads
                      PRIVATE capkit_warnings)

# The `capkit` command-line tool (namespace capkit::cli, headers included as "cli/<name>.hpp" or
# "cli/<room>/<name>.hpp" from the include root apps/): the dispatch, the option declarations and the
# shared options in cli/, the commands in cli/commands/, the case files and their metrics in
# cli/cases/, the pictures in cli/pictures/, the other files written and read in cli/output/. The
# object library lets tests link the same code. CLI11 (header-only) parses the options each command
# declares once (cli/command_line.hpp); only command_line.cpp includes it.
find_package(CLI11 CONFIG REQUIRED)
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cli/*/*.cpp)
list(REMOVE_ITEM app_sources ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp)
if(NOT TARGET capkit::robots)  # the URDF branch of `capkit analyse` and `capkit compare` need capkit::robots
  list(REMOVE_ITEM app_sources ${CMAKE_CURRENT_SOURCE_DIR}/cli/commands/analyse_robot.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/cli/commands/compare_command.cpp)
endif()
add_library(capkit_cli_core OBJECT ${app_sources})
# The viewer page's script (cli/view/viewer.js, kept readable in its own file) is embedded as the
# string kViewerScript (cli/view/viewer_page.cpp); editing it re-runs this configuration.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/cli/view/viewer.js viewer_js)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/view/viewer.js)
configure_file(cli/view/viewer_script.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/viewer_script.cpp @ONLY)
target_sources(capkit_cli_core PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/viewer_script.cpp)
target_include_directories(capkit_cli_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(capkit_cli_core PUBLIC capkit::capacity capkit::studies nlohmann_json::nlohmann_json
                      PRIVATE CLI11::CLI11 capkit_warnings)
if(TARGET capkit::musculoskeletal)
  target_link_libraries(capkit_cli_core PUBLIC capkit::musculoskeletal)
endif()
if(TARGET capkit::robots)
  target_link_libraries(capkit_cli_core PUBLIC capkit::robots)
  target_compile_definitions(capkit_cli_core PUBLIC CAPKIT_WITH_ROBOTS)
endif()
target_compile_definitions(capkit_cli_core PUBLIC
  CAPKIT_DATA_DIR="${PROJECT_SOURCE_DIR}/data" CAPKIT_INSTALLED_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/capkit")
add_executable(capkit_cli cli/main.cpp)
target_link_libraries(capkit_cli PRIVATE capkit_cli_core capkit_warnings)
set_target_properties(capkit_cli PROPERTIES OUTPUT_NAME capkit RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
install(TARGETS capkit_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
