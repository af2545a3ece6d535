# tests/package: each component of the installed package asks only for what it needs. strm::core
# alone must bring Eigen and nlohmann-json only (no FCL, Box2D or OMPL searched for, no other strm
# target); the whole package must define every target, and strm::experiments (OMPL through
# strm::ompl) must link: strm_cli is the strm binary rebuilt from the installed library.
cmake_minimum_required(VERSION 3.25)
project(strm_components LANGUAGES CXX)

find_package(strm 0.1 REQUIRED COMPONENTS core)
foreach(t fcl box2d::box2d strm::ompl strm::variants strm::environments strm::experiments)
  if(TARGET ${t})
    message(FATAL_ERROR "find_package(strm COMPONENTS core) defined ${t}")
  endif()
endforeach()
foreach(v fcl_FOUND box2d_FOUND ompl_FOUND OMPL_FOUND Boost_FOUND)
  if(DEFINED ${v})
    message(FATAL_ERROR "find_package(strm COMPONENTS core) searched for a package it does not need (${v})")
  endif()
endforeach()
add_executable(strm_core_only core_only.cpp)
target_link_libraries(strm_core_only PRIVATE strm::core)

find_package(strm 0.1 REQUIRED)
foreach(t strm::core strm::variants strm::environments strm::experiments strm::ompl)
  if(NOT TARGET ${t})
    message(FATAL_ERROR "find_package(strm) did not define ${t}")
  endif()
endforeach()
add_executable(strm_cli cli.cpp)
target_link_libraries(strm_cli PRIVATE strm::experiments)
