#pragma once
// Oracles shared by the ICHM-based tests: bench-case loading, an independent LP over the original
// variables (z, y) by CLP, brute-force vertex sets.
#include "capkit/capacity/checks.hpp"
#include "capkit/capacity/lp/clp_solver.hpp"
#include "capkit/capacity/algorithms/ichm.hpp"
#include "capkit/capacity/lp/linear_program.hpp"
#include "capkit/capacity/geometry/hausdorff_distance.hpp"
#include "capkit/capacity/geometry/polytope.hpp"
#include "capkit/capacity/metrics/reachable_space.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace capkit::testing {

inline Eigen::MatrixXd json_matrix(const nlohmann::json& j) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(j.size()), static_cast<Eigen::Index>(j.at(0).size()));
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index k = 0; k < m.cols(); ++k) m(i, k) = j.at(static_cast<std::size_t>(i)).at(static_cast<std::size_t>(k)).get<double>();
  return m;
}
inline Eigen::VectorXd json_vector(const nlohmann::json& j) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(j.size()));
  for (Eigen::Index i = 0; i < v.size(); ++i) v(i) = j.at(static_cast<std::size_t>(i)).get<double>();
  return v;
}
inline nlohmann::json load_json(const std::filesystem::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

inline Eigen::MatrixXd random_matrix(Eigen::Index rows, Eigen::Index cols, std::mt19937& rng,
                                     double low = -1, double high = 1) {
  std::uniform_real_distribution<double> u(low, high);
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j)
    for (Eigen::Index i = 0; i < rows; ++i) m(i, j) = u(rng);
  return m;
}

// A seeded random reachable-space problem: a `joints`-joint arm (J 3 × joints, M = R Rᵀ + I),
// torque limits ±[5, 20] N m, velocity limits ±[0.5, 2] rad/s, positions within ±0.55 rad, q0 in
// [−0.5, 0.5], horizon 0.2 s — the torque limits bind within the horizon (the LP has rows, not
// just a box).
inline metrics::robot::ReachableSpaceProblem random_reachable_problem(std::mt19937& rng, Eigen::Index joints) {
  metrics::robot::ReachableSpaceProblem p;
  p.J = random_matrix(3, joints, rng);
  const Eigen::MatrixXd R = random_matrix(joints, joints, rng);
  p.M = R * R.transpose() + Eigen::MatrixXd::Identity(joints, joints);
  p.q0 = random_matrix(joints, 1, rng, -0.5, 0.5);
  p.horizon = 0.2;
  p.t_max = random_matrix(joints, 1, rng, 5, 20);
  p.t_min = -p.t_max;
  p.dq_max = random_matrix(joints, 1, rng, 0.5, 2);
  p.dq_min = -p.dq_max;
  p.q_max = Eigen::VectorXd::Constant(joints, 0.55);
  p.q_min = -p.q_max;
  return p;
}

// The reachable-space problem of a bench case (`bench-cases/robot_reachable_space/NNN.json`: its
// inputs J, M, q0 and limits, its options' horizon).
inline metrics::robot::ReachableSpaceProblem reachable_problem_of_case(const nlohmann::json& c) {
  const nlohmann::json& in = c.at("inputs");
  metrics::robot::ReachableSpaceProblem p;
  p.J = json_matrix(in.at("J"));
  p.M = json_matrix(in.at("M"));
  p.q0 = json_vector(in.at("q0"));
  p.t_min = json_vector(in.at("t_min"));
  p.t_max = json_vector(in.at("t_max"));
  p.dq_min = json_vector(in.at("dq_min"));
  p.dq_max = json_vector(in.at("dq_max"));
  p.q_min = json_vector(in.at("q_min"));
  p.q_max = json_vector(in.at("q_max"));
  p.horizon = c.at("options").at("horizon");
  return p;
}

inline std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no exception)";
}

// h_X(c) = max cᵀ P z over the ORIGINAL variables (z, y) with CLP: no elimination of z, so it is
// independent of ICHM's reduction and of its simplex.
class OriginalLp {
 public:
  explicit OriginalLp(const IchmProblem& p)
      : m_(p.A.cols()), P_(p.P.size() > 0 ? p.P : Eigen::MatrixXd::Identity(m_, m_)),
        solver_(program(p)) {}
  double support(const Eigen::VectorXd& c) {
    Eigen::VectorXd cost = Eigen::VectorXd::Zero(solver_.program().num_variables());
    cost.head(m_) = P_.transpose() * c;
    const LpResult r = solver_.maximize(cost);
    EXPECT_TRUE(r.optimal()) << r.message;
    return r.objective;
  }

 private:
  static LinearProgram program(const IchmProblem& p) {
    const Eigen::Index k = p.A.rows(), m = p.A.cols(), L = p.B.cols(), s = p.G_eq.rows(),
                       r = p.G_in.rows();
    Eigen::MatrixXd rows = Eigen::MatrixXd::Zero(k + s + r, m + L);
    Eigen::VectorXd lo(rows.rows()), hi(rows.rows());
    rows.topLeftCorner(k, m) = p.A;
    rows.block(0, m, k, L) = -p.B;
    lo.head(k) = hi.head(k) = p.b.size() > 0 ? p.b : Eigen::VectorXd::Zero(k);
    if (s > 0) {
      rows.block(k, m, s, L) = p.G_eq;
      lo.segment(k, s) = hi.segment(k, s) = p.h_eq;
    }
    if (r > 0) {
      rows.block(k + s, m, r, L) = p.G_in;
      lo.tail(r).setConstant(-std::numeric_limits<double>::infinity());
      hi.tail(r) = p.h_in;
    }
    Eigen::VectorXd cl(m + L), cu(m + L);
    cl << Eigen::VectorXd::Constant(m, -std::numeric_limits<double>::infinity()), p.y_min;
    cu << Eigen::VectorXd::Constant(m, std::numeric_limits<double>::infinity()), p.y_max;
    return LinearProgram(rows, lo, hi, cl, cu);
  }
  Eigen::Index m_;
  Eigen::MatrixXd P_;
  ClpSolver solver_;
};

// max over the rows of H of (h_X(n) − d): the facet gap, recomputed independently.
inline double independent_max_facet_gap(const IchmProblem& p, const Polytope& P) {
  OriginalLp lp(p);
  double worst = -std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < P.H().rows(); ++i)
    worst = std::max(worst, lp.support(P.H().row(i).transpose()) - P.d()(i));
  return worst;
}

// The largest violation of the original constraints by the (z, y) of the vertices, relative to
// the size of the data.
inline double max_constraint_violation(const IchmProblem& p, const IchmResult& r) {
  const Eigen::MatrixXd P = p.P.size() > 0 ? p.P : Eigen::MatrixXd::Identity(p.A.cols(), p.A.cols());
  double worst = 0;
  for (Eigen::Index j = 0; j < r.inputs.y.cols(); ++j) {
    const Eigen::VectorXd y = r.inputs.y.col(j), z = r.inputs.z.col(j);
    const double scale = 1 + y.cwiseAbs().maxCoeff() * p.B.cwiseAbs().maxCoeff();
    worst = std::max(worst, ((p.y_min - y).cwiseMax(y - p.y_max)).maxCoeff() /
                                (1 + p.y_max.cwiseAbs().maxCoeff()));
    Eigen::VectorXd residual = p.A * z - p.B * y;
    if (p.b.size() > 0) residual -= p.b;
    worst = std::max(worst, residual.cwiseAbs().maxCoeff() / scale);
    if (p.G_in.rows() > 0) worst = std::max(worst, (p.G_in * y - p.h_in).maxCoeff() / scale);
    if (p.G_eq.rows() > 0)
      worst = std::max(worst, (p.G_eq * y - p.h_eq).cwiseAbs().maxCoeff() / scale);
    worst = std::max(worst, (P * z - r.polytope.vertices().col(j)).cwiseAbs().maxCoeff() / scale);
  }
  return worst;
}

// Calls visit(subset) for every k-subset of {0, …, n − 1} (ascending indices), in lexicographic
// order.
inline void for_each_subset(int n, int k, const std::function<void(const std::vector<int>&)>& visit) {
  std::vector<int> subset(static_cast<std::size_t>(k));
  std::function<void(int, int)> choose = [&](int from, int depth) {
    if (depth == k) {
      visit(subset);
      return;
    }
    for (int i = from; i < n; ++i) {
      subset[static_cast<std::size_t>(depth)] = i;
      choose(i + 1, depth + 1);
    }
  };
  choose(0, 0);
}

// The points side by side (rows × n).
inline Eigen::MatrixXd side_by_side(const std::vector<Eigen::VectorXd>& points, Eigen::Index rows) {
  Eigen::MatrixXd M(rows, static_cast<Eigen::Index>(points.size()));
  for (std::size_t j = 0; j < points.size(); ++j) M.col(static_cast<Eigen::Index>(j)) = points[j];
  return M;
}

// All vertices of {y | E y = e, y_min <= y <= y_max} (E has full row rank k): every choice of k
// basic coordinates and bounds for the others, kept when feasible.
inline Eigen::MatrixXd box_section_vertices(const Eigen::MatrixXd& E, const Eigen::VectorXd& e,
                                            const Eigen::VectorXd& y_min,
                                            const Eigen::VectorXd& y_max) {
  const int L = static_cast<int>(y_min.size()), k = static_cast<int>(E.rows());
  std::vector<Eigen::VectorXd> found;
  for_each_subset(L, k, [&](const std::vector<int>& basic) {
    std::vector<int> others;
    for (int i = 0; i < L; ++i)
      if (std::find(basic.begin(), basic.end(), i) == basic.end()) others.push_back(i);
    Eigen::MatrixXd Eb(k, k);
    for (int i = 0; i < k; ++i) Eb.col(i) = E.col(basic[static_cast<std::size_t>(i)]);
    Eigen::FullPivLU<Eigen::MatrixXd> lu(Eb);
    if (lu.rank() < k) return;
    for (long mask = 0; mask < (1L << others.size()); ++mask) {
      Eigen::VectorXd y(L);
      for (std::size_t o = 0; o < others.size(); ++o)
        y(others[o]) = (mask >> o) & 1 ? y_max(others[o]) : y_min(others[o]);
      Eigen::VectorXd rhs = e;
      for (int o : others) rhs -= E.col(o) * y(o);
      const Eigen::VectorXd yb = lu.solve(rhs);
      bool ok = true;
      for (int i = 0; i < k; ++i) {
        const int b = basic[static_cast<std::size_t>(i)];
        y(b) = yb(i);
        const double slack = 1e-9 * (1 + std::abs(y_max(b)) + std::abs(y_min(b)));
        ok &= yb(i) >= y_min(b) - slack && yb(i) <= y_max(b) + slack;
      }
      if (ok) found.push_back(y);
    }
  });
  return side_by_side(found, L);
}

}  // namespace capkit::testing
