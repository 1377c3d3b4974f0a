// Harness: `hic-sim sweep merge DIR` (sweep/sweep_runner.h merge_shards) on a directory built
// from the input: the bytes are split at "\n@@\n" into the files of N shards (N = 1 + the first
// byte % 3), in the order meta.json, csv, jsonl of shard 0, then shard 1, ... A merge may refuse
// (InputError) but must not crash, hang, loop on a count a file claims, or leave a temporary
// file behind.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "common/error.h"
#include "fuzz_entry.h"
#include "sweep/result_files.h"
#include "sweep/sweep_runner.h"

namespace fs = std::filesystem;

namespace {

const fs::path& work_dir() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("hic-fuzz-merge-" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const fs::path& dir = work_dir();
  for (const auto& entry : fs::directory_iterator(dir)) fs::remove_all(entry.path());
  const std::int64_t shards = 1 + data[0] % 3;
  const std::string text(hic::fuzz::as_text(data + 1, size - 1));
  std::size_t start = 0, file = 0;
  while (start <= text.size() && file < static_cast<std::size_t>(3 * shards)) {
    std::size_t end = text.find("\n@@\n", start);
    if (end == std::string::npos) end = text.size();
    const auto paths = hic::sweep::ResultPaths::in(
        dir.string(), hic::sweep::shard_stem(static_cast<std::int64_t>(file / 3), shards));
    const std::string& path = file % 3 == 0 ? paths.meta : file % 3 == 1 ? paths.csv : paths.jsonl;
    std::ofstream(path, std::ios::binary) << text.substr(start, end - start);
    start = end + 4;
    ++file;
  }
  std::ostringstream log;
  try {
    (void)hic::sweep::merge_shards(dir.string(), log);
  } catch (const hic::InputError&) {
  }
  for (const char* left : {"results.csv.merge", "results.jsonl.merge"}) {
    if (fs::exists(dir / left)) {
      std::cerr << "merge left " << left << " behind\n";
      std::abort();
    }
  }
  return 0;
}
