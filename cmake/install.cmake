# The installable package (`cmake --install build/release --prefix PREFIX`):
#   PREFIX/include/strm/{core,variants,environments,experiments}/...hpp
#   PREFIX/lib/libstrm_{core,variants,environments,experiments}.a, PREFIX/bin/strm,
#   PREFIX/share/strm/specs/*.json
#   PREFIX/lib/cmake/strm/strmConfig.cmake, strmConfigVersion.cmake, strm-<component>-targets.cmake
# Consumers: find_package(strm [COMPONENTS core variants environments experiments]) and link
# strm::core, strm::variants, strm::environments or strm::experiments. Each component is its own
# export set, so asking for `core` alone finds Eigen and nlohmann-json only (see strmConfig.cmake.in).
#
# Include paths: consumers write #include <strm/core/task_model.hpp> (PREFIX/include). Inside the
# tree, and so inside the installed headers, strm's own files include each other as "core/...",
# "variants/..." (the repository root is the build's include dir); the installed targets therefore
# also carry PREFIX/include/strm, which resolves those includes without rewriting 300 of them.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(STRM_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/strm)
target_include_directories(strm_core PUBLIC $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/strm>)

foreach(component core variants environments experiments)
  set_target_properties(strm_${component} PROPERTIES EXPORT_NAME ${component})
  install(TARGETS strm_${component} EXPORT strm-${component}-targets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT strm-${component}-targets NAMESPACE strm:: DESTINATION ${STRM_INSTALL_CMAKEDIR})
  # The library's headers; the benchmarks' helper and the shipped specs are not part of it.
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${component} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/strm
          FILES_MATCHING PATTERN "*.hpp" PATTERN "bench" EXCLUDE PATTERN "specs" EXCLUDE)
endforeach()
install(TARGETS strm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The shipped specs, for `strm reproduce` once the source tree is gone (PREFIX/share/strm/specs).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/experiments/specs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/strm/specs
        FILES_MATCHING PATTERN "*.json")

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/strmConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/strmConfig.cmake
                              INSTALL_DESTINATION ${STRM_INSTALL_CMAKEDIR})
# 0.x: a consumer asking for 0.1 accepts 0.1.z only.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/strmConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/strmConfig.cmake ${PROJECT_BINARY_DIR}/strmConfigVersion.cmake
        DESTINATION ${STRM_INSTALL_CMAKEDIR})
