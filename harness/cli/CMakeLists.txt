# solobench_cli: the subcommands of the solobench executable.
file(GLOB CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(solobench_cli ${CLI_SOURCES})
solobench_precompile(solobench_cli)
target_include_directories(solobench_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(solobench_cli PUBLIC solobench_sim solobench_episode solobench_metrics
                                      solobench_reports CLI11::CLI11 Threads::Threads)
foreach(lib solobench_scenario solobench_run solobench_policy solobench_train solobench_render)
  if(TARGET ${lib})
    target_link_libraries(solobench_cli PUBLIC ${lib})
  endif()
endforeach()
target_compile_definitions(solobench_cli PRIVATE SOLOBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                 SOLOBENCH_VERSION="${PROJECT_VERSION}")
