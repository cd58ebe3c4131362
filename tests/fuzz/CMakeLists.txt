# The fuzz targets (docs/testing.md): one <name>_fuzz.cc per loader, each defining
# LLVMFuzzerTestOneInput. Every build links each with replay_main.cc into <name>_replay, and
# ctest runs that on the target's seeds (make-seeds) and on every input in regressions/<name>/
# that once made it fail, so the default GCC suite re-checks them. With SOLOBENCH_FUZZ (clang),
# each is also a libFuzzer binary <name>_fuzz, which scripts/fuzz runs.
set(fuzz_targets scenario robot policy store)
set(fuzz_libs_scenario solobench_run)
set(fuzz_libs_robot solobench_sim)
set(fuzz_libs_policy solobench_policy)
set(fuzz_libs_store solobench_run)

set(fuzz_seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds)
add_test(NAME fuzz_seeds COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/make-seeds ${fuzz_seeds})
set_tests_properties(fuzz_seeds PROPERTIES FIXTURES_SETUP fuzz_seeds LABELS fuzz)

foreach(name ${fuzz_targets})
  set(libs ${fuzz_libs_${name}})
  if(NOT TARGET ${libs})
    continue()
  endif()
  set(definitions SOLOBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

  add_executable(${name}_replay ${name}_fuzz.cc replay_main.cc)
  target_link_libraries(${name}_replay PRIVATE ${libs})
  target_compile_definitions(${name}_replay PRIVATE ${definitions})
  add_test(NAME fuzz_replay_${name}
           COMMAND ${name}_replay ${fuzz_seeds}/${name}
                   ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  set_tests_properties(fuzz_replay_${name} PROPERTIES FIXTURES_REQUIRED fuzz_seeds LABELS fuzz)

  if(SOLOBENCH_FUZZ)
    # the libraries are built with -fsanitize=fuzzer-no-link (../../CMakeLists.txt); this adds
    # libFuzzer's main
    add_executable(${name}_fuzz ${name}_fuzz.cc)
    target_link_libraries(${name}_fuzz PRIVATE ${libs})
    target_compile_definitions(${name}_fuzz PRIVATE ${definitions})
    target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
