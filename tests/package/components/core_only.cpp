// Built against strm::core alone (tests/package/): reads a task model and a demonstrations file.
// usage: strm_core_only MODEL.json DEMOS.json
#include <cstdio>
#include <exception>

#include <strm/core/demonstration.hpp>
#include <strm/core/task_model.hpp>

int main(int argc, char** argv) try {
  if (argc != 3) {
    std::fprintf(stderr, "usage: strm_core_only MODEL.json DEMOS.json\n");
    return 2;
  }
  const strm::core::TaskModel model = strm::core::TaskModel::load(argv[1]);
  const strm::core::DemoSet demos = strm::core::loadDemoSet(argv[2]);
  std::printf("model: %d states, %d features; demonstrations: %zu\n", model.states(),
              model.featureDim(), demos.demos.size());
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "strm_core_only: %s\n", e.what());
  return 2;
}
