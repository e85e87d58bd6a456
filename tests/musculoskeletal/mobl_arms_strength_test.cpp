// The hand force polytope against published maximal isometric hand forces of adults: MoBL-ARMS 2.4
// (../shared, read as `capkit analyse --model ... --frame hand` reads it) and the bundled
// upper_limb_7dof.yaml, at the bundled arm's postures `reference` and `arm_at_side_elbow_90`.
//
// The maximal force along a unit direction u is the support
//   h(u) = max { uᵀ f | Jᵀ f = N F − g(q),  F_min ≤ F ≤ F_max }                       (N)
// solved by CLP on these original constraints, and checked against the vertices of the polytope
// human_capacity() computes (ICHM, tolerance 1 N): max_j uᵀ v_j ≤ h(u) (the vertices are feasible
// forces) and close to it. Each h(u) then lies in the adult range of docs/models.md ("The hand
// force polytope against published hand strength"), widened by the tolerance stated there, where
// the doc says the model agrees; where it says the model exceeds voluntary strength (every muscle
// fully active at once), the test asserts that it does, below 2 kN, and that what limits it at the
// LP optimum is what the doc says (the coordinate whose muscles give the largest fraction of their
// torque that way). Sources of every number: docs/models.md.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "capkit/capacity/lp/clp_solver.hpp"
#include "capkit/capacity/lp/linear_program.hpp"
#include "capkit/musculoskeletal/evaluator.hpp"
#include "capkit/musculoskeletal/human_capacity.hpp"
#include "capkit/musculoskeletal/model_file.hpp"
#include "capkit/musculoskeletal/model_osim.hpp"
#include "opensim_test_util.hpp"
#include "shared_data.hpp"

namespace cm = capkit::musculoskeletal;

namespace {

// Ground axes (OpenSim's): x anterior, y superior, z lateral for a right arm.
struct Direction {
  const char* name;
  Eigen::Vector3d u;
};
const std::vector<Direction> directions = {
    {"push forward (+x)", Eigen::Vector3d::UnitX()}, {"pull back (-x)", -Eigen::Vector3d::UnitX()},
    {"up (+y)", Eigen::Vector3d::UnitY()},           {"down (-y)", -Eigen::Vector3d::UnitY()},
    {"lateral (+z)", Eigen::Vector3d::UnitZ()},      {"medial (-z)", -Eigen::Vector3d::UnitZ()}};

// The adult ranges (N) of docs/models.md, per direction in the order above: from the weakest
// women's mean to the strongest men's mean of the sources there.
struct Range {
  double low, high;
};
const std::vector<Range> adult = {{50, 250}, {50, 400}, {50, 330}, {50, 330}, {50, 330}, {50, 330}};
// Tolerance on either end of a range (docs/models.md): 10 %.
constexpr double kTolerance = 0.10;
// Physical bound at these bent-elbow postures, every direction.
constexpr double kPhysicalBound = 2000.0;  // N

// What the doc's table says of a (model, posture, direction): the model's maximal force is in the
// range, or above it (all muscles fully active; still asserted below kPhysicalBound).
enum class Expect { in_range, above };

struct Case {
  std::string model, posture;
  std::vector<Expect> expect;  // per direction
  // per direction, for a force above its range: the coordinate the doc names as what limits it (the
  // one limiting_coordinate() finds at the LP optimum, at ≥ kSaturated of its capacity), or "" for
  // several joints together (none at kSaturated); not checked for a force in range
  std::vector<std::string> limited_by;
  bool singular;  // the shoulder's gimbal singularity (zero elevation): J nearly rank 2, a hidden rotation
};

// h(u) by CLP over (f, F): Jᵀ f − N F = −g, F_min ≤ F ≤ F_max, f free. At the shoulder's gimbal
// singularity (zero elevation: elv_angle's J column, N row and g entry are 1e-16) the rows of
// elv_angle read 0 = 0 and are left out (kept, the LP's scaling makes a random constraint of their
// rounding noise), and the force balance about the rotation they hide is added, from the
// evaluation's SingularLimit: wᵀ(Jᵀ f − N F + g) = 0 (evaluator.hpp; without it the set reaches
// 2–4 kN forward, where the postures around it stay at a few hundred newtons).
// What limits the force at an LP optimum: the coordinate whose muscle torque (N F)ᵢ uses the
// largest fraction of what its muscles can give that way, Σₖ Nᵢₖ·(F_max,k if Nᵢₖ has τᵢ's sign,
// else F_min,k); the shoulder's hidden rotation (SingularLimit) counts as a coordinate.
constexpr double kSaturated = 0.8;  // of a coordinate's capacity: it limits the force
struct Limit {
  std::string coordinate;
  double torque = 0, capacity = 0;  // N m
};
Limit limiting_coordinate(const cm::Evaluation& e, const std::vector<std::string>& names, const Eigen::VectorXd& F) {
  Limit best;
  double best_fraction = -1;
  const auto consider = [&](const std::string& name, const Eigen::VectorXd& row) {
    const double torque = row.dot(F);
    double capacity = 0;
    for (Eigen::Index k = 0; k < F.size(); ++k)
      capacity += (row(k) > 0) == (torque > 0) ? row(k) * e.F_max(k) : row(k) * e.F_min(k);
    if (std::abs(capacity) < 1.0 || (capacity > 0) != (torque > 0)) return;  // N m: a coordinate its muscles barely move
    if (torque / capacity > best_fraction) best_fraction = torque / capacity, best = Limit{name, torque, capacity};
  };
  for (Eigen::Index i = 0; i < e.N.rows(); ++i) consider(names[static_cast<std::size_t>(i)], e.N.row(i).transpose());
  if (e.singular_limit) consider("hidden rotation", e.singular_limit->N);
  return best;
}

struct Support {
  double h = std::numeric_limits<double>::quiet_NaN();  // N
  Limit limit;
};

std::vector<Support> supports_by_lp(const cm::Evaluation& e, const std::vector<std::string>& names) {
  const Eigen::Index m = e.N.cols();
  Eigen::MatrixXd full(e.N.rows(), 3 + m);
  full << e.J.transpose(), -e.N;
  std::vector<Eigen::Index> rows;
  for (Eigen::Index i = 0; i < full.rows(); ++i)
    if (full.row(i).cwiseAbs().maxCoeff() > 1e-12 * full.cwiseAbs().maxCoeff() ||
        std::abs(e.gravity(i)) > 1e-12 * e.gravity.cwiseAbs().maxCoeff())
      rows.push_back(i);
  const Eigen::Index kept = static_cast<Eigen::Index>(rows.size());
  Eigen::MatrixXd A(kept + (e.singular_limit ? 1 : 0), 3 + m);
  Eigen::VectorXd b(A.rows());
  for (Eigen::Index k = 0; k < kept; ++k) {
    A.row(k) = full.row(rows[static_cast<std::size_t>(k)]);
    b(k) = -e.gravity(rows[static_cast<std::size_t>(k)]);
  }
  if (e.singular_limit) {
    A.row(kept) << e.singular_limit->J.transpose(), -e.singular_limit->N.transpose();
    b(kept) = -e.singular_limit->gravity;
  }
  Eigen::VectorXd lower(3 + m), upper(3 + m);
  lower << Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity()), e.F_min;
  upper << Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), e.F_max;
  capkit::ClpSolver solver(capkit::LinearProgram(A, b, b, lower, upper));
  std::vector<Support> h;
  for (const Direction& d : directions) {
    Eigen::VectorXd c = Eigen::VectorXd::Zero(3 + m);
    c.head<3>() = d.u;
    const capkit::LpResult r = solver.maximize(c);
    EXPECT_TRUE(r.optimal()) << capkit::to_string(r.status) << " for " << d.name;
    h.push_back(r.optimal() ? Support{r.objective, limiting_coordinate(e, names, r.x.tail(m))} : Support{});
  }
  return h;
}

// The supports of one model at one posture, both ways, checked against each other and against the
// ranges; returns h(u) by direction name.
std::map<std::string, Support> check_model(const cm::Evaluator& evaluator, const Eigen::VectorXd& q,
                                          const std::string& frame, const Case& c) {
  const cm::HumanCapacityOptions options = [] {
    cm::HumanCapacityOptions o;
    o.compute = cm::HumanMetricSwitches{true, false, false, false, false, false};
    o.task_axes = std::vector<int>{0, 1, 2};
    return o;
  }();
  const cm::HumanCapacity capacity = cm::human_capacity(evaluator, q, {frame, Eigen::Vector3d::Zero()}, options);
  EXPECT_EQ(Eigen::FullPivLU<Eigen::MatrixXd>(capacity.evaluation.J).rank(), 3) << c.model << " " << c.posture;
  // The singular posture: the smallest singular value of J is below 3 cm (the hand barely moves
  // that way per radian: 1.7 cm MoBL-ARMS, 2.5 cm the bundled arm), elsewhere above.
  const double smallest = Eigen::JacobiSVD<Eigen::MatrixXd>(capacity.evaluation.J).singularValues().minCoeff();
  if (c.singular) {
    EXPECT_LT(smallest, 0.03) << c.model << " " << c.posture;
    EXPECT_TRUE(capacity.evaluation.singular_limit && capacity.moving.hidden_rotation) << c.model;
  } else {
    EXPECT_GT(smallest, 0.03) << c.model << " " << c.posture;
  }
  EXPECT_TRUE(capacity.failures.empty()) << c.model << " " << c.posture;
  const std::vector<std::string>& names = evaluator.coordinate_names();
  const std::vector<Support> supports = supports_by_lp(capacity.evaluation, names);
  std::vector<double> h;
  for (const Support& s : supports) h.push_back(s.h);
  if (c.singular && capacity.evaluation.singular_limit) {
    // The limit of the neighbouring postures: 1e-3 rad of the unlocking coordinate away, a regular
    // posture (no row left out, none added), the supports move by O(1e-3).
    Eigen::VectorXd near = q;
    near(capacity.evaluation.singular_limit->coordinate) += 1e-3;
    const cm::Evaluation neighbour = cm::evaluate(evaluator, near, {frame, Eigen::Vector3d::Zero()});
    EXPECT_FALSE(neighbour.singular_limit);
    const std::vector<Support> h_near = supports_by_lp(neighbour, names);
    for (std::size_t i = 0; i < directions.size(); ++i)
      EXPECT_NEAR(h[i], h_near[i].h, 0.01 * std::abs(h_near[i].h) + 1.0) << c.model << " " << directions[i].name;
  }
  std::map<std::string, Support> out;
  if (!capacity.force_polytope) {
    ADD_FAILURE() << c.model << " " << c.posture << ": no force polytope";
    return out;
  }
  const Eigen::MatrixXd& V = capacity.force_polytope->polytope.vertices();
  const double reached = capacity.force_polytope->report.tolerance_reached;
  EXPECT_TRUE(capacity.force_polytope->report.converged) << capacity.force_polytope->report.summary();
  for (std::size_t i = 0; i < directions.size(); ++i) {
    const Direction& d = directions[i];
    const std::string where = c.model + " at " + c.posture + ", " + d.name;
    const double from_vertices = (d.u.transpose() * V).maxCoeff();
    // Oracle: the inner polytope's support is at most the LP's and within a few tolerances of it.
    EXPECT_LE(from_vertices, h[i] + 1e-6 * (1.0 + std::abs(h[i]))) << where;
    EXPECT_GE(from_vertices, h[i] - std::max(3.0 * reached, 1.0)) << where << " (ICHM reached " << reached << " N)";
    const Range r = adult[i];
    EXPECT_LT(h[i], kPhysicalBound) << where;
    if (c.expect[i] == Expect::in_range) {
      EXPECT_GE(h[i], (1.0 - kTolerance) * r.low) << where;
      EXPECT_LE(h[i], (1.0 + kTolerance) * r.high) << where;
    } else {
      EXPECT_GT(h[i], (1.0 + kTolerance) * r.high) << where << ": the doc says it exceeds the range";
      const Limit& limit = supports[i].limit;
      if (c.limited_by[i].empty()) {
        EXPECT_LT(limit.torque / limit.capacity, kSaturated) << where << ": " << limit.coordinate;
      } else {
        EXPECT_EQ(limit.coordinate, c.limited_by[i]) << where << ": the doc names what limits it";
        EXPECT_GE(limit.torque / limit.capacity, kSaturated) << where << ": " << limit.coordinate;
      }
    }
    out[d.name] = supports[i];
  }
  return out;
}

void print_table(const std::string& model, const std::string& posture, const std::map<std::string, Support>& h) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(1);
  for (const Direction& d : directions) {
    const auto it = h.find(d.name);
    if (it != h.end())
      s << "| " << model << " | " << posture << " | " << d.name << " | " << it->second.h << " | "
        << it->second.limit.coordinate << " " << it->second.limit.torque << " of " << it->second.limit.capacity
        << " N m |\n";
  }
  std::cout << s.str();
}

// MoBL-ARMS's seven coordinates at the bundled arm's named postures (same order: elv_angle,
// shoulder_elv, shoulder_rot, elbow_flexion, pro_sup, deviation, flexion; the wrist at 0).
Eigen::VectorXd mobl_posture(const cm::Evaluator& mobl, double elv_angle, double shoulder_elv, double elbow) {
  Eigen::VectorXd q = mobl.default_posture();
  const std::map<std::string, double> values = {{"elv_angle", elv_angle}, {"shoulder_elv", shoulder_elv},
                                                {"shoulder_rot", 0.0},    {"elbow_flexion", elbow},
                                                {"pro_sup", 0.0},         {"deviation", 0.0},
                                                {"flexion", 0.0}};
  const std::vector<std::string>& names = mobl.coordinate_names();
  for (const auto& [name, value] : values) {
    bool found = false;
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] == name) q(static_cast<Eigen::Index>(i)) = value, found = true;
    }
    EXPECT_TRUE(found) << "MoBL-ARMS has no coordinate '" << name << "'";
  }
  return q;
}

constexpr Expect in = Expect::in_range, above = Expect::above;

}  // namespace

TEST(MoblArmsStrength, MaximalHandForcesAtReferenceAndArmAtSideAreWithinAdultRanges) {
  CAPKIT_SHARED_FILE_OR_SKIP(file, capkit::testing::mobl_arms);
  const cm::Evaluator mobl(cm::read_osim(file));
  const Case reference{"MoBL-ARMS", "reference", {above, above, in, in, in, in},
                       {"elbow_flexion", "elbow_flexion", "", "", "", ""}, false};
  const Case at_side{"MoBL-ARMS", "arm_at_side_elbow_90", {above, above, above, in, in, in},
                     {"hidden rotation", "elbow_flexion", "elbow_flexion", "", "", ""}, true};
  print_table("MoBL-ARMS", "reference",
              check_model(mobl, mobl_posture(mobl, 1.0472, 0.6981, 1.5708), "hand", reference));
  print_table("MoBL-ARMS", "arm_at_side_elbow_90",
              check_model(mobl, mobl_posture(mobl, 0.0, 0.0, 1.5708), "hand", at_side));
}

TEST(UpperLimbStrength, MaximalHandForcesAtReferenceAndArmAtSideAreWithinAdultRanges) {
  const cm::Evaluator yaml(cm::load_model(capkit::testing::source_dir() / "data/models/upper_limb_7dof.yaml"));
  const Case reference{"upper_limb_7dof", "reference", {above, above, in, in, in, in},
                       {"", "elbow_flexion", "", "", "", ""}, false};
  const Case at_side{"upper_limb_7dof", "arm_at_side_elbow_90", {above, above, in, in, in, in},
                     {"hidden rotation", "elbow_flexion", "", "", "", ""}, true};
  const std::string frame = yaml.model().end_effector;
  print_table("upper_limb_7dof", "reference", check_model(yaml, yaml.posture("reference"), frame, reference));
  print_table("upper_limb_7dof", "arm_at_side_elbow_90",
              check_model(yaml, yaml.posture("arm_at_side_elbow_90"), frame, at_side));
}
