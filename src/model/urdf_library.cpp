#include "model/urdf_library.h"

#include <map>
#include <mutex>
#include <tuple>

#include "common/fingerprint.h"
#include "common/read_bounded.h"

namespace hic::model {
namespace {

// A sweep uses a handful of URDF files; beyond this many parses the library starts afresh.
constexpr std::size_t kKeptParses = 16;

using Key = std::tuple<std::uint64_t, std::string, std::string, bool>;  // content, base, tip, lump

struct Library {
  std::mutex mutex;
  std::map<Key, std::shared_ptr<const LoadedUrdf>> parses;
};

Library& library() {
  static Library instance;
  return instance;
}

}  // namespace

std::shared_ptr<const LoadedUrdf> load_urdf(const std::string& path, const std::string& base,
                                            const std::string& tip, bool lump_below_tip) {
  const std::string text = read_bounded(path, "cannot read the URDF file");
  Fingerprint hash;
  hash.add(text);
  const Key key{hash.value(), base, tip, lump_below_tip};
  Library& lib = library();
  {
    const std::lock_guard<std::mutex> lock(lib.mutex);
    const auto found = lib.parses.find(key);
    if (found != lib.parses.end() && found->second->path == path) return found->second;
  }
  auto loaded = std::make_shared<LoadedUrdf>();
  loaded->path = path;
  loaded->content_hash = hash.value();
  loaded->chain = urdf_chain_from_text(text, base, tip, path, lump_below_tip);
  const std::lock_guard<std::mutex> lock(lib.mutex);
  if (lib.parses.size() >= kKeptParses) lib.parses.clear();
  lib.parses[key] = loaded;
  return loaded;
}

}  // namespace hic::model
