#pragma once
/// A CSV table (the studies' CSV, studies/csv.hpp: RFC 4180 fields, one record per line, LF or CRLF)
/// read whole: its header and rows of fields, and its numeric columns by name.
/// What `capkit plot` reads (`capkit sweep`'s output: one row per posture, units in the column names).

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

namespace capkit::cli {

struct CsvTable {
  std::filesystem::path file;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  ///< each with header.size() fields
  std::vector<int> lines;                      ///< the line number of each row in the file

  /// The index of the column `name`. @throws std::runtime_error naming the file, the column and
  /// the columns there are.
  [[nodiscard]] std::size_t column(const std::string& name) const;
  /// The column `name` as numbers; an empty field or "nan" is NaN when `allow_missing`.
  /// @throws std::runtime_error "<file>:<line>: column '<name>': '<field>' is not a number".
  [[nodiscard]] Eigen::VectorXd numbers(const std::string& name, bool allow_missing) const;
};

/// Reads `file`. Lines starting with # before the header are comments.
/// @throws std::runtime_error "<file>:<line>: ..." for an unreadable file, a row whose field count
///         differs from the header's, or a file without header; InvalidArgument for a bad quote.
[[nodiscard]] CsvTable read_csv(const std::filesystem::path& file);

/// The unit in a column name: the text in a trailing "[...]" or "(...)", else a trailing "_<unit>"
/// of the known units (N, Nm, N_m, m, m_s, m_s2, rad, deg, s, m3, N3, ...; m_s written m/s), else
/// "". E.g. "force_max_+x_N" → "N", "speed_m_s" → "m/s".
[[nodiscard]] std::string unit_of_column(const std::string& name);

/// The name without its unit, underscores as spaces: "force_max_+x_N" → "force max +x".
[[nodiscard]] std::string label_of_column(const std::string& name);

}  // namespace capkit::cli
