#pragma once
// The nav2d family's task model (learned from demonstration seed 0), learned once per test process.
#include "core/task_model.hpp"
#include "experiments/families.hpp"

namespace strm::testing {

inline const core::TaskModel& nav2dModel() {
  static const core::TaskModel model = [] {
    const experiments::Family& f = experiments::family("nav2d");
    return core::learnTaskModel(f.demonstrations(0), f.learn);
  }();
  return model;
}

}  // namespace strm::testing
