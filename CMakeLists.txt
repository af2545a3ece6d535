cmake_minimum_required(VERSION 3.25)
project(strm VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Closed-loop global motion planning for learned tasks: a benchmark and ablation framework")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(STRM_WERROR "Treat warnings as errors" OFF)
option(STRM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(STRM_BUILD_BENCH "Build the Google Benchmark microbenchmarks" ON)
# The libFuzzer targets only (tests/fuzz/; preset `fuzz`, clang-14): nothing else is built.
option(STRM_FUZZ "Build only the libFuzzer targets of the parsers (needs clang)" OFF)
if(STRM_FUZZ)
  set(STRM_BUILD_TESTS OFF)
  set(STRM_BUILD_BENCH OFF)
endif()
set(STRM_SANITIZE "" CACHE STRING "Sanitizers to build with: '', 'address,undefined' or 'thread'")
# `import strm` (experiments/python/, docs/python.md): a pybind11 module linking the static
# libraries, which must then be position-independent. Not in sanitized or fuzzing builds (the
# interpreter would need the sanitizer runtime preloaded).
if(STRM_SANITIZE OR STRM_FUZZ)
  set(_strm_python_default OFF)
else()
  set(_strm_python_default ON)
endif()
option(STRM_BUILD_PYTHON "Build the Python module (import strm)" ${_strm_python_default})
if(STRM_BUILD_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  # Debian's interpreter, which has Debian's numpy, pandas and pytest: another python3 first on
  # PATH (a pyenv one, say) would have the module built for its own headers and the tests run
  # without those packages.
  if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
  endif()
endif()

include(cmake/dependencies.cmake)

add_library(strm_options INTERFACE)
target_compile_options(strm_options INTERFACE -Wall -Wextra -Wpedantic -Wno-deprecated-declarations)
target_include_directories(strm_options INTERFACE ${PROJECT_SOURCE_DIR})
if(STRM_WERROR)
  target_compile_options(strm_options INTERFACE -Werror)
endif()
if(CMAKE_POSITION_INDEPENDENT_CODE)
  # Position-independent code (for the Python module) would otherwise let every exported function
  # be interposed at load time, which keeps the compiler from inlining calls to it within its own
  # file; strm relies on no such interposition, so its -fPIC code is optimised as -fPIE code is.
  target_compile_options(strm_options INTERFACE -fno-semantic-interposition)
endif()
if(STRM_FUZZ)
  # Instrument everything for coverage and memory errors; the fuzzer's main is linked per target.
  target_compile_options(strm_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                                                -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(strm_options INTERFACE -fsanitize=address,undefined)
elseif(STRM_SANITIZE)
  target_compile_options(strm_options INTERFACE -fsanitize=${STRM_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(strm_options INTERFACE -fsanitize=${STRM_SANITIZE})
endif()

add_subdirectory(core)
add_subdirectory(variants)
add_subdirectory(environments)
if(STRM_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
add_subdirectory(experiments)
include(cmake/install.cmake)  # cmake --install: headers, libraries, strm, strmConfig.cmake
if(STRM_BUILD_PYTHON)
  add_subdirectory(experiments/python)
endif()

if(STRM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
