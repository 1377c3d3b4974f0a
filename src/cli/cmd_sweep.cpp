// hic-sim sweep: a parameter study over a scenario (docs/sweep.md). The sweep library
// (src/sweep) loads, expands, runs and merges; this file only maps options to it.
#include <unistd.h>

#include <charconv>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/common_options.h"
#include "cli/exit_codes.h"
#include "cli/guarded.h"
#include "common/error.h"
#include "sweep/result_files.h"
#include "sweep/slurm_script.h"
#include "sweep/sweep_loader.h"
#include "sweep/sweep_runner.h"

namespace hic::cli {

namespace {

struct SweepOptions {
  std::string file;
  std::string out_dir;
  int jobs = 0;
  bool resume = false;
  std::string shard;  // "I/N"
  int slurm_shards = 0;
  std::string partition, time;
  int cpus_per_task = 1;
  std::vector<std::string> sbatch_options;
  std::string progress = "auto";
  std::string merge_dir;
  CommonOptions common;
};

// "I/N" with 0 <= I < N.
std::pair<std::int64_t, std::int64_t> parse_shard(const std::string& text) {
  const std::size_t slash = text.find('/');
  std::int64_t i = -1, n = 0;
  const auto number = [](std::string_view s, std::int64_t& out) {
    const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), out);
    return error == std::errc() && end == s.data() + s.size();
  };
  if (slash == std::string::npos || !number(std::string_view(text).substr(0, slash), i) ||
      !number(std::string_view(text).substr(slash + 1), n) || n < 1 || i < 0 || i >= n) {
    throw InputError("--shard '" + text + "': expected I/N with 0 <= I < N, e.g. 0/8");
  }
  return {i, n};
}

std::string absolute(const std::string& path) {
  return std::filesystem::absolute(path).lexically_normal().string();
}

std::string this_program() {
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("hic-sim") : self.string();
}

int run_sweep_command(const SweepOptions& o) {
  if (o.file.empty()) throw InputError("give a SWEEP file (or: hic-sim sweep merge DIR); see --help");
  const sweep::SweepSpec spec = sweep::load_sweep(o.file);
  const std::string out_dir = o.out_dir.empty() ? spec.name + "-sweep" : o.out_dir;
  if (o.slurm_shards > 0) {
    if (!o.shard.empty() || o.resume) throw InputError("--slurm-script takes neither --shard nor --resume");
    sweep::SlurmOptions s;
    s.program = this_program();
    s.sweep_file = absolute(o.file);
    s.out_dir = absolute(out_dir);
    s.job_name = "hic-" + spec.name;
    sweep::check_output_directory(out_dir, "-o");
    const std::int64_t variants = sweep::count_variants(spec);
    if (o.slurm_shards > variants)
      throw InputError("--slurm-script " + std::to_string(o.slurm_shards) + ": the sweep has only " +
                       std::to_string(variants) + " variants, fewer than the shards");
    s.shards = o.slurm_shards;
    s.cpus_per_task = o.cpus_per_task;
    s.partition = o.partition;
    s.time = o.time;
    s.extra = o.sbatch_options;
    const auto files = sweep::write_slurm_files(s);
    std::cout << "wrote " << files.array_script << ", " << files.merge_script << " and "
              << files.submit_script << "\nsubmit with: bash " << files.submit_script << '\n';
    return kExitOk;
  }
  sweep::RunOptions r;
  r.out_dir = out_dir;
  r.jobs = o.jobs;
  r.resume = o.resume;
  if (!o.shard.empty()) std::tie(r.shard, r.shards) = parse_shard(o.shard);
  r.progress = o.progress == "bar"       ? sweep::RunOptions::Progress::Bar
               : o.progress == "summary" ? sweep::RunOptions::Progress::Summary
               : o.progress == "none"    ? sweep::RunOptions::Progress::None
                                         : sweep::RunOptions::Progress::Auto;
  if (o.common.quiet) r.progress = sweep::RunOptions::Progress::None;
  const auto report = sweep::run_sweep(spec, r, std::cerr);
  return report.complete ? kExitOk : kExitFailed;
}

constexpr const char* kFooter =
    R"(Runs every variant of the sweep file (a base scenario, swept and random parameters,
derived ones) in -j threads and writes one row per variant to DIR/results.csv and
DIR/results.jsonl, in variant order, as variants finish. A variant that fails (invalid
parameters, solver failure, timeout) is a row with its status and message. See docs/sweep.md.

Examples:
  hic-sim sweep scenarios/sweeps/peg_gain_grid.json -o out/peg -j 4
  hic-sim sweep scenarios/sweeps/peg_gain_grid.json -o out/peg --resume
  hic-sim sweep scenarios/sweeps/peg_gain_grid.json --shard 3/8 -o out/peg
  hic-sim sweep scenarios/sweeps/peg_gain_grid.json --slurm-script 8 -o out/peg --time 01:00:00
  hic-sim sweep merge out/peg

Exit status: 0 every variant of the sweep (or shard) has a row, 1 stopped early
(interrupted), 2 unreadable or invalid input, 3 I/O error.)";

}  // namespace

void setup_sweep(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<SweepOptions>();
  CLI::App* sub = app.add_subcommand("sweep", "Run a parameter study over a scenario");
  sub->footer(kFooter);
  add_common_options(sub, o->common);
  sub->add_option("SWEEP", o->file, "Sweep file (JSON, docs/sweep.md)");
  sub->add_option("-o,--out", o->out_dir, "Output directory (default: <name>-sweep)")
      ->type_name("DIR");
  sub->add_option("-j,--jobs", o->jobs, "Worker threads (default: all cores)")
      ->check(CLI::PositiveNumber);
  sub->add_flag("--resume", o->resume, "Continue DIR's results: skip variants already there");
  sub->add_option("--shard", o->shard, "Run only the I-th of N slices (index % N == I)")
      ->type_name("I/N");
  sub->add_option("--slurm-script", o->slurm_shards,
                  "Write a Slurm job-array script with N shards (and its merge job) to DIR")
      ->type_name("N")
      ->check(CLI::PositiveNumber);
  sub->add_option("--partition", o->partition, "With --slurm-script: #SBATCH --partition");
  sub->add_option("--time", o->time, "With --slurm-script: #SBATCH --time");
  sub->add_option("--cpus-per-task", o->cpus_per_task,
                  "With --slurm-script: CPUs (and threads) per shard")
      ->check(CLI::PositiveNumber);
  sub->add_option("--sbatch-option", o->sbatch_options,
                  "With --slurm-script: another #SBATCH line, e.g. --mem=2G; repeatable")
      ->allow_extra_args(false);
  sub->add_option("--progress", o->progress, "auto (bar on a terminal), bar, summary, none")
      ->check(CLI::IsMember({"auto", "bar", "summary", "none"}));
  CLI::App* merge = sub->add_subcommand("merge", "Join the shard outputs of DIR into DIR/results.*");
  merge->add_option("DIR", o->merge_dir, "Directory of the shard outputs")->required();
  merge->callback([o, &exit_code]() {
    exit_code = guarded([&] {
      const auto report = sweep::merge_shards(o->merge_dir, std::cerr);
      return report.complete ? kExitOk : kExitFailed;
    });
  });
  sub->callback([o, sub, &exit_code]() {
    if (sub->got_subcommand("merge")) return;
    exit_code = guarded([&] { return run_sweep_command(*o); });
  });
}

}  // namespace hic::cli
