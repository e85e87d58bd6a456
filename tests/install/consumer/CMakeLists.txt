cmake_minimum_required(VERSION 3.22)
project(capkit_consumer LANGUAGES CXX)
find_package(capkit REQUIRED)
add_executable(capkit_consumer main.cpp)
target_link_libraries(capkit_consumer PRIVATE capkit::capacity)
if(TARGET capkit::multibody)  # installed when capkit was built with its musculoskeletal layer
  target_link_libraries(capkit_consumer PRIVATE capkit::multibody)
  target_compile_definitions(capkit_consumer PRIVATE CAPKIT_CONSUMER_MULTIBODY)
endif()
