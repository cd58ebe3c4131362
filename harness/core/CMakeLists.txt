# solobench_core: the bottom layer that every other library may use and that uses none of
# them: the episode status, the RNG and content hashes, the strict JSON reader and the
# all-or-nothing output files.
file(GLOB CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(solobench_core ${CORE_SOURCES})
target_include_directories(solobench_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(solobench_core PUBLIC nlohmann_json::nlohmann_json)
