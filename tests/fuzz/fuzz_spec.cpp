// libFuzzer target: the experiment-spec parser. Any input must parse or raise InputError; any other
// exception, crash or sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/types.hpp"
#include "experiments/spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)strm::experiments::parseSpec(text, "fuzz.json", "fuzz");
  } catch (const strm::core::InputError&) {
  }
  return 0;
}
