# solobench_scenario: scenario files (JSON Schema validation, extends, --set, sweeps) into specs.
file(GLOB SCENARIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
if(NOT SCENARIO_SOURCES)
  return()
endif()
add_library(solobench_scenario ${SCENARIO_SOURCES})
solobench_precompile(solobench_scenario)
target_include_directories(solobench_scenario PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(solobench_scenario PUBLIC solobench_episode solobench_sim
                                           nlohmann_json::nlohmann_json)
target_compile_definitions(solobench_scenario PRIVATE
  SOLOBENCH_SCHEMA_DIR="${PROJECT_SOURCE_DIR}/scenarios/schema")
