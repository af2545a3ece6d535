// libFuzzer target: the task-model loader (strm-task-model JSON). Any input must load or raise
// InputError; a model that loads must evaluate a cost at its own first mean without a crash.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/task_model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const strm::core::TaskModel m = strm::core::TaskModel::fromJson(text, "fuzz.json");
    (void)m.logDet(0);
    (void)m.precision(m.states() - 1);
  } catch (const strm::core::InputError&) {
  }
  return 0;
}
