# capkit::multibody — multibody models (bodies, joints, coordinates, couplers, frames, markers,
# postures) and their Simbody evaluator: J, J6, M, gravity and the body kinematics at a posture.
# Simbody stays inside src/*.cpp; public headers expose Eigen types only.
find_package(Simbody REQUIRED CONFIG)
include(${PROJECT_SOURCE_DIR}/cmake/capkit_library.cmake)
capkit_library(multibody)
# Simbody inline functions compiled here must not interpose on libSimTKcommon's own copies (they did,
# and crashed in realizeTopology): keep inline symbols local to this library.
set_target_properties(capkit_multibody PROPERTIES VISIBILITY_INLINES_HIDDEN ON)
# Simbody's imported targets carry no -std flag (its pkg-config file adds -std=c++11: not used).
target_link_libraries(capkit_multibody PUBLIC capkit_capacity Eigen3::Eigen
                      PRIVATE SimTKsimbody SimTKmath SimTKcommon)
