#include "sweep/progress.h"

#include <cstdio>

namespace hic::sweep {

namespace {

std::string seconds_text(double s) {
  char buffer[32];
  if (s < 60) {
    std::snprintf(buffer, sizeof buffer, "%.0fs", s);
  } else if (s < 3600) {
    std::snprintf(buffer, sizeof buffer, "%dm%02ds", static_cast<int>(s / 60),
                  static_cast<int>(s) % 60);
  } else {
    std::snprintf(buffer, sizeof buffer, "%dh%02dm", static_cast<int>(s / 3600),
                  (static_cast<int>(s) / 60) % 60);
  }
  return buffer;
}

}  // namespace

Progress::Progress(std::ostream& out, std::int64_t total, bool bar, bool summary)
    : out_(&out), total_(total), bar_(bar), summary_(summary), start_(std::chrono::steady_clock::now()), last_(start_) {}

void Progress::update(std::int64_t done, std::int64_t failed) {
  if (!bar_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < std::chrono::milliseconds(200) && done < total_) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double rate = elapsed > 0 ? static_cast<double>(done) / elapsed : 0.0;
  const double fraction = total_ > 0 ? static_cast<double>(done) / static_cast<double>(total_) : 1.0;
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(fraction * kWidth);
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(kWidth, '.');
  char line[160];
  std::snprintf(line, sizeof line, "\r[%s] %lld/%lld  %.1f/s  ETA %s  failed %lld ", bar.c_str(),
                static_cast<long long>(done), static_cast<long long>(total_), rate,
                rate > 0 ? seconds_text(static_cast<double>(total_ - done) / rate).c_str() : "?",
                static_cast<long long>(failed));
  *out_ << line << std::flush;
}

void Progress::finish(std::int64_t ran, std::int64_t failed, std::int64_t skipped, double seconds,
                      bool interrupted, const std::string& table) {
  if (bar_) *out_ << '\n';
  if (!summary_) return;
  char line[96];
  std::snprintf(line, sizeof line, " in %.2f s (%.1f variants/s)", seconds,
                seconds > 0 ? static_cast<double>(ran) / seconds : 0.0);
  *out_ << "sweep: " << ran << " variants run, " << failed << " not completed, " << skipped
        << " already done" << line << (interrupted ? ", INTERRUPTED" : "") << " -> " << table
        << '\n';
}

}  // namespace hic::sweep
