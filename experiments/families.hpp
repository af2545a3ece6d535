#pragma once
// The scenario families an experiment can name ("nav2d", "baxter"): each brings its demonstrator,
// test-case generator, learning settings and planner defaults. Registered explicitly.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/demonstration.hpp"
#include "core/executor.hpp"
#include "core/scenario.hpp"
#include "core/task_model.hpp"
#include "variants/variant.hpp"

namespace strm::experiments {

struct Family {
  std::string name;
  std::string description;
  std::function<core::DemoSet(long seed)> demonstrations;
  std::function<std::unique_ptr<core::Scenario>(long seed)> scenario;
  /// p(q) of the family's robot, for demonstration files without task points.
  std::function<core::Vec(const core::Vec&)> task_point;
  core::LearnSettings learn;
  variants::PlannerSettings planner;
  core::ExecutorSettings executor;
  std::vector<long> default_seeds;
};

/// Every family, in a fixed order.
const std::vector<Family>& families();
/// The family called `name`; InputError listing the known names otherwise.
const Family& family(const std::string& name);

}  // namespace strm::experiments
