# One GoogleTest executable per test file, mirroring the source tree (tests/core/test_x.cpp tests
# core/x.*). Each links everything; ctest labels carry the folder so a preset can pick a subset.
include(GoogleTest)
file(GLOB_RECURSE STRM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/test_*.cpp)
# Parsing GoogleTest, Eigen and nlohmann-json is most of a test file's compile time; with
# STRM_TEST_PCH one precompiled header of them serves every test target (REUSE_FROM needs the
# same flags and definitions in all of them, which they have). Off by default because a compiler
# cache needs extra settings to cache through it (ccache: sloppiness pch_defines,time_macros);
# the sanitizer presets and scripts/test.sh turn it on.
option(STRM_TEST_PCH "Precompile the headers every test includes" OFF)
set(strm_test_pch_owner "")
# A build whose test preset leaves out some labels need not compile their files: the asan preset
# names the one gtest label it excludes (faults: the sweep's fault injection, which runs strm as a
# child process many times).
set(STRM_SKIP_TEST_LABELS "" CACHE STRING "ctest-labels of test files this build does not compile")
# Compile options of the test files only, after the build type's (last wins): the asan preset and
# scripts/test.sh's release build compile them at -O1, which GCC 12 compiles in much less time
# than -O2, while the tests run about as fast. The libraries and strm keep the build type's
# optimisation.
set(STRM_TEST_COMPILE_OPTIONS "" CACHE STRING "Extra compile options of the test files")
foreach(src ${STRM_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  get_filename_component(dir ${src} DIRECTORY)
  get_filename_component(folder ${dir} NAME)
  set(target ${folder}_${name})
  # "// ctest-labels: threads" on a line of its own: see below.
  file(STRINGS ${src} extra REGEX "^// ctest-labels: ")
  string(REGEX REPLACE "^// ctest-labels: " "" extra_label "${extra}")
  if(extra AND extra_label IN_LIST STRM_SKIP_TEST_LABELS)
    continue()
  endif()
  add_executable(${target} ${src})
  target_link_libraries(${target} PRIVATE strm_experiments GTest::gtest GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE STRM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               STRM_BINARY_DIR="${PROJECT_BINARY_DIR}")
  target_compile_options(${target} PRIVATE ${STRM_TEST_COMPILE_OPTIONS})
  if(STRM_TEST_PCH AND strm_test_pch_owner)
    target_precompile_headers(${target} REUSE_FROM ${strm_test_pch_owner})
  elseif(STRM_TEST_PCH)
    target_precompile_headers(${target} PRIVATE <gtest/gtest.h> <Eigen/Dense> <nlohmann/json.hpp>
                              <algorithm> <filesystem> <fstream> <functional> <map> <memory>
                              <optional> <random> <sstream> <string> <vector>)
    set(strm_test_pch_owner ${target})
  endif()
  # A test file that starts threads says so in a line "// ctest-labels: threads"; the TSan preset
  # runs exactly those. gtest_discover_tests cannot carry a two-item LABELS list (CMake 3.25
  # splits it), so such a file's tests carry its one label instead of the folder's (the folder
  # is still the name's prefix: ctest -R '^experiments\.').
  set(labels ${folder})
  if(extra)
    set(labels ${extra_label})
    if(labels MATCHES " ")
      message(FATAL_ERROR "${src}: one label per ctest-labels line (got '${labels}')")
    endif()
  endif()
  # PRE_TEST: the tests are listed when ctest runs, not at build time, so a test binary that
  # cannot start (say, a sanitizer runtime on an unusual kernel) fails as a test, not the build.
  gtest_discover_tests(${target} TEST_PREFIX "${folder}." PROPERTIES LABELS ${labels}
                       DISCOVERY_TIMEOUT 60 DISCOVERY_MODE PRE_TEST)
endforeach()

# analysis/ (Python): plot_run.py on a synthetic run folder built from experiments/schema.hpp.
# It fails when /usr/bin/python3 lacks pandas or matplotlib (dependencies scripts/setup.sh
# installs).
add_test(NAME analysis.plot_run
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/analysis/run_analysis_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(analysis.plot_run PROPERTIES LABELS analysis TIMEOUT 300)

# slurm/: a single-node Slurm (munged, slurmctld, slurmd started by the script as root, stopped by
# pid) runs a 4-shard fixed-clock sweep with `strm slurm --submit`; the merged folder must equal a
# one-process sweep except the wall-time columns. It fails, naming the reason, where a daemon
# cannot start (not root, packages missing). scripts/test.sh runs it on the release build only.
add_test(NAME slurm.sharded_sweep
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/run_slurm_test.sh $<TARGET_FILE:strm>)
set_tests_properties(slurm.sharded_sweep PROPERTIES LABELS slurm TIMEOUT 900 RUN_SERIAL TRUE)

# The error catalogue: 60+ bad inputs through the real strm binary, each exit 2 with one line on
# stderr naming the problem and no file written (tests/experiments/error_catalogue.py).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME experiments.error_catalogue
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/experiments/error_catalogue.py
                 $<TARGET_FILE:strm>)
set_tests_properties(experiments.error_catalogue PROPERTIES LABELS "experiments;catalogue" TIMEOUT 600)

# package/: the installed package used as a library. Installs this build to a temporary prefix,
# builds tests/package/consumer (learn a model from a demonstrations file, plan one nav2d query;
# its cost must be finite and equal `strm plan`'s) and tests/package/components (strm::core
# without FCL, Box2D or OMPL; the CLI from the installed strm::experiments running an OMPL planner)
# outside the tree against it, and runs them. Needs the whole build (every installed target); not
# in sanitized builds (the consumer would need their link flags).
if(NOT STRM_SANITIZE)
  add_test(NAME package.consumer
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/run_package_test.sh ${PROJECT_SOURCE_DIR}
                   ${PROJECT_BINARY_DIR} ${CMAKE_COMMAND} "${CMAKE_GENERATOR}" ${CMAKE_CXX_COMPILER}
                   "${CMAKE_CXX_COMPILER_LAUNCHER}")
  set_tests_properties(package.consumer PROPERTIES LABELS package TIMEOUT 600)
endif()

# bench/: scripts/bench.sh writes strm_bench's JSON (with strm's build in its context) and
# Google Benchmark's compare.py reads it back; one cheap benchmark, no timing checked. Skipped
# (exit 77) without libbenchmark-tools and python3-scipy.
if(TARGET strm_bench)
  add_test(NAME bench.json_compare
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench/run_bench_test.sh ${PROJECT_SOURCE_DIR}
                   $<TARGET_FILE:strm_bench>)
  set_tests_properties(bench.json_compare PROPERTIES LABELS bench SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()

# docs/: the guides' example programs (docs/adding-a-policy.md, docs/adding-a-scenario.md) built
# and run, the guides' copies of their code checked against the files, and the results index and
# README headline tables checked against results/reference/ (analysis/reference_index.py).
# The examples run whole trials, which the release build covers; sanitized builds skip them.
if(NOT STRM_SANITIZE)
  add_executable(example_search_policy ${PROJECT_SOURCE_DIR}/docs/examples/custom_search_policy.cpp)
  add_executable(example_scenario ${PROJECT_SOURCE_DIR}/docs/examples/custom_scenario.cpp)
  foreach(example example_search_policy example_scenario)
    target_link_libraries(${example} PRIVATE strm_experiments)
  endforeach()
  add_test(NAME docs.example_policy
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/run_examples.sh policy
                   $<TARGET_FILE:example_search_policy> $<TARGET_FILE:strm>)
  add_test(NAME docs.example_scenario
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/run_examples.sh scenario
                   $<TARGET_FILE:example_scenario>)
  set_tests_properties(docs.example_policy docs.example_scenario PROPERTIES LABELS docs TIMEOUT 300)
endif()
add_test(NAME docs.guide_snippets
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/guide_snippets.py --check
                 ${PROJECT_SOURCE_DIR})
add_test(NAME analysis.reference_index
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/analysis/reference_index.py --check
                 --source ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.guide_snippets analysis.reference_index PROPERTIES LABELS analysis
                     TIMEOUT 120)

# python/: pytest (Debian's python3-pytest) on strm's Python module (docs/python.md), the results
# database (strm db) round trip, the notebook-sized example in docs/examples/, and OMPL's own
# ompl_benchmark_statistics (Debian's ompl-demos) reading strm baseline's --ompl-log progress.
# PYTHONPATH is the build's python/ folder, as the README's quick start says.
if(STRM_BUILD_PYTHON)
  foreach(entry "python.module:test_module.py" "python.sweep:test_sweep.py"
                "db.round_trip:test_db.py" "docs.python_example:test_example.py"
                "baseline.ompl_progress:test_ompl_progress.py")
    string(REPLACE ":" ";" entry ${entry})
    list(GET entry 0 name)
    list(GET entry 1 file)
    add_test(NAME ${name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/python/${file})
    set_tests_properties(${name} PROPERTIES LABELS python TIMEOUT 900 ENVIRONMENT
      "PYTHONPATH=${PROJECT_BINARY_DIR}/python;STRM_BINARY=$<TARGET_FILE:strm>;STRM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endforeach()
endif()
