# solobench_robots: robot.json loading and the robot folders themselves.
file(GLOB ROBOTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(solobench_robots ${ROBOTS_SOURCES})
target_include_directories(solobench_robots PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(solobench_robots PUBLIC solobench_core nlohmann_json::nlohmann_json)
target_compile_definitions(solobench_robots PRIVATE
  SOLOBENCH_ROBOTS_DIR="${SOLOBENCH_ROBOTS_DIR}")
