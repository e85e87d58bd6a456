# capkit::multibody (multibody/): the multibody model and its Simbody evaluator.
# capkit::musculoskeletal: musculoskeletal models on it (YAML; wrap surfaces and muscles): l, L, N
# and the muscle force and velocity bounds on top of the multibody evaluation (no Simbody here).
add_subdirectory(multibody)
find_package(yaml-cpp REQUIRED CONFIG)
include(${PROJECT_SOURCE_DIR}/cmake/capkit_library.cmake)
capkit_library(musculoskeletal)
target_link_libraries(capkit_musculoskeletal PUBLIC capkit_multibody capkit_capacity Eigen3::Eigen
                      PRIVATE yaml-cpp)
