#pragma once
// FNV-1a, 64 bit: a stable hash of texts (a sweep's inputs, a URDF file's content), so that
// --resume and merge never join the outputs of two different sweeps and a parsed URDF is
// reused only for the same bytes. Not cryptographic; collisions between two real input files
// are not a concern.
#include <cstdint>
#include <string_view>

namespace hic {

class Fingerprint {
 public:
  void add(std::string_view text) {
    for (const unsigned char c : text) {
      value_ ^= c;
      value_ *= 1099511628211ULL;
    }
    value_ ^= 0xff;  // separates consecutive texts
    value_ *= 1099511628211ULL;
  }
  std::uint64_t value() const { return value_; }

 private:
  std::uint64_t value_ = 14695981039346656037ULL;
};

}  // namespace hic
