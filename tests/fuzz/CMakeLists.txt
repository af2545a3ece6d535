# libFuzzer targets (STRM_FUZZ=ON, preset `fuzz`, clang-14): the spec parser, the demonstrations
# parser, the task-model loader and the command-line parser. Only core, variants, environments
# and experiments' parsing sources are built (no OMPL). Seed corpora: tests/fuzz/<target>/.
set(STRM_PARSING_SOURCES
    ${PROJECT_SOURCE_DIR}/experiments/spec.cpp ${PROJECT_SOURCE_DIR}/experiments/params.cpp
    ${PROJECT_SOURCE_DIR}/experiments/families.cpp ${PROJECT_SOURCE_DIR}/experiments/cli/args.cpp
    ${PROJECT_SOURCE_DIR}/experiments/cli/trial_flags.cpp)
add_library(strm_parsing STATIC ${STRM_PARSING_SOURCES})
target_link_libraries(strm_parsing PUBLIC strm_variants strm_environments)
foreach(target spec demos task_model args)
  add_executable(fuzz_${target} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE strm_parsing)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endforeach()
