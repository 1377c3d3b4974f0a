#pragma once
// The entry point every harness in tests/fuzz defines, in libFuzzer's form: libFuzzer calls it
// with mutated inputs (HIC_SIM_FUZZ=ON, scripts/fuzz.sh); replay_main.cpp calls it with each
// file of the regression corpus in the normal build. An input the program rejects must raise
// hic::InputError (caught here); anything else that escapes (another exception, a crash, a
// sanitizer report, a hang) is a finding.
#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace hic::fuzz {
inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}
}  // namespace hic::fuzz
