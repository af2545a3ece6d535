# The strm command line: one file per subcommand in cli/ (cmd_*.cpp), dispatched by cli/commands.cpp;
# everything but main.cpp is a library so tests can run commands in-process.
file(GLOB STRM_EXPERIMENTS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/baselines/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
list(REMOVE_ITEM STRM_EXPERIMENTS_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp)
# The paper's figures: one JSON file that analysis/ reads too, compiled in as a string.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/paper_figures.json STRM_PAPER_FIGURES_JSON)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/paper_figures.cpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/paper_figures.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
             ${CMAKE_CURRENT_SOURCE_DIR}/paper_figures.json)
add_library(strm_experiments STATIC ${STRM_EXPERIMENTS_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp
                                    ${CMAKE_CURRENT_BINARY_DIR}/git_sha.cpp
                                    ${CMAKE_CURRENT_BINARY_DIR}/paper_figures.cpp)
# OMPL 1.5.2 exports variables, not a target: strm_ompl wraps them here, and the installed
# package's strmConfig.cmake makes the same target, strm::ompl, from the consumer's find_package.
target_link_libraries(strm_experiments PUBLIC strm_variants strm_environments
                      $<BUILD_INTERFACE:strm_ompl> $<INSTALL_INTERFACE:strm::ompl>)
# strm db (results_db.cpp): SQLite for the database, zlib for a gzipped cycles.csv.gz.
target_link_libraries(strm_experiments PRIVATE SQLite::SQLite3 ZLIB::ZLIB)
# Default location of experiments/specs for `strm reproduce` (overridable with --specs).
target_compile_definitions(strm_experiments PRIVATE STRM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The commit is read at every build, not at configure time (meta.json must name the commit the
# binary was built from); everything else in build_info.cpp is fixed at configure time.
add_custom_target(strm_git_sha
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/git_sha.cpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/git_sha.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/git_sha.cpp
  COMMENT "Recording the git commit")
add_dependencies(strm_experiments strm_git_sha)
string(TOUPPER "${CMAKE_BUILD_TYPE}" _bt)
set(STRM_BUILD_TYPE_FLAGS "${CMAKE_CXX_FLAGS_${_bt}}")
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/build_info.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp @ONLY)

add_executable(strm ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp)
target_link_libraries(strm PRIVATE strm_experiments)
set_target_properties(strm PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

if(STRM_BUILD_BENCH)
  file(GLOB STRM_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
  if(STRM_BENCH_SOURCES)
    add_executable(strm_bench ${STRM_BENCH_SOURCES})
    target_link_libraries(strm_bench PRIVATE strm_experiments benchmark::benchmark)  # main: bench_main.cpp
    # UNITY_BUILD OFF: the benchmark files each keep file-local helpers of the same names.
    set_target_properties(strm_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}
                                                UNITY_BUILD OFF)
  endif()
endif()
