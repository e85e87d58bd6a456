// A model against published human strength (strength_table.hpp).
#include "studies/strength_table.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "capkit/capacity/checks.hpp"
#include "capkit/capacity/errors.hpp"
#include "capkit/musculoskeletal/strength_curve.hpp"
#include "capkit/musculoskeletal/strongest_posture.hpp"
#include "studies/csv.hpp"

namespace capkit::studies {
namespace {

namespace msk = capkit::musculoskeletal;

const std::vector<std::string> kHeader = {"name", "measure", "posture", "target", "low", "high", "expect", "source"};

double number(const std::string& where, const std::string& column, const std::string& text) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v) || v < 0)
    throw InvalidArgument(where + "column '" + column + "': '" + text + "' is not a number >= 0");
  return v;
}

const char* measure_name(StrengthMeasure m) {
  switch (m) {
    case StrengthMeasure::moment_positive: return "moment_positive";
    case StrengthMeasure::moment_negative: return "moment_negative";
    default: return "hand_force";
  }
}

}  // namespace

std::vector<StrengthReference> read_strength_table(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InvalidArgument(file.string() + ": cannot be read (a strength table)");
  std::vector<StrengthReference> out;
  std::string line;
  bool header = false;
  for (int number_of_line = 1; std::getline(in, line); ++number_of_line) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') continue;
    const std::string where = file.string() + ":" + std::to_string(number_of_line) + ": ";
    const std::vector<std::string> f = split_csv_line(line, where.substr(0, where.size() - 2));
    if (!header) {
      if (f != kHeader) throw InvalidArgument(where + "expected the header name,measure,posture,target,low,high,expect,source");
      header = true;
      continue;
    }
    if (f.size() != kHeader.size())
      throw InvalidArgument(where + "expected 8 fields (name,measure,posture,target,low,high,expect,source), got " +
                            std::to_string(f.size()));
    StrengthReference r;
    r.name = f[0];
    if (f[1] == "moment_positive") r.measure = StrengthMeasure::moment_positive;
    else if (f[1] == "moment_negative") r.measure = StrengthMeasure::moment_negative;
    else if (f[1] == "hand_force") r.measure = StrengthMeasure::hand_force;
    else throw InvalidArgument(where + "column 'measure': '" + f[1] + "', expected moment_positive, moment_negative or hand_force");
    r.posture = f[2];
    if (r.measure == StrengthMeasure::hand_force) {
      std::istringstream s(f[3]);
      std::vector<double> v;
      for (double x = 0; s >> x;) v.push_back(x);
      if (v.size() != 3 || !s.eof() || !(Eigen::Vector3d(v[0], v[1], v[2]).norm() > 0) ||
          !Eigen::Vector3d(v[0], v[1], v[2]).allFinite())
        throw InvalidArgument(where + "column 'target': '" + f[3] + "', expected a direction \"x y z\" (not zero)");
      r.direction = Eigen::Vector3d(v[0], v[1], v[2]);
    } else {
      if (f[3].empty()) throw InvalidArgument(where + "column 'target': empty, expected a coordinate name");
      r.coordinate = f[3];
    }
    r.low = number(where, "low", f[4]);
    r.high = number(where, "high", f[5]);
    if (r.low > r.high) throw InvalidArgument(where + "column 'low': " + f[4] + " is above 'high' = " + f[5]);
    if (f[6] == "in_range") r.expect = StrengthExpectation::in_range;
    else if (f[6] == "above") r.expect = StrengthExpectation::above;
    else if (f[6] == "below") r.expect = StrengthExpectation::below;
    else throw InvalidArgument(where + "column 'expect': '" + f[6] + "', expected in_range, above or below");
    r.source = f[7];
    out.push_back(std::move(r));
  }
  if (!header) throw InvalidArgument(file.string() + ": no header (expected name,measure,posture,target,low,high,expect,source)");
  if (out.empty()) throw InvalidArgument(file.string() + ": no reference after the header");
  return out;
}

std::vector<msk::ValidationCheck> check_strength(const msk::Evaluator& evaluator,
                                                 const multibody::EndEffector& end_effector,
                                                 const std::vector<StrengthReference>& table, double tolerance) {
  if (!(tolerance >= 0) || !std::isfinite(tolerance))
    checks::fail("check_strength", "tolerance", "expected a finite relative tolerance >= 0");
  const std::vector<std::string>& coordinates = evaluator.coordinate_names();
  std::vector<msk::ValidationCheck> out;
  for (const StrengthReference& r : table) {
    const Eigen::VectorXd q = evaluator.posture(r.posture);
    msk::ValidationCheck c{"strength: " + r.name, r.posture};
    const bool force = r.measure == StrengthMeasure::hand_force;
    c.unit = force ? "N" : "N m";
    double value = std::nan("");
    std::string failure;
    if (force) {
      const msk::HandForceAlong h = msk::hand_force_along(evaluator, q, end_effector, r.direction);
      if (h.feasible && h.bounded) value = h.force;
      else failure = h.feasible ? "the hand force along it is unbounded (a singular posture)"
                                : "the muscles cannot hold the posture";
    } else {
      const auto it = std::find(coordinates.begin(), coordinates.end(), r.coordinate);
      if (it == coordinates.end())
        checks::fail("check_strength", "table", "names coordinate '" + r.coordinate + "' (reference '" + r.name +
                                                    "'), which is no independent coordinate of model '" +
                                                    evaluator.model().name + "'");
      msk::EvaluationOptions eval;
      eval.mass_matrix = false;
      eval.singular_limit = false;
      const msk::JointStrength s =
          msk::joint_strength(msk::evaluate(evaluator, q, {multibody::ground_body}, eval), it - coordinates.begin());
      value = r.measure == StrengthMeasure::moment_positive ? s.positive : -s.negative;
    }
    const double low = (1 - tolerance) * r.low, high = (1 + tolerance) * r.high;
    c.figure = value;
    std::ostringstream d;
    d << measure_name(r.measure) << " ";
    if (force) d << "along (" << r.direction.transpose() << ")";
    else d << "about " << r.coordinate;
    d << " at " << r.posture << ": model " << checks::formatted(value) << " " << c.unit << ", published "
      << checks::formatted(r.low) << " ... " << checks::formatted(r.high) << " " << c.unit << " (" << r.source
      << "; widened by " << checks::formatted(100 * tolerance) << " %)";
    if (!failure.empty()) {
      c.passed = false;
      d << ": not computed, " << failure;
    } else {
      const bool above = value > high, below = value < low;
      const StrengthExpectation found =
          above ? StrengthExpectation::above : below ? StrengthExpectation::below : StrengthExpectation::in_range;
      c.passed = found == r.expect;
      c.threshold = r.expect == StrengthExpectation::below ? low : high;
      const char* words[] = {"within the range", "above the range", "below the range"};
      d << ": " << words[static_cast<int>(found)] << (c.passed ? ", as the table expects" : ", where the table expects ")
        << (c.passed ? "" : words[static_cast<int>(r.expect)]);
      if (found == StrengthExpectation::above)
        d << " (every muscle fully active at once exceeds voluntary strength: docs/models.md)";
    }
    c.detail = d.str();
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace capkit::studies
