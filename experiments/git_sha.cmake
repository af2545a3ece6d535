# Writes OUT (a C++ file defining strm::experiments::buildGitSha()) with the commit HEAD points at
# in SOURCE_DIR, "+dirty" appended when tracked files differ from it. Run at every build (see
# experiments/CMakeLists.txt); the file is rewritten only when the text changes, so an unchanged
# commit recompiles nothing.
execute_process(COMMAND git rev-parse HEAD WORKING_DIRECTORY ${SOURCE_DIR}
                OUTPUT_VARIABLE sha OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE rc)
# A source tree unpacked inside another repository must not record that repository's commit.
execute_process(COMMAND git rev-parse --show-toplevel WORKING_DIRECTORY ${SOURCE_DIR}
                OUTPUT_VARIABLE top OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
get_filename_component(top "${top}" REALPATH)
get_filename_component(src "${SOURCE_DIR}" REALPATH)
if(NOT rc EQUAL 0 OR NOT sha OR NOT top STREQUAL src)
  set(sha unknown)
else()
  execute_process(COMMAND git --no-optional-locks status --porcelain --untracked-files=no
                  WORKING_DIRECTORY ${SOURCE_DIR}
                  OUTPUT_VARIABLE dirty OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(dirty)
    string(APPEND sha "+dirty")
  endif()
endif()
set(text "// Generated at build time by experiments/git_sha.cmake.\nnamespace strm::experiments {\nconst char* buildGitSha() { return \"${sha}\"; }\n}  // namespace strm::experiments\n")
if(EXISTS ${OUT})
  file(READ ${OUT} old)
endif()
if(NOT old STREQUAL text)
  file(WRITE ${OUT} "${text}")
endif()
