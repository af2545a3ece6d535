// libFuzzer target: the demonstrations parser (strm-demos JSON), with and without a task-point
// function. Any input must parse or raise InputError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/demonstration.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const strm::core::PointFunction identity = [](const strm::core::Vec& q) { return q; };
  try {
    (void)strm::core::parseDemoSet(text, "fuzz.json",
                                   size % 2 ? identity : strm::core::PointFunction{});
  } catch (const strm::core::InputError&) {
  }
  return 0;
}
