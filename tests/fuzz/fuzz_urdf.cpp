// Harness: the URDF reader (model/urdf_chain.h with model/urdf_validation.h), XML text in. The
// chain is taken from the first <link> to the last one named in the text (the shipped robots'
// base and tip), so mutations reach the tree walk, the value checks and the KDL conversion.
#include <cstdint>
#include <string>

#include "common/error.h"
#include "fuzz_entry.h"
#include "model/urdf_chain.h"

namespace {

// The names of the first and the last `<link name="...">` of the text.
std::pair<std::string, std::string> first_and_last_link(const std::string& text) {
  std::string first, last;
  const std::string tag = "<link name=\"";
  for (std::size_t at = text.find(tag); at != std::string::npos; at = text.find(tag, at + 1)) {
    const std::size_t start = at + tag.size();
    const std::size_t end = text.find('"', start);
    if (end == std::string::npos) break;
    last = text.substr(start, end - start);
    if (first.empty()) first = last;
  }
  return {first, last};
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(hic::fuzz::as_text(data, size));
  const auto [base, tip] = first_and_last_link(text);
  try {
    (void)hic::model::urdf_chain_from_text(text, base, tip, "fuzz.urdf");
  } catch (const hic::InputError&) {
  }
  return 0;
}
