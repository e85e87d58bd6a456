#pragma once
// The readers the fuzzer drives (tests/fuzz/fuzz_main.cpp), one table: each reads one input text and
// says what became of it.
//
//   rejected  — a capkit exception (errors.hpp, or the app's CaseError) whose message names the
//               input's source (file name): the clear error a user must get; also a model that
//               validates but whose evaluation is refused naming the muscle (a path point
//               kilometres away: absurd but finite numbers);
//   accepted  — a model came out, and it is usable: an independent check passes (the musculoskeletal
//               model, YAML or .osim, builds its evaluator and evaluates to finite numbers at its
//               default and named postures; the robot evaluates to finite numbers at its default
//               posture with ordered, non-NaN limits; the case file names a known metric; the motion
//               (.mot, .sto: read for the bundled 7-DOF arm and for arm26) has finite, strictly
//               increasing times and finite postures);
//   finding   — anything else: another exception type, a message that does not name the source, or
//               an accepted model that fails its check (a silently wrong model). Crashes and hangs
//               are caught by the driver.

#include <filesystem>
#include <string>
#include <vector>

namespace capkit::fuzz {

enum class Verdict { accepted, rejected, finding };

struct Outcome {
  Verdict verdict = Verdict::accepted;
  std::string detail;  ///< the error message, or what is wrong
};

struct Reader {
  std::string name;                     ///< "yaml", "urdf", "case", "osim", "mot", "sto"
  std::vector<std::string> extensions;  ///< of its seed files, e.g. ".yaml"
  /// Seed folders searched (recursively) when none are given: the bundled data and ../shared.
  std::vector<std::filesystem::path> seed_dirs;
  /// Reads `text`; `file` holds the same text (for readers that read files) and its file name is
  /// the source the messages must name.
  Outcome (*read)(const std::string& text, const std::filesystem::path& file);
};

/// Every reader, in a fixed order.
[[nodiscard]] const std::vector<Reader>& readers();

}  // namespace capkit::fuzz
