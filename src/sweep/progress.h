#pragma once
// What a sweep says while it runs, on stderr: a bar redrawn in place when stderr is a
// terminal (done/total, rate, ETA, failures so far), otherwise nothing until one summary line.
#include <chrono>
#include <cstdint>
#include <ostream>
#include <string>

namespace hic::sweep {

class Progress {
 public:
  // `bar`: redraw a bar; `summary`: the line at the end (none at all when false).
  Progress(std::ostream& out, std::int64_t total, bool bar, bool summary = true);
  void update(std::int64_t done, std::int64_t failed);  // redraws at most 5 times a second
  void finish(std::int64_t ran, std::int64_t failed, std::int64_t skipped, double seconds,
              bool interrupted, const std::string& table);

 private:
  std::ostream* out_;
  std::int64_t total_;
  bool bar_;
  bool summary_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace hic::sweep
