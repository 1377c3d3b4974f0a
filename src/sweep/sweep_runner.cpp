#include "sweep/sweep_runner.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <mutex>
#include <ostream>
#include <thread>
#include <vector>

#include "common/error.h"
#include "common/interrupt.h"
#include "sweep/progress.h"
#include "sweep/result_files.h"
#include "sweep/variant_runner.h"

namespace hic::sweep {

namespace {

using Clock = std::chrono::steady_clock;

// Positions (0, 1, ...) of the slice map to variant indices shard, shard + shards, ...
struct Slice {
  std::int64_t shard, shards, total;
  // Written so that no step overflows, whatever shards is (checked to be <= total before).
  std::int64_t size() const { return total > shard ? (total - shard - 1) / shards + 1 : 0; }
  std::int64_t index(std::int64_t position) const { return shard + position * shards; }
};

// Positions of the slice already finished, sorted: memory in the rows on disk, not in the
// variants of the sweep (a slice of 10^9 variants costs nothing until rows exist).
class DoneSet {
 public:
  DoneSet() = default;
  explicit DoneSet(std::vector<std::int64_t> sorted) : sorted_(std::move(sorted)) {}
  bool contains(std::int64_t position) const {
    return std::binary_search(sorted_.begin(), sorted_.end(), position);
  }
  std::int64_t size() const { return static_cast<std::int64_t>(sorted_.size()); }

 private:
  std::vector<std::int64_t> sorted_;
};

// Finished rows of an earlier run of the same slice, checked against the expansion: every row
// a variant of this slice with the sweep's parameters, none twice.
DoneSet read_done(const VariantRunner& runner, const Slice& slice,
                            const ResultPaths& paths, const std::string& header,
                            const SweepSpec& spec) {
  const ResultMeta meta = read_meta(paths.meta);
  if (meta.fingerprint != spec.fingerprint || meta.shard != slice.shard ||
      meta.shards != slice.shards) {
    throw InputError("--resume: " + paths.csv + " holds another sweep or slice (the sweep file "
                     "or its scenarios changed); use another -o, or delete it to start over");
  }
  LineIndex csv = index_lines(paths.csv, true, slice.size());
  LineIndex jsonl = index_lines(paths.jsonl, false, slice.size());
  if (csv.header + "\n" != header)
    throw InputError("--resume: the columns of " + paths.csv + " are not this sweep's");
  repair_in_step(paths, csv, jsonl);
  std::vector<std::int64_t> done;
  std::ifstream in(paths.csv, std::ios::binary);
  std::string line;
  std::getline(in, line);
  const std::size_t identity = runner.parameter_columns();
  for (std::size_t k = 0; k < csv.starts.size(); ++k) {
    std::getline(in, line);
    const std::int64_t index = row_index(line);
    const std::int64_t position = (index - slice.shard) / slice.shards;
    if (index < 0 || index >= slice.total || (index - slice.shard) % slice.shards != 0 ||
        leading_fields(line, identity) != runner.identity(index)) {
      throw InputError("--resume: row " + std::to_string(k + 1) + " of " + paths.csv +
                       " (variant " + std::to_string(index) +
                       ") does not match the sweep's parameters for that variant");
    }
    done.push_back(position);
  }
  std::sort(done.begin(), done.end());
  const auto twice = std::adjacent_find(done.begin(), done.end());
  if (twice != done.end()) {
    throw InputError("--resume: " + paths.csv + " holds variant " +
                     std::to_string(slice.index(*twice)) + " twice; delete the file to start over");
  }
  return DoneSet(std::move(done));
}

// The reorder buffer between the workers and the writer: a worker may run position p only
// while p < written + window, so at most `window` rows wait here whatever the sweep's size.
class RowQueue {
 public:
  RowQueue(std::int64_t window) : window_(window) {}
  // A position for a worker, or -1 when there is none left (or a stop was requested).
  std::int64_t take(const DoneSet& done, std::int64_t size) {
    std::unique_lock lock(mutex_);
    while (true) {
      while (next_ < size && done.contains(next_)) ++next_;
      if (next_ >= size || stop_ || interrupt_requested()) return -1;
      if (next_ < written_ + window_) return next_++;
      room_.wait_for(lock, std::chrono::milliseconds(100));
    }
  }
  // Workers take nothing more (the writer failed).
  void stop() {
    std::lock_guard lock(mutex_);
    stop_ = true;
    room_.notify_all();
  }
  void put(std::int64_t position, std::optional<Row> row) {
    std::lock_guard lock(mutex_);
    ready_.emplace(position, std::move(row));
    arrived_.notify_one();
  }
  // Rows from `written` on that are ready, in order; skips positions already done.
  std::vector<std::optional<Row>> pop_ready(const DoneSet& done, std::int64_t size, bool drain) {
    std::unique_lock lock(mutex_);
    while (written_ < size && done.contains(written_)) ++written_;
    if (!drain) {
      // Short enough that the caller polls its stop request (interrupt.h) every few ms.
      arrived_.wait_for(lock, std::chrono::milliseconds(20),
                        [&] { return ready_.count(written_) > 0; });
    }
    std::vector<std::optional<Row>> out;
    while (true) {
      while (written_ < size && done.contains(written_)) ++written_;
      auto it = ready_.find(written_);
      if (it == ready_.end()) {
        // After a stop, positions never run leave gaps: write what finished beyond them.
        if (!drain || ready_.empty()) break;
        it = ready_.begin();
        written_ = it->first;
      }
      out.push_back(std::move(it->second));
      ready_.erase(it);
      ++written_;
    }
    room_.notify_all();
    return out;
  }

 private:
  std::mutex mutex_;
  std::condition_variable room_, arrived_;
  std::map<std::int64_t, std::optional<Row>> ready_;
  std::int64_t next_ = 0, written_ = 0, window_;
  bool stop_ = false;
};

bool stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }

}  // namespace

RunReport run_sweep(const SweepSpec& spec, const RunOptions& options, std::ostream& log) {
  const auto start = Clock::now();
  const VariantRunner runner(spec);
  const Slice slice{options.shard, options.shards, runner.expansion().size()};
  if (options.shards < 1 || options.shard < 0 || options.shard >= options.shards)
    throw InputError("--shard " + std::to_string(options.shard) + "/" +
                     std::to_string(options.shards) + ": expected I/N with 0 <= I < N");
  if (options.shards > slice.total)
    throw InputError("--shard " + std::to_string(options.shard) + "/" +
                     std::to_string(options.shards) + ": the sweep has only " +
                     std::to_string(slice.total) + " variants, fewer than the shards");
  runner.expansion().variant(0);  // a derived expression's error stops the sweep before it starts
  const std::string stem = options.shards > 1 ? shard_stem(options.shard, options.shards) : "results";
  check_output_directory(options.out_dir, "-o");
  std::filesystem::create_directories(options.out_dir);
  const ResultPaths paths = ResultPaths::in(options.out_dir, stem);
  const std::string header = csv_header(runner.columns());
  std::string trace_dir;
  if (spec.trace.keep) {
    trace_dir = (std::filesystem::path(options.out_dir) / "traces").string();
    std::filesystem::create_directories(trace_dir);
  }

  const bool exists = std::filesystem::exists(paths.csv);
  if (exists && !options.resume) {
    throw InputError(paths.csv + " exists: add --resume to continue that sweep, or choose "
                     "another -o");
  }
  const bool append = exists && options.resume;
  const DoneSet done = append ? read_done(runner, slice, paths, header, spec) : DoneSet();
  RunReport report;
  report.slice = slice.size();
  report.csv = paths.csv;
  report.skipped = done.size();

  ResultMeta meta{spec.name, spec.fingerprint, slice.total, slice.shard, slice.shards,
                  report.skipped, false};
  write_meta(paths.meta, meta);
  ResultAppender appender(paths, header, append);

  const int jobs = options.jobs > 0 ? options.jobs
                                    : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  RowQueue queue(64L * jobs);
  std::atomic<std::int64_t> failed{0};
  std::vector<std::thread> workers;
  InterruptCheck* const caller_check = thread_interrupt_check();  // the workers stop with it
  for (int w = 0; w < jobs; ++w) {
    workers.emplace_back([&] {
      const ScopedInterruptCheck check(caller_check);
      for (std::int64_t p; (p = queue.take(done, slice.size())) >= 0;) {
        Row row = runner.run(slice.index(p), trace_dir);
        if (row.status == "interrupted") {
          queue.put(p, std::nullopt);  // not finished: a resume runs it again
        } else {
          if (row.status != "completed") ++failed;
          queue.put(p, std::move(row));
        }
      }
    });
  }
  const bool bar = options.progress == RunOptions::Progress::Bar ||
                   (options.progress == RunOptions::Progress::Auto && stderr_is_terminal());
  Progress progress(log, slice.size() - report.skipped, bar,
                    options.progress != RunOptions::Progress::None);
  std::int64_t lost = 0;
  const auto write_ready = [&](bool drain) {
    for (auto& row : queue.pop_ready(done, slice.size(), drain)) {
      if (!row) {
        ++lost;
        continue;
      }
      appender.write(csv_line(*row), json_line(runner.columns(), *row));
      ++report.ran;
    }
    appender.flush();
  };
  try {
    std::int64_t reported = -1;
    const auto report_progress = [&] {
      if (!options.on_progress || report.ran == reported) return;
      reported = report.ran;
      options.on_progress(report.ran, failed.load(), slice.size() - report.skipped);
    };
    while (report.ran + lost < slice.size() - report.skipped) {
      write_ready(false);
      progress.update(report.ran, failed.load());
      report_progress();
      if (interrupt_requested()) break;
    }
    for (auto& t : workers) t.join();
    write_ready(true);
    report_progress();
    appender.close();
  } catch (...) {
    // The output failed (disk full, ...): let the workers end before reporting it.
    queue.stop();
    for (auto& t : workers)
      if (t.joinable()) t.join();
    throw;
  }
  report.failed = failed.load();
  report.interrupted = interrupt_requested();
  report.complete = report.ran + report.skipped == slice.size();

  // A resume appended its rows after the earlier ones: put the file back in index order.
  if (append) {
    LineIndex csv = index_lines(paths.csv, true);
    LineIndex jsonl = index_lines(paths.jsonl, false);
    const auto runs = sorted_runs(paths, csv, jsonl, {slice.shard, slice.shards, slice.total});
    // Stopped while sorting: the rows are all there, in two runs; a resume sorts them.
    if (runs.size() > 1 && merge_runs(runs, csv.header, paths) < 0) report.complete = false;
  }
  meta.rows = report.ran + report.skipped;
  meta.complete = report.complete;
  write_meta(paths.meta, meta);
  report.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  progress.finish(report.ran, report.failed, report.skipped, report.seconds, report.interrupted,
                  paths.csv);
  return report;
}

namespace {

// The shard-I-of-N.meta.json files of DIR, by shard, each checked against its name and the
// first one's split and sweep.
std::map<std::int64_t, ResultMeta> shard_metas(const std::string& dir) {
  if (!std::filesystem::is_directory(dir)) throw InputError(dir + ": not a directory");
  std::map<std::int64_t, ResultMeta> metas;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("shard-", 0) != 0 || name.size() < 10 ||
        name.substr(name.size() - 10) != ".meta.json")
      continue;
    const ResultMeta meta = read_meta(entry.path().string());
    if (name != shard_stem(meta.shard, meta.shards) + ".meta.json")
      throw InputError(entry.path().string() + " describes shard " + std::to_string(meta.shard) +
                       " of " + std::to_string(meta.shards) + ", not the shard its name says");
    if (!metas.empty()) {
      const ResultMeta& first = metas.begin()->second;
      if (meta.shards != first.shards)
        throw InputError(dir + " holds shards of different splits (" + std::to_string(first.shards) +
                         " and " + std::to_string(meta.shards) + "): merge one split at a time");
      if (meta.fingerprint != first.fingerprint || meta.variants != first.variants)
        throw InputError(entry.path().string() + " belongs to another sweep than shard " +
                         std::to_string(first.shard));
    }
    metas.emplace(meta.shard, meta);
  }
  if (metas.empty()) throw InputError(dir + ": no shard-I-of-N.meta.json files to merge");
  return metas;
}

std::string joined(const std::vector<std::string>& list) {
  std::string out;
  for (const auto& s : list) out += (out.empty() ? "" : ", ") + s;
  return out;
}

}  // namespace

RunReport merge_shards(const std::string& dir, std::ostream& log) {
  const auto start = Clock::now();
  const std::map<std::int64_t, ResultMeta> metas = shard_metas(dir);
  const ResultMeta& first = metas.begin()->second;
  const std::int64_t shards = first.shards;
  // The missing shards, the first few named: a meta.json may claim any number of shards.
  std::vector<std::string> missing, incomplete;
  const auto absent = shards - static_cast<std::int64_t>(metas.size());
  for (std::int64_t i = 0; i < shards && static_cast<std::int64_t>(missing.size()) < std::min<std::int64_t>(absent, 10); ++i)
    if (metas.count(i) == 0) missing.push_back(std::to_string(i));
  if (absent > static_cast<std::int64_t>(missing.size()))
    missing.push_back("... (" + std::to_string(absent) + " in all)");
  std::vector<RowRun> runs;
  std::string header;
  for (const auto& [i, meta] : metas) {
    const ResultPaths paths = ResultPaths::in(dir, shard_stem(i, shards));
    if (!std::filesystem::exists(paths.csv) || !std::filesystem::exists(paths.jsonl)) {
      incomplete.push_back(std::to_string(i) + " (no rows file)");
      continue;
    }
    const Slice slice{i, shards, meta.variants};
    LineIndex csv = index_lines(paths.csv, true, slice.size());
    LineIndex jsonl = index_lines(paths.jsonl, false, slice.size());
    if (!meta.complete || static_cast<std::int64_t>(csv.starts.size()) != slice.size() ||
        jsonl.starts.size() != csv.starts.size()) {
      incomplete.push_back(std::to_string(i) + " (" + std::to_string(csv.starts.size()) + " of " +
                           std::to_string(slice.size()) + " rows)");
      continue;
    }
    if (header.empty()) header = csv.header;
    if (csv.header != header)
      throw InputError(paths.csv + ": its columns differ from the other shards'");
    for (auto& run : sorted_runs(paths, csv, jsonl, {i, shards, meta.variants})) runs.push_back(run);
    if (interrupt_requested()) break;
  }
  if (!missing.empty() || !incomplete.empty()) {
    std::string message = "cannot merge " + dir + ":";
    if (!missing.empty()) message += " missing shard(s) " + joined(missing) + " of " + std::to_string(shards) + ";";
    if (!incomplete.empty()) message += " incomplete shard(s) " + joined(incomplete) + ";";
    throw InputError(message + " run them (with --resume) and merge again");
  }
  const ResultPaths out = ResultPaths::in(dir, "results");
  RunReport report;
  report.slice = first.variants;
  report.csv = out.csv;
  report.ran = interrupt_requested() ? -1 : merge_runs(runs, header, out);
  if (report.ran < 0) {
    report.ran = 0;
    report.interrupted = true;
    log << "merge of " << dir << " interrupted: nothing written\n";
    return report;
  }
  report.complete = report.ran == first.variants;
  ResultMeta meta{first.sweep, first.fingerprint, first.variants, 0, 1, report.ran, report.complete};
  write_meta(out.meta, meta);
  report.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  log << "merged " << shards << " shards: " << report.ran << " rows -> " << out.csv << '\n';
  return report;
}

}  // namespace hic::sweep
