#pragma once
// The files of one sweep output ("stem" = results, or shard-I-of-N for one slice):
//   DIR/<stem>.csv        header + one line per finished variant
//   DIR/<stem>.jsonl      the same rows, one JSON object a line, in the same order
//   DIR/<stem>.meta.json  which sweep (fingerprint), which slice, how many rows, complete or not
// Rows are appended and flushed as they are written, so a killed sweep keeps every finished
// row; a line cut short by a kill is dropped when the files are opened again. The CSV and the
// JSON lines stay in step: line k of one is line k of the other.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace hic::sweep {

struct ResultPaths {
  std::string csv, jsonl, meta;
  static ResultPaths in(const std::string& dir, const std::string& stem);
};

// Refuses (InputError) an output directory that is not one: an existing file, device or FIFO
// (the sweep file itself, /dev/null), or a path below a file. `option` names it ("-o").
void check_output_directory(const std::string& dir, const std::string& option);

std::string shard_stem(std::int64_t shard, std::int64_t shards);  // "shard-3-of-8"

struct ResultMeta {
  std::string sweep;           // name
  std::uint64_t fingerprint = 0;
  std::int64_t variants = 0;   // in the whole sweep
  std::int64_t shard = 0, shards = 1;
  std::int64_t rows = 0;
  bool complete = false;
};
void write_meta(const std::string& path, const ResultMeta& meta);
// Throws InputError naming the file when it is missing or malformed, or when its counts are
// not those of a sweep (variants above kMaxVariants, shard outside 0 .. shards - 1, more
// shards than variants, more rows than the slice holds).
ResultMeta read_meta(const std::string& path);

// A line-oriented reader of a result file: offsets of complete lines after the header.
struct LineIndex {
  std::string header;                // without '\n'
  std::vector<std::uint64_t> starts;  // byte offset of each complete row line
  std::uint64_t end = 0;              // offset after the last complete line
};
// The CSV has a header line, the JSON lines file none. InputError when the file holds more
// than `max_rows` complete rows (a file that is not the slice's: its index would not fit).
LineIndex index_lines(const std::string& path, bool has_header,
                      std::int64_t max_rows = INT64_MAX);

// Cuts both files to the rows they have in common (drops a line half-written by a kill).
void repair_in_step(const ResultPaths& paths, LineIndex& csv, LineIndex& jsonl);

// Appends rows, flushing after each batch; IoError on any failure.
class ResultAppender {
 public:
  // Creates the files with `header` unless `append`.
  ResultAppender(const ResultPaths& paths, const std::string& header, bool append);
  ~ResultAppender();
  ResultAppender(const ResultAppender&) = delete;
  ResultAppender& operator=(const ResultAppender&) = delete;
  void write(const std::string& csv_line, const std::string& json_line);
  void flush();
  void close();

 private:
  ResultPaths paths_;
  std::FILE* csv_ = nullptr;
  std::FILE* jsonl_ = nullptr;
};

// A sorted stretch of rows in a CSV/JSON-lines pair (lines [first, first + count)).
struct RowRun {
  std::string csv, jsonl;
  std::uint64_t csv_offset = 0, jsonl_offset = 0;
  std::int64_t count = 0;
};
// The variants a file pair may hold: index % shards == shard, index < variants.
struct RowRange {
  std::int64_t shard = 0, shards = 1, variants = 0;
};
// The sorted runs of a file pair: a new run starts where the index goes down (a resume
// appends its rows after the earlier ones). InputError at a row whose index does not parse
// or is not in `range`.
std::vector<RowRun> sorted_runs(const ResultPaths& paths, const LineIndex& csv,
                                const LineIndex& jsonl, const RowRange& range);
// Merges runs by index into `out` (written under temporary names, then renamed). Returns the
// number of rows, or -1 when SIGINT/SIGTERM stopped it (hic::interrupt_requested); a repeated
// index is an InputError naming both files. On any failure the temporary files are removed
// and `out` is unchanged.
std::int64_t merge_runs(const std::vector<RowRun>& runs, const std::string& header,
                        const ResultPaths& out);

// The index at the start of a CSV row line: the decimal digits before the first ',' (or the
// end), -1 when that is not a number of int64.
std::int64_t row_index(const std::string& line);

}  // namespace hic::sweep
