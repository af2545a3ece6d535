#pragma once
// Facts about this build, recorded in every run folder's meta.json.
#include <string_view>

namespace strm::experiments {

struct BuildInfo {
  /// Commit HEAD pointed at when the binary was built, "+dirty" when tracked files differed from
  /// it; "unknown" outside git.
  std::string_view git_sha;
  std::string_view compiler;    ///< compiler id and version
  std::string_view build_type;  ///< CMake build type (Release, RelWithDebInfo, ...)
  std::string_view cxx_flags;   ///< CMAKE_CXX_FLAGS plus the build type's flags
  std::string_view eigen, fcl, ompl, box2d, nlohmann_json;  ///< library versions
};

const BuildInfo& buildInfo();

}  // namespace strm::experiments
