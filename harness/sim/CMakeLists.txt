# solobench_sim: the Bullet world: robot builder, terrain, actuators, disturbances,
# randomization, observations and termination.
file(GLOB SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(solobench_sim ${SIM_SOURCES})
solobench_precompile(solobench_sim)
target_include_directories(solobench_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(solobench_sim PUBLIC solobench_robots PkgConfig::BULLET Eigen3::Eigen
                                      PRIVATE PkgConfig::URDFDOM)
