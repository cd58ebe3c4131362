add_subdirectory(sim)
add_subdirectory(episode)
add_subdirectory(scenario)
add_subdirectory(run)
add_subdirectory(cli)

add_executable(solobench main.cc)
target_link_libraries(solobench PRIVATE solobench_cli)
