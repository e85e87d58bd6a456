# capkit::capacity — capacity sets on bare matrices. Depends on Eigen, Qhull, CLP and Ipopt only, and
# privately on CGAL (header-only; its alpha wrapping, in src/geometry/alpha_wrap.cpp).
# One folder per area, the same in include/capkit/capacity/ and src/: geometry, lp, algorithms, metrics.
file(GLOB_RECURSE CAPKIT_CAPACITY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# CGAL in an object library of its own, so that its compile flags (-frounding-math, its definitions)
# stay in that one file; its link dependencies (GMP, MPFR) come through.
list(REMOVE_ITEM CAPKIT_CAPACITY_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/geometry/alpha_wrap.cpp)
add_library(capkit_capacity_cgal OBJECT src/geometry/alpha_wrap.cpp)
target_include_directories(capkit_capacity_cgal PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(capkit_capacity_cgal PRIVATE Eigen3::Eigen CGAL::CGAL capkit_warnings)
add_library(capkit_capacity ${CAPKIT_CAPACITY_SOURCES})
add_library(capkit::capacity ALIAS capkit_capacity)
set_target_properties(capkit_capacity PROPERTIES EXPORT_NAME capacity OUTPUT_NAME capkit_capacity)
target_include_directories(capkit_capacity PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(capkit_capacity PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)  # private headers: "geometry/…"
target_compile_features(capkit_capacity PUBLIC cxx_std_17)
target_link_libraries(capkit_capacity
  PUBLIC Eigen3::Eigen
  PRIVATE Qhull::qhull_r PkgConfig::CLP PkgConfig::IPOPT $<BUILD_INTERFACE:capkit_capacity_cgal>
          $<BUILD_INTERFACE:capkit_warnings>)
install(TARGETS capkit_capacity EXPORT capkitTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
