cmake_minimum_required(VERSION 3.25)
project(strm_consumer LANGUAGES CXX)

# strm installed with `cmake --install build/release --prefix PREFIX`; configure this project
# with -DCMAKE_PREFIX_PATH=PREFIX. Only the components used are asked for, so OMPL is not needed.
find_package(strm 0.1 REQUIRED COMPONENTS variants environments)

add_executable(strm_consumer main.cpp)
target_link_libraries(strm_consumer PRIVATE strm::variants strm::environments)
