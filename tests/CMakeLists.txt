find_package(GTest REQUIRED)
include(GoogleTest)

if(SOLOBENCH_PCH)
  add_library(solobench_pch_tests OBJECT ${PROJECT_SOURCE_DIR}/cmake/pch.cc)
  target_link_libraries(solobench_pch_tests PRIVATE nlohmann_json::nlohmann_json Eigen3::Eigen
                                                    GTest::gtest)
  target_precompile_headers(solobench_pch_tests PRIVATE ${SOLOBENCH_PCH_HEADERS} <gtest/gtest.h>)
endif()

# One test binary per source folder; each *_test.cc in it mirrors a source file.
function(solobench_test_folder name folder)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cc)
  if(NOT srcs)
    return()
  endif()
  foreach(lib ${ARGN})
    if(NOT TARGET ${lib})
      return()
    endif()
  endforeach()
  # binaries that make policies get every backend registered before their tests run
  if(name MATCHES "^(policy|train|run|cli|render|e2e)_tests$")
    list(APPEND srcs ${CMAKE_CURRENT_SOURCE_DIR}/register_backends.cc)
  endif()
  add_executable(${name} ${srcs})
  if(NOT name MATCHES "^(core|robots)_tests$")  # these two see no Eigen
    solobench_precompile(${name} GTEST)
  endif()
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    SOLOBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SOLOBENCH_BINARY="$<TARGET_FILE:solobench>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

solobench_test_folder(core_tests harness/core solobench_core)
solobench_test_folder(robots_tests robots solobench_robots)
solobench_test_folder(sim_tests harness/sim solobench_sim)
# the cross-engine test: MuJoCo reads each URDF itself and is the reference for the dynamics
find_package(mujoco REQUIRED CONFIG)
target_link_libraries(sim_tests PRIVATE mujoco::mujoco)
solobench_test_folder(episode_tests harness/episode solobench_episode)
solobench_test_folder(scenario_tests harness/scenario solobench_scenario)
solobench_test_folder(policy_tests harness/policy solobench_policy)
solobench_test_folder(train_tests harness/train solobench_train)
solobench_test_folder(run_tests harness/run solobench_run)
solobench_test_folder(cli_tests harness/cli solobench_cli)
solobench_test_folder(metrics_tests metrics solobench_metrics)
solobench_test_folder(reports_tests reports solobench_reports)
solobench_test_folder(render_tests render solobench_render solobench_policy)
solobench_test_folder(e2e_tests e2e solobench_run)

# the fuzz targets, and their replay of seeds and regressions in every build
add_subdirectory(fuzz)
