#include "io/trace_writer.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <set>
#include <stdexcept>

#include "common/error.h"

namespace hic::io {

namespace {

constexpr std::size_t kBufferSize = std::size_t{1} << 20;  // bytes
// The longest shortest-round-trip double, "-2.2250738585072014e-308", is 24 characters.
constexpr std::size_t kMaxNumber = 32;
constexpr std::string_view kStdout = "-";

std::string describe(const std::string& path) {
  return path == kStdout ? std::string("standard output") : "'" + path + "'";
}

[[noreturn]] void fail(const std::string& what, const std::string& path, int error) {
  throw IoError("cannot " + what + " trace " + describe(path) + ": " + std::strerror(error));
}

bool is_csv_safe(std::string_view text) {
  return text.find_first_of(",\r\n") == std::string_view::npos;
}

void check_columns(const std::vector<std::string>& columns) {
  std::set<std::string_view> seen{"t", "stage"};
  for (const auto& name : columns) {
    if (name.empty()) throw InputError("trace column names must not be empty");
    if (!is_csv_safe(name)) {
      throw InputError("trace column '" + name + "' contains ',' or a line break");
    }
    if (!seen.insert(name).second) throw InputError("trace column '" + name + "' is repeated");
  }
}

}  // namespace

TraceWriter::TraceWriter(std::string path, std::vector<std::string> columns)
    : path_(std::move(path)),
      final_path_(path_),
      columns_(std::move(columns)),
      buffer_(std::make_unique<char[]>(kBufferSize)) {
  check_columns(columns_);
  last_stage_.reserve(256);
  if (path_ == kStdout) {
    fd_ = STDOUT_FILENO;
  } else {
    struct stat info {};
    if (::stat(path_.c_str(), &info) == 0 && S_ISDIR(info.st_mode)) fail("write", path_, EISDIR);
    temp_path_ = path_ + ".tmp." + std::to_string(::getpid());
    fd_ = ::open(temp_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd_ < 0) fail("create", temp_path_, errno);
    owns_fd_ = true;
  }
  put("t,stage");
  for (const auto& name : columns_) {
    put(",");
    put(name);
  }
  put("\n");
}

TraceWriter::~TraceWriter() {
  if (state_ != State::Open) return;
  try {
    finish_incomplete();
  } catch (...) {
    // A destructor must not throw; the run has already failed or is being abandoned.
  }
}

void TraceWriter::row(double t, std::string_view stage, const double* values) {
  if (state_ != State::Open) throw std::logic_error("TraceWriter::row after finish");
  // A stage name is checked once, when it differs from the last row's.
  if (stage != last_stage_) {
    check_stage(stage);
    last_stage_.assign(stage);
  }
  put_number(t);
  put_char(',');
  put(stage);
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    put_char(',');
    put_number(values[i]);
  }
  put_char('\n');
  ++rows_;
}

void TraceWriter::check_stage(std::string_view stage) {
  if (!is_csv_safe(stage)) {
    throw InputError("stage name '" + std::string(stage) +
                     "' cannot be written to a CSV trace: it contains ',' or a line break");
  }
}

void TraceWriter::put(std::string_view text) {
  while (kBufferSize - used_ < text.size()) {  // only for text longer than the free space
    const std::size_t room = kBufferSize - used_;
    std::memcpy(buffer_.get() + used_, text.data(), room);
    used_ += room;
    text.remove_prefix(room);
    flush();
  }
  std::memcpy(buffer_.get() + used_, text.data(), text.size());
  used_ += text.size();
}

void TraceWriter::put_char(char c) {
  if (used_ == kBufferSize) flush();
  buffer_[used_++] = c;
}

void TraceWriter::put_number(double value) {
  if (std::isnan(value)) return put("nan");  // never "-nan": the sign of a NaN means nothing
  if (kBufferSize - used_ < kMaxNumber) flush();
  char* first = buffer_.get() + used_;
  const auto result = std::to_chars(first, first + kMaxNumber, value);  // shortest round trip
  used_ += static_cast<std::size_t>(result.ptr - first);
}

void TraceWriter::flush() {
  std::size_t done = 0;
  while (done < used_) {
    const ssize_t n = ::write(fd_, buffer_.get() + done, used_ - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int error = errno;
      // Keep what was not written at the front, for a later attempt.
      std::memmove(buffer_.get(), buffer_.get() + done, used_ - done);
      used_ -= done;
      fail("write", owns_fd_ ? temp_path_ : path_, error);
    }
    done += static_cast<std::size_t>(n);
  }
  used_ = 0;
}

void TraceWriter::close_file() {
  if (!owns_fd_ || fd_ < 0) return;
  const int fd = fd_;
  fd_ = -1;  // closed even when close reports an error
  if (::close(fd) != 0) fail("close", temp_path_, errno);
}

void TraceWriter::rename_to(const std::string& target) {
  if (std::rename(temp_path_.c_str(), target.c_str()) != 0) {
    const int error = errno;
    throw IoError("cannot rename trace '" + temp_path_ + "' to '" + target +
                  "': " + std::strerror(error));
  }
}

void TraceWriter::finish() {
  if (state_ != State::Open) throw std::logic_error("TraceWriter::finish called twice");
  flush();
  close_file();
  if (owns_fd_) rename_to(path_);
  state_ = State::Finished;
  final_path_ = path_;
}

void TraceWriter::finish_incomplete() {
  if (state_ != State::Open) throw std::logic_error("TraceWriter::finish_incomplete after finish");
  state_ = State::Incomplete;
  std::string first_error;
  auto attempt = [&](auto&& step) {
    try {
      step();
    } catch (const IoError& e) {
      if (first_error.empty()) first_error = e.what();
    }
  };
  if (fd_ >= 0) attempt([&] { flush(); });
  attempt([&] { close_file(); });
  if (owns_fd_) {
    const std::string target = path_ + ".incomplete";
    final_path_ = temp_path_;  // where the data stays if the rename fails
    attempt([&] {
      rename_to(target);
      final_path_ = target;
    });
  }
  if (!first_error.empty()) throw IoError(first_error);
}

}  // namespace hic::io
