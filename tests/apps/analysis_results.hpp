#pragma once
// Where the apps tests write the results of `capkit analyse`: a directory per analysis under
// CAPKIT_ANALYSIS_RESULTS_DIR in the build tree. The ctest entry apps.analysis_schema, which runs
// after the apps tests, validates every result there against docs/analysis.schema.json
// (validate_analysis.py), so each result a test writes is also checked against the schema.

#include <filesystem>
#include <string>

namespace capkit::testing {

/// CAPKIT_ANALYSIS_RESULTS_DIR/<name>, emptied.
inline std::filesystem::path analysis_dir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(CAPKIT_ANALYSIS_RESULTS_DIR) / name;
  std::filesystem::remove_all(dir);
  return dir;
}

}  // namespace capkit::testing
