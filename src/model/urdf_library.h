#pragma once
// The URDF chains of a process, each file read once per load: the scenario loader reads and
// parses the file, and the compiled model (engine/model.h), the plant and the design checks
// share that one parse. Parses are kept by the file's content (FNV-1a, common/fingerprint.h)
// the base and tip links and the treatment of links below the tip, so the variants of a sweep, each loaded anew, read the file but
// do not parse it again while it is unchanged. Thread-safe.
#include <cstdint>
#include <memory>
#include <string>

#include "model/urdf_chain.h"

namespace hic::model {

struct LoadedUrdf {
  std::string path;               // as given to load_urdf
  std::uint64_t content_hash = 0;  // FNV-1a 64 of the file's bytes
  UrdfChain chain;
};

// Reads `path` (one open), and parses it unless the same bytes were parsed for the same base
// and tip before. Throws hic::InputError as urdf_chain_from_file.
std::shared_ptr<const LoadedUrdf> load_urdf(const std::string& path, const std::string& base,
                                            const std::string& tip, bool lump_below_tip = true);

}  // namespace hic::model
