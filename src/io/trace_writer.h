#pragma once
// Writes a simulation trace as CSV (docs/trace-format.md), the format io/trace_reader.h reads.
//
// Header `t,stage,<columns...>`, then one line per row: t and the values in the shortest
// decimal form that reads back to the same double (std::to_chars), `nan`, `inf`, `-inf`.
// Rows go through a 1 MiB buffer written with write(2); row() never allocates.
//
// A file is written under a temporary name in its own directory, `<path>.tmp.<pid>`, and
// renamed onto `<path>` by finish() (an atomic replace: an existing file at `<path>` stays
// untouched until then, and readers never see a half-written file under the final name).
// finish_incomplete() renames it to `<path>.incomplete` instead, so a failed run keeps its
// data but never leaves a file that looks finished; the destructor does that when neither was
// called, and never throws. A process killed outright leaves `<path>.tmp.<pid>` behind.
//
// Path "-" writes straight to standard output: no temporary file and no rename; nothing marks
// an incomplete run there except the program's exit status.
//
// Every failure to create, write, close or rename throws hic::IoError naming the path and the
// system's reason (strerror).
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace hic::io {

class TraceWriter {
 public:
  // Creates the temporary file and writes the header. `columns` follow t and stage; they must
  // be non-empty, unique, free of ',' and line breaks, and not "t" or "stage"
  // (hic::InputError otherwise). Throws hic::IoError when the file cannot be created, or
  // `path` is a directory.
  TraceWriter(std::string path, std::vector<std::string> columns);
  TraceWriter(const TraceWriter&) = delete;
  TraceWriter& operator=(const TraceWriter&) = delete;
  ~TraceWriter();

  // One row: t (s), the stage name, and columns().size() values from `values`. A stage name
  // with ',' or a line break throws hic::InputError.
  void row(double t, std::string_view stage, const double* values);

  // Flushes, closes and renames the file onto path(). After an exception the writer is still
  // unfinished: the destructor (or finish_incomplete()) keeps the data as .incomplete.
  void finish();

  // Flushes what it can, closes and renames the file to `<path>.incomplete`; throws the first
  // failure after trying every step.
  void finish_incomplete();

  const std::string& path() const { return path_; }  // as given ("-": standard output)
  // Where the data is: path() after finish() (and while open: where finish() will put it),
  // `<path>.incomplete` after finish_incomplete() (temp_path() if that rename failed).
  const std::string& final_path() const { return final_path_; }
  // The temporary file while open ("" for standard output).
  const std::string& temp_path() const { return temp_path_; }
  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t rows() const { return rows_; }
  bool finished() const { return state_ != State::Open; }

 private:
  enum class State { Open, Finished, Incomplete };

  void put(std::string_view text);
  void put_number(double value);
  void put_char(char c);
  void check_stage(std::string_view stage);
  void flush();
  void close_file();
  void rename_to(const std::string& target);

  std::string path_;
  std::string temp_path_;
  std::string final_path_;
  std::vector<std::string> columns_;
  int fd_ = -1;
  bool owns_fd_ = false;  // false for standard output
  State state_ = State::Open;
  std::unique_ptr<char[]> buffer_;
  std::size_t used_ = 0;
  std::size_t rows_ = 0;
  std::string last_stage_;  // the last row's, checked (256 bytes reserved)
};

}  // namespace hic::io
