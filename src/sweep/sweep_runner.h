#pragma once
// Runs a sweep (or one slice of it) on this machine: -j worker threads, each variant in its own
// Simulation, rows written in index order as they finish (a bounded reorder window keeps memory
// flat in the number of variants), progress on stderr, a clean stop on SIGINT/SIGTERM
// (hic::interrupt_requested) with every finished row on disk, and --resume.
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>

#include "sweep/sweep_spec.h"

namespace hic::sweep {

struct RunOptions {
  std::string out_dir;
  int jobs = 0;                // 0: all cores
  bool resume = false;
  std::int64_t shard = 0, shards = 1;  // run the variants with index % shards == shard
  enum class Progress { Auto, Bar, Summary, None };
  Progress progress = Progress::Auto;  // Auto: a bar when stderr is a terminal
  // Called on the calling thread when rows were written: (rows run now, of them failed,
  // rows this run has to run); the Python module's progress bar.
  std::function<void(std::int64_t, std::int64_t, std::int64_t)> on_progress;
};

struct RunReport {
  std::int64_t slice = 0;     // variants in this slice
  std::int64_t skipped = 0;   // already in the output (resume)
  std::int64_t ran = 0;       // finished now
  std::int64_t failed = 0;    // finished with a status other than completed
  bool complete = false;      // every variant of the slice is in the output
  bool interrupted = false;
  double seconds = 0.0;
  std::string csv;            // the table written
};

RunReport run_sweep(const SweepSpec& spec, const RunOptions& options, std::ostream& log);

// Joins DIR/shard-*-of-N.* into DIR/results.*, checking every shard is there, complete and
// of the same sweep (InputError otherwise, naming what is missing).
RunReport merge_shards(const std::string& dir, std::ostream& log);

}  // namespace hic::sweep
