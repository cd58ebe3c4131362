cmake_minimum_required(VERSION 3.22)
project(solobench VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the physics loop is the product, and Debug is ~10x slower.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SOLOBENCH_WERROR "Treat warnings as errors (on in CI)" OFF)
option(SOLOBENCH_BUILD_TESTS "Build the GoogleTest suite" ON)

add_compile_options(-Wall -Wextra)
# GCC 12's -Wrestrict misfires on ordinary std::string concatenation (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(SOLOBENCH_WERROR)
  add_compile_options(-Werror)
endif()

# libFuzzer targets (tests/fuzz, scripts/fuzz): clang only. Every library gets libFuzzer's
# coverage instrumentation (fuzzer-no-link) and, unless SOLOBENCH_SANITIZE says otherwise,
# AddressSanitizer and UBSan, so that a bad read, a leak or undefined behaviour is a crash the
# fuzzer reports and keeps; the fuzz targets alone link libFuzzer's main.
set(SOLOBENCH_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined")
option(SOLOBENCH_FUZZ "Build the libFuzzer targets of tests/fuzz (clang)" OFF)
if(SOLOBENCH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SOLOBENCH_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  if(NOT SOLOBENCH_SANITIZE)
    set(SOLOBENCH_SANITIZE "address,undefined")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Sanitizers for every target, compile and link alike (scripts/sanitize, docs/testing.md): a
# list such as "address,undefined" (commas or semicolons), empty for none. Frame pointers keep
# the reports' stacks whole, and -fno-sanitize-recover=all makes every finding end the test
# with a failure instead of a line in its log that nobody reads.
if(SOLOBENCH_SANITIZE)
  string(REPLACE ";" "," solobench_sanitizers "${SOLOBENCH_SANITIZE}")
  set(solobench_sanitize_flags -fsanitize=${solobench_sanitizers} -fno-omit-frame-pointer
                               -fno-sanitize-recover=all)
  add_compile_options(${solobench_sanitize_flags})
  add_link_options(${solobench_sanitize_flags})
  # ASan's instrumentation hides from GCC 12's flow analysis that libstdc++'s <regex> sets the
  # std::function it moves, so -Wmaybe-uninitialized fires inside the standard library headers.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()

include(cmake/Dependencies.cmake)

# Precompiled headers: nlohmann/json, Eigen and (in tests) GoogleTest reach nearly every
# translation unit and each costs seconds to parse; compiling them once per target instead of
# once per file is most of a fresh build's time on 2 cores. SOLOBENCH_PCH=OFF builds without
# them (which also checks that every file includes what it uses).
option(SOLOBENCH_PCH "Precompile the heavy third-party headers" ON)
# With <string> from a precompiled header, GCC 12 no longer treats libstdc++'s inlined
# char_traits copies as system-header code and reports its known false positives there
# (GCC bug 105651: -Wstringop-overflow, -Warray-bounds); the SOLOBENCH_PCH=OFF build keeps both.
if(SOLOBENCH_PCH AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION
                                                              VERSION_LESS 13)
  add_compile_options(-Wno-stringop-overflow -Wno-array-bounds)
endif()
# Two precompiled headers for the whole build: one for the libraries (and the executable), one
# with GoogleTest for the test binaries; every target reuses one of them, so each is compiled
# once. A target compiled with other definitions still reuses it: the definitions that differ
# (BT_USE_DOUBLE_PRECISION, ONNX_ML, SOLOBENCH_*) appear in none of these headers.
function(solobench_precompile target)
  if(NOT SOLOBENCH_PCH)
    return()
  endif()
  if("GTEST" IN_LIST ARGN)
    target_precompile_headers(${target} REUSE_FROM solobench_pch_tests)
  else()
    target_precompile_headers(${target} REUSE_FROM solobench_pch)
  endif()
endfunction()
if(SOLOBENCH_PCH)
  set(SOLOBENCH_PCH_HEADERS <algorithm> <functional> <map> <memory> <string> <vector>
                            <nlohmann/json.hpp> <Eigen/Core> <Eigen/Geometry>)
  add_library(solobench_pch OBJECT cmake/pch.cc)
  target_link_libraries(solobench_pch PRIVATE nlohmann_json::nlohmann_json Eigen3::Eigen)
  target_precompile_headers(solobench_pch PRIVATE ${SOLOBENCH_PCH_HEADERS})
endif()

# Unity builds: each target's sources compiled in batches of 8 as one translation unit, so the
# headers and the template code they share (nlohmann::json above all) are compiled once per
# batch instead of once per file (a fresh -j2 build on 2 cores: 520 s file by file, 236 s in
# batches). Files stay standalone (helpers in anonymous namespaces have names unique within
# their target), and SOLOBENCH_UNITY=OFF builds them one by one, quicker when editing one file.
option(SOLOBENCH_UNITY "Compile each target's sources in batches (unity build)" ON)
set(CMAKE_UNITY_BUILD ${SOLOBENCH_UNITY})
set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)

# Where robots/ lives in the source tree; the binary also accepts --robots-dir or
# SOLOBENCH_ROBOTS_DIR so an installed copy can point elsewhere.
set(SOLOBENCH_ROBOTS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/robots")

# harness/core first: the bottom layer, below metrics, reports, robots and sim
add_subdirectory(harness/core)
add_subdirectory(metrics)
add_subdirectory(reports)
add_subdirectory(robots)
# render/ before harness/: the CLI links it when it is there
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()
add_subdirectory(harness)

if(SOLOBENCH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
