find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per source folder; each *_test.cc in it mirrors a source file.
function(solobench_test_folder name folder)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cc)
  if(NOT srcs)
    return()
  endif()
  add_executable(${name} ${srcs})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SOLOBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SOLOBENCH_BINARY="$<TARGET_FILE:solobench>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

solobench_test_folder(robots_tests robots solobench_robots)
solobench_test_folder(sim_tests harness/sim solobench_sim)
solobench_test_folder(cli_tests harness/cli solobench_cli)
solobench_test_folder(metrics_tests metrics solobench_metrics)
solobench_test_folder(reports_tests reports solobench_reports)
solobench_test_folder(render_tests render solobench_render)
solobench_test_folder(e2e_tests e2e solobench_robots)
