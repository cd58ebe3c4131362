# solobench_metrics: pure functions over numbers and trajectories.
file(GLOB METRICS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(solobench_metrics ${METRICS_SOURCES})
solobench_precompile(solobench_metrics)
target_include_directories(solobench_metrics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(solobench_metrics PUBLIC solobench_core Eigen3::Eigen)
