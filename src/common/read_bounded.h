#pragma once
// Reading a whole input file (scenario, sweep, URDF) with a size bound, so that a path naming a
// device or a huge file by mistake (`hic-sim validate /dev/zero`) ends with a located error
// instead of reading until memory runs out (docs/reliability.md, "Input limits").
#include <cstddef>
#include <fstream>
#include <optional>
#include <string>

#include "common/error.h"
#include "common/path_check.h"

namespace hic {

// The shipped scenarios are a few kB and the PUMA's URDF 6 kB.
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{64} << 20;  // 64 MiB

// The file's bytes. InputError at `path` (exit code 2) with `cannot_open` when it cannot be
// opened, "cannot read the file" on a read error, and the bound when it is larger.
inline std::string read_bounded(const std::string& path, const std::string& cannot_open,
                                std::size_t limit = kMaxInputFileBytes) {
  refuse_nul_in_path(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(cannot_open, Location{path, "", std::nullopt});
  std::string text;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > limit) {
      throw InputError("the file is larger than " + std::to_string(limit >> 20) +
                           " MiB, the limit for an input file",
                       Location{path, "", std::nullopt});
    }
  }
  if (in.bad()) throw InputError("cannot read the file", Location{path, "", std::nullopt});
  return text;
}

}  // namespace hic
