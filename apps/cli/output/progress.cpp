#include "cli/output/progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace capkit::cli {
namespace {

std::string clock_text(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  return buffer;
}

}  // namespace

bool stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }

Progress::Progress(std::ostream& out, std::string label, std::string what, std::size_t total, std::size_t already,
                   bool terminal, double interval_s)
    : out_(out),
      label_(std::move(label)),
      what_(std::move(what)),
      total_(total),
      already_(already),
      terminal_(terminal),
      interval_(interval_s),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

std::string Progress::text(std::size_t done, double elapsed) const {
  const double fraction = total_ ? static_cast<double>(done) / static_cast<double>(total_) : 1.0;
  const double rate = elapsed > 0 ? static_cast<double>(done - already_) / elapsed : 0.0;
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, "%zu/%zu %s (%.1f%%), %.1f %s/s, %s left", done, total_, what_.c_str(),
                100.0 * fraction, rate, what_.c_str(),
                rate > 0 ? clock_text(static_cast<double>(total_ - done) / rate).c_str() : "?");
  return buffer;
}

void Progress::update(std::size_t done) {
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  if (since < (terminal_ ? 0.1 : interval_)) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  if (terminal_) {
    const int width = 30;
    const auto filled = total_ ? static_cast<int>(width * done / total_) : width;
    out_ << "\r" << label_ << ": [" << std::string(static_cast<std::size_t>(filled), '#')
         << std::string(static_cast<std::size_t>(width - filled), '.') << "] " << text(done, elapsed) << "\x1b[K"
         << std::flush;
  } else {
    out_ << label_ << ": " << text(done, elapsed) << "\n" << std::flush;
  }
}

void Progress::finish(std::size_t done) {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  char rate[64];
  std::snprintf(rate, sizeof rate, "%.1f", elapsed > 0 ? static_cast<double>(done - already_) / elapsed : 0.0);
  out_ << (terminal_ ? "\r" : "") << label_ << ": " << done << "/" << total_ << " " << what_ << " in "
       << clock_text(elapsed) << " (" << rate << " " << what_ << "/s this run)" << (terminal_ ? "\x1b[K" : "")
       << "\n"
       << std::flush;
}

}  // namespace capkit::cli
