# solobench_run: episode jobs, the thread-pool executor, progress and the SQLite result store.
file(GLOB RUN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
if(NOT RUN_SOURCES)
  return()
endif()
find_package(SQLite3 REQUIRED)
add_library(solobench_run ${RUN_SOURCES})
solobench_precompile(solobench_run)
target_include_directories(solobench_run PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(solobench_run PUBLIC solobench_policy solobench_episode solobench_reports
                                      SQLite::SQLite3
                                      Threads::Threads)
if(TARGET solobench_scenario)
  target_link_libraries(solobench_run PUBLIC solobench_scenario)
endif()
