# capkit_library(NAME): the library capkit_NAME from the .cpp files of src/ beside the calling
# CMakeLists.txt, exported and installed as capkit::NAME with the public headers of include/
# (C++17, capkit's warnings). The caller adds its own dependencies with target_link_libraries.
function(capkit_library name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  add_library(capkit_${name} ${sources})
  add_library(capkit::${name} ALIAS capkit_${name})
  set_target_properties(capkit_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(capkit_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(capkit_${name} PUBLIC cxx_std_17)
  target_link_libraries(capkit_${name} PRIVATE $<BUILD_INTERFACE:capkit_warnings>)
  install(TARGETS capkit_${name} EXPORT capkitTargets
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()
