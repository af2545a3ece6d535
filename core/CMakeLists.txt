file(GLOB STRM_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/detail/*.cpp)
add_library(strm_core STATIC ${STRM_CORE_SOURCES})
# strm_options (warnings, sanitizers, the repository root as include dir) is for this tree's build
# only; the installed package's include dirs are set in cmake/install.cmake.
target_link_libraries(strm_core PUBLIC $<BUILD_INTERFACE:strm_options> Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads)
target_compile_features(strm_core PUBLIC cxx_std_20)
