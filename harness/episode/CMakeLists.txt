# solobench_episode: commands, policy backends and the episode loop (observe -> act -> step ->
# record), ending in an EpisodeRecord.
file(GLOB EPISODE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(solobench_episode ${EPISODE_SOURCES})
solobench_precompile(solobench_episode)
target_include_directories(solobench_episode PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(solobench_episode PUBLIC solobench_sim solobench_metrics
                                          nlohmann_json::nlohmann_json)
