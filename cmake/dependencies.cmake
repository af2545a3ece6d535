# Every third-party package comes from Debian 12. A missing one stops configuration with the apt
# package that provides it (scripts/setup.sh installs them all).
function(strm_require found_var what apt_package)
  if(NOT ${found_var})
    message(FATAL_ERROR "strm: ${what} not found; install it with: apt-get install ${apt_package} "
                        "(or run scripts/setup.sh, which installs every dependency)")
  endif()
endfunction()

find_package(Eigen3 3.3 QUIET NO_MODULE)
strm_require(Eigen3_FOUND "Eigen3" libeigen3-dev)
find_package(nlohmann_json 3 QUIET)
strm_require(nlohmann_json_FOUND "nlohmann_json" nlohmann-json3-dev)
find_package(fcl QUIET)
strm_require(fcl_FOUND "FCL" libfcl-dev)
find_package(box2d QUIET)
strm_require(box2d_FOUND "Box2D" libbox2d-dev)
# OMPL 1.5.2 on Debian exports variables only (no ompl::ompl target).
find_package(ompl QUIET)
strm_require(OMPL_FOUND "OMPL" "libompl-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev")
find_package(Boost 1.74 QUIET COMPONENTS serialization filesystem system)
strm_require(Boost_FOUND "Boost (graph, serialization, filesystem, system)"
             "libboost-dev libboost-graph-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev")
find_package(Threads REQUIRED)
if(STRM_BUILD_TESTS)
  find_package(GTest QUIET)
  strm_require(GTest_FOUND "GoogleTest" "libgtest-dev googletest")
endif()
if(STRM_BUILD_BENCH)
  find_package(benchmark QUIET)
  strm_require(benchmark_FOUND "Google Benchmark" libbenchmark-dev)
endif()

add_library(strm_ompl INTERFACE)
target_include_directories(strm_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(strm_ompl INTERFACE ${OMPL_LIBRARIES} Boost::serialization Boost::filesystem Boost::system)
