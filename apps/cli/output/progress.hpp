#pragma once
/// Progress of a long command on stderr: on a terminal a bar redrawn in place (at most 10 times a
/// second) with the count, the rate and the time left; otherwise (a batch job's log) one plain line
/// every `interval` seconds and one at the end, e.g.
///   sweep: 4500/10000 postures (45.0%), 152.3 postures/s, 0:00:36 left
/// The rate counts the items done by this run (a resumed run starts at `already`).

#include <chrono>
#include <cstddef>
#include <ostream>
#include <string>

namespace capkit::cli {

class Progress {
 public:
  /// `what` names the items (e.g. "postures"); `terminal`: draw the bar (else plain lines).
  Progress(std::ostream& out, std::string label, std::string what, std::size_t total, std::size_t already,
           bool terminal, double interval_s = 10.0);
  /// `done` items in all (already included).
  void update(std::size_t done);
  /// The last line (the bar completed, or a plain line), with the elapsed time.
  void finish(std::size_t done);

 private:
  [[nodiscard]] std::string text(std::size_t done, double elapsed) const;
  std::ostream& out_;
  std::string label_, what_;
  std::size_t total_, already_;
  bool terminal_;
  double interval_;
  std::chrono::steady_clock::time_point start_, last_;
};

/// Whether stderr is a terminal.
[[nodiscard]] bool stderr_is_terminal();

}  // namespace capkit::cli
