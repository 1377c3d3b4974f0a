#pragma once
// A path with an embedded NUL ("arm.urdf\u0000.x" in a JSON string, "a\0b" from Python) would
// be cut at the NUL by every system call, so another file than the one named would be read or
// written: refused wherever a path reaches the operating system (docs/reliability.md).
#include <string>
#include <string_view>

#include "common/error.h"

namespace hic {

inline void refuse_nul_in_path(std::string_view path, const std::string& what = "the path") {
  const std::size_t nul = path.find('\0');
  if (nul == std::string_view::npos) return;
  std::string shown(path.substr(0, nul));
  throw InputError(what + " '" + shown + "\\u0000...' holds a NUL character (at byte " +
                   std::to_string(nul) + "); a file name cannot");
}

}  // namespace hic
