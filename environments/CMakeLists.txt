file(GLOB_RECURSE STRM_ENV_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(STRM_ENV_SOURCES)
  add_library(strm_environments STATIC ${STRM_ENV_SOURCES})
  # FCL and Box2D are used in .cpp files only (no installed header includes them).
  target_link_libraries(strm_environments PUBLIC strm_core PRIVATE fcl box2d::box2d)
else()
  add_library(strm_environments INTERFACE)
  target_link_libraries(strm_environments INTERFACE strm_core fcl box2d::box2d)
endif()
