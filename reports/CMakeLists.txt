# solobench_reports: formatting of tables for people and machines.
file(GLOB REPORTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(solobench_reports ${REPORTS_SOURCES})
solobench_precompile(solobench_reports)
target_include_directories(solobench_reports PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(solobench_reports PUBLIC solobench_metrics nlohmann_json::nlohmann_json)
target_compile_definitions(solobench_reports PRIVATE
  SOLOBENCH_VERSION="${PROJECT_VERSION}" SOLOBENCH_BUILD_TYPE="$<CONFIG>")
