# capkit::capacity — capacity sets on bare matrices. Depends on Eigen, Qhull, CLP and Ipopt only.
# One folder per area, the same in include/capkit/capacity/ and src/: geometry, lp, algorithms, metrics.
file(GLOB_RECURSE CAPKIT_CAPACITY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(capkit_capacity ${CAPKIT_CAPACITY_SOURCES})
add_library(capkit::capacity ALIAS capkit_capacity)
set_target_properties(capkit_capacity PROPERTIES EXPORT_NAME capacity OUTPUT_NAME capkit_capacity)
target_include_directories(capkit_capacity PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(capkit_capacity PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)  # private headers: "geometry/…"
target_compile_features(capkit_capacity PUBLIC cxx_std_17)
target_link_libraries(capkit_capacity
  PUBLIC Eigen3::Eigen
  PRIVATE Qhull::qhull_r PkgConfig::CLP PkgConfig::IPOPT $<BUILD_INTERFACE:capkit_warnings>)
install(TARGETS capkit_capacity EXPORT capkitTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
