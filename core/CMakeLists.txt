file(GLOB STRM_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/detail/*.cpp)
add_library(strm_core STATIC ${STRM_CORE_SOURCES})
target_link_libraries(strm_core PUBLIC strm_options Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads)
