#include "trace/trace_writer.h"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <bit>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <set>
#include <stdexcept>

#include "common/error.h"
#include "common/path_check.h"
#include "scenario/input_limits.h"
#include "trace/npy_header.h"
#include "trace/shortest_double.h"

namespace hic::trace {

namespace {

// Bytes. Allocated uninitialised: every byte is written before it is read, and zeroing it cost
// 1 M instructions and a page fault per page a short trace never uses.
constexpr std::size_t kBufferSize = std::size_t{1} << 20;
// Room for one number: write_shortest() stores whole words past the text's end.
constexpr std::size_t kMaxNumber = kShortestDoubleRoom;
static_assert(kMaxNumber >= TraceWriter::kLongestNumber);
static_assert(kShortestDoubleMax == TraceWriter::kLongestNumber);
constexpr int kMaxSymlinks = 40;  // as Linux's path resolution (ELOOP beyond)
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

std::string directory_of(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

std::string base_name_of(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// `path` with every symbolic link along the final component followed; a link to a file that
// does not exist yet resolves to that file's name.
std::string follow_symlinks(std::string path) {
  for (int hops = 0; hops <= kMaxSymlinks; ++hops) {
    struct stat info {};
    if (::lstat(path.c_str(), &info) != 0 || !S_ISLNK(info.st_mode)) return path;
    std::string link(static_cast<std::size_t>(info.st_size) + 256, '\0');
    const ssize_t n = ::readlink(path.c_str(), link.data(), link.size());
    if (n < 0) fail("resolve", path, errno);
    link.resize(static_cast<std::size_t>(n));
    path = (!link.empty() && link[0] == '/') ? link : directory_of(path) + "/" + link;
  }
  fail("resolve", path, ELOOP);
}

bool ends_with_npy(std::string_view path) {
  return path.size() > 4 && path.substr(path.size() - 4) == ".npy";
}

bool all_digits(std::string_view text) {
  return !text.empty() && text.size() <= 10 &&
         text.find_first_not_of("0123456789") == std::string_view::npos;
}

}  // namespace

TraceWriter::TraceWriter(std::string path, std::vector<std::string> columns,
                         const std::vector<std::string>& inputs, std::size_t longest_stage)
    : path_(std::move(path)),
      target_(path_),
      final_path_(path_),
      columns_(std::move(columns)),
      buffer_(std::make_unique_for_overwrite<char[]>(kBufferSize)) {
  check_columns(columns_);
  last_stage_.reserve(256);
  last_numbers_.resize(columns_.size());
  if (path_ == kStdout) {
    fd_ = STDOUT_FILENO;
  } else {
    open_target(inputs);
  }
  if (ends_with_npy(target_)) {
    npy_stage_width_ = longest_stage > 0 ? longest_stage : scenario::kMaxScenarioNameLength;
    write_npy_header();
    return;
  }
  put("t,stage");
  for (const auto& name : columns_) {
    put(",");
    put(name);
  }
  put("\n");
}

void TraceWriter::open_target(const std::vector<std::string>& inputs) {
  refuse_nul_in_path(path_, "the trace path");
  target_ = follow_symlinks(path_);
  final_path_ = target_;
  struct stat info {};
  const bool exists = ::stat(target_.c_str(), &info) == 0;
  for (const auto& input : inputs) {
    struct stat in {};
    if (exists && ::stat(input.c_str(), &in) == 0 && in.st_dev == info.st_dev &&
        in.st_ino == info.st_ino) {
      throw InputError("the trace would overwrite the input file '" + input +
                           "'; choose another trace path",
                       Location{path_, "", std::nullopt});
    }
  }
  if (exists && S_ISDIR(info.st_mode)) fail("write", path_, EISDIR);
  if (exists && (S_ISBLK(info.st_mode) || S_ISSOCK(info.st_mode))) {
    throw IoError("cannot write trace " + describe(path_) + ": " +
                  (S_ISBLK(info.st_mode) ? "a block device" : "a socket") +
                  " is not written to; give a file, a character device or a FIFO");
  }
  if (exists && (S_ISCHR(info.st_mode) || S_ISFIFO(info.st_mode))) {
    if (ends_with_npy(target_)) refuse_npy_through();  // before open(): a FIFO's blocks
    // Written through: replacing /dev/null or a pipe by a regular file is never wanted.
    fd_ = ::open(target_.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd_ < 0) fail("open", path_, errno);
    owns_fd_ = true;
    return;
  }
  remove_stale_temporaries();
  temp_path_ = target_ + ".tmp." + std::to_string(::getpid());
  fd_ = ::open(temp_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd_ < 0) {
    const int error = errno;
    temp_path_.clear();
    fail("create", target_ + ".tmp." + std::to_string(::getpid()), error);
  }
  owns_fd_ = true;
}

// `<target>.tmp.<pid>` left by a process killed outright (SIGKILL, power loss): deleted when
// process <pid> no longer exists. A live process with that number, or one in another PID
// namespace sharing the directory, keeps its file.
void TraceWriter::remove_stale_temporaries() {
  const std::string directory = directory_of(target_);
  const std::string prefix = base_name_of(target_) + ".tmp.";
  DIR* dir = ::opendir(directory.c_str());
  if (dir == nullptr) return;  // creating the temporary file will report why
  while (const dirent* entry = ::readdir(dir)) {
    const std::string_view name(entry->d_name);
    if (name.substr(0, prefix.size()) != prefix || !all_digits(name.substr(prefix.size()))) continue;
    const long pid = std::stol(std::string(name.substr(prefix.size())));
    if (pid <= 0 || pid == ::getpid()) continue;
    if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;
    const std::string stale = directory + "/" + std::string(name);
    struct stat info {};
    if (::lstat(stale.c_str(), &info) == 0 && S_ISREG(info.st_mode) &&
        ::unlink(stale.c_str()) == 0) {
      removed_stale_.push_back(stale);
    }
  }
  ::closedir(dir);
}

TraceWriter::~TraceWriter() {
  if (state_ != State::Open) return;
  try {
    finish_incomplete();
  } catch (...) {
    // A destructor must not throw; the run has already failed or is being abandoned.
  }
}

void TraceWriter::refuse_npy_through() const {
  throw InputError("a .npy trace must be a regular file (its header gets the row count when "
                   "the run ends); write CSV to a pipe or device",
                   Location{path_, "", std::nullopt});
}

void TraceWriter::write_npy_header() {
  std::vector<NpyField> fields{{"t", npy_double_type()},
                               {"stage", "|S" + std::to_string(npy_stage_width_)}};
  for (const auto& name : columns_) fields.push_back({name, npy_double_type()});
  const std::string header = npy_header(fields, rows_);
  if (npy_header_size_ == 0) {  // the first time: 0 rows, through the buffer
    npy_header_size_ = header.size();
    put(header);
    return;
  }
  // At the end: the row count of the records in the file, in place (same length).
  const ssize_t n = ::pwrite(fd_, header.data(), header.size(), 0);
  if (n != static_cast<ssize_t>(header.size())) fail("write", temp_path_, n < 0 ? errno : ENOSPC);
}

// One record: t, the stage's bytes (NUL-padded, as NumPy's "S" type), the values.
void TraceWriter::binary_row(double t, std::string_view stage, const double* values) {
  if (stage.size() > npy_stage_width_) {
    throw InputError("stage name '" + std::string(stage) + "' is longer than the " +
                     std::to_string(npy_stage_width_) + " bytes of the .npy trace's stage field");
  }
  const std::size_t size = sizeof t + npy_stage_width_ + columns_.size() * sizeof(double);
  if (kBufferSize - used_ < size) flush();
  if (size > kBufferSize) throw std::logic_error("TraceWriter: a record longer than the buffer");
  char* p = buffer_.get() + used_;
  std::memcpy(p, &t, sizeof t);
  p += sizeof t;
  std::memcpy(p, stage.data(), stage.size());
  std::memset(p + stage.size(), 0, npy_stage_width_ - stage.size());
  p += npy_stage_width_;
  std::memcpy(p, values, columns_.size() * sizeof(double));
  used_ += size;
  ++rows_;
}

void TraceWriter::row(double t, std::string_view stage, const double* values) {
  if (state_ != State::Open) throw std::logic_error("TraceWriter::row after finish");
  if (binary()) {
    if (stage != last_stage_) {
      check_stage(stage);
      last_stage_.assign(stage);
    }
    binary_row(t, stage, values);
    return;
  }
  // A stage name is checked once, when it differs from the last row's.
  if (stage != last_stage_) {
    check_stage(stage);
    last_stage_.assign(stage);
  }
  // Room for the longest row this stage can give, made once: the numbers then go straight
  // into the buffer, with no check per number.
  const std::size_t room = kMaxNumber + 1 + stage.size() + columns_.size() * (1 + kMaxNumber) + 1;
  if (kBufferSize - used_ < room) flush();
  if (room > kBufferSize) {
    throw std::logic_error("TraceWriter: a row longer than the buffer");  // stage names are bounded
  }
  char* p = write_number(buffer_.get() + used_, t);
  *p++ = ',';
  std::memcpy(p, stage.data(), stage.size());
  p += stage.size();
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    *p++ = ',';
    p = write_column(p, i, values[i]);
  }
  *p++ = '\n';
  used_ = static_cast<std::size_t>(p - buffer_.get());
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

// At most kLongestNumber characters at p (kMaxNumber of room); returns the end.
char* TraceWriter::write_number(char* p, double value) {
  if (std::isnan(value)) {  // never "-nan": the sign of a NaN means nothing
    std::memcpy(p, "nan", 3);
    return p + 3;
  }
  return write_shortest(p, value);
}

char* TraceWriter::write_column(char* p, std::size_t column, double value) {
  LastNumber& last = last_numbers_[column];
  const auto bits = std::bit_cast<std::uint64_t>(value);
  // Whole kLongestNumber-byte copies (a few moves, no call): the row's room covers them.
  if (last.length != 0 && last.bits == bits) {
    std::memcpy(p, last.text, kLongestNumber);
    return p + last.length;
  }
  char* const end = write_number(p, value);
  last.bits = bits;
  last.length = static_cast<std::uint8_t>(end - p);
  std::memcpy(last.text, p, kLongestNumber);
  return end;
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
      fail("write", temp_path_.empty() ? path_ : temp_path_, error);
    }
    done += static_cast<std::size_t>(n);
    flushed_ += static_cast<std::size_t>(n);
  }
  used_ = 0;
}

void TraceWriter::close_file() {
  if (!owns_fd_ || fd_ < 0) return;
  const int fd = fd_;
  fd_ = -1;  // closed even when close reports an error
  if (::close(fd) != 0) fail("close", temp_path_.empty() ? path_ : temp_path_, errno);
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
  if (binary()) write_npy_header();
  close_file();
  if (!writes_through()) rename_to(target_);
  state_ = State::Finished;
  final_path_ = target_;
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
  if (binary() && fd_ >= 0) {
    attempt([&] {
      // The records wholly in the file (a failed write may leave part of one).
      const std::size_t record = sizeof(double) * (1 + columns_.size()) + npy_stage_width_;
      rows_ = flushed_ > npy_header_size_ ? (flushed_ - npy_header_size_) / record : 0;
      write_npy_header();
    });
  }
  attempt([&] { close_file(); });
  if (!writes_through()) {
    const std::string target = target_ + ".incomplete";
    final_path_ = temp_path_;  // where the data stays if the rename fails
    attempt([&] {
      rename_to(target);
      final_path_ = target;
    });
  }
  if (!first_error.empty()) throw IoError(first_error);
}

}  // namespace hic::trace
