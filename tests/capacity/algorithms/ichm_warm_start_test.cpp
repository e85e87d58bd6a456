// ICHM warm-started along a sequence of nearby problems (ichm.hpp, "Warm start"): every frame is
// checked against oracles independent of the warm start — the vertices against the original
// constraints, every facet's gap by CLP on the un-reduced LP — and against a cold solve of the same
// frame; the fallbacks (jump, shape, rank) are exercised.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <random>
#include <thread>
#include <utility>
#include <vector>

#include "algorithms/ichm_test_util.hpp"
#include "geometry/polytope_test_util.hpp"
#include "capkit/capacity/algorithms/ichm.hpp"
#include "capkit/capacity/errors.hpp"
#include "capkit/capacity/geometry/hausdorff_distance.hpp"

namespace capkit {
namespace {

using testing::independent_max_facet_gap;
using testing::max_constraint_violation;
using testing::random_matrix;

// A smooth motion of the force problem {f | Jᵀ f = N F + b, 0 ≤ F ≤ F_max}: J and N rotate slowly,
// frame k at "time" k · step.
struct ForceMotion {
  Eigen::MatrixXd J0, J1, N0, N1;
  Eigen::VectorXd F_max;
  bool bias = false;
  IchmProblem at(double t) const {
    IchmProblem p;
    const Eigen::MatrixXd J = std::cos(t) * J0 + std::sin(t) * J1;
    const Eigen::MatrixXd N = std::cos(t) * N0 + std::sin(t) * N1;
    p.A = J.transpose();
    p.B = N;
    p.y_min = Eigen::VectorXd::Zero(N.cols());
    p.y_max = F_max;
    if (bias) p.b = -N * (0.3 * F_max);
    return p;
  }
};

ForceMotion force_motion(Eigen::Index dim, Eigen::Index n, Eigen::Index L, unsigned seed, bool bias) {
  std::mt19937 rng(seed);
  ForceMotion m;
  m.J0 = random_matrix(dim, n, rng);
  m.J1 = random_matrix(dim, n, rng);
  m.N0 = random_matrix(n, L, rng);
  m.N1 = random_matrix(n, L, rng);
  m.F_max = random_matrix(L, 1, rng, 0.5, 2.0);
  m.bias = bias;
  return m;
}

// The velocity-like set {J q̇ | l_min ≤ −Nᵀ q̇ ≤ l_max} (A = −Nᵀ L × n, B = I): the dual form.
IchmProblem velocity_problem(const ForceMotion& m, double t) {
  IchmProblem p;
  const Eigen::MatrixXd J = std::cos(t) * m.J0 + std::sin(t) * m.J1;
  const Eigen::MatrixXd N = std::cos(t) * m.N0 + std::sin(t) * m.N1;
  p.A = -N.transpose();
  p.B = Eigen::MatrixXd::Identity(N.cols(), N.cols());
  p.y_min = -m.F_max;
  p.y_max = m.F_max;
  p.P = J;
  return p;
}

double extent_of(const Polytope& P) { return extent(P); }

// Runs a sequence warm and cold and checks every warm frame.
struct SequenceFigures {
  int warm_frames = 0;
  long warm_lps = 0, cold_lps = 0;
  long saved = 0;
  double worst_hausdorff_over_tol = 0;
};

SequenceFigures check_sequence(const std::vector<IchmProblem>& frames, const IchmOptions& options) {
  SequenceFigures figures;
  IchmWarmStart warm;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const IchmProblem& p = frames[k];
    const IchmResult w = ichm(p, options, warm);
    const IchmResult c = ichm(p, options);
    SCOPED_TRACE("frame " + std::to_string(k) + ": " + w.report.summary());
    const double size = extent_of(c.polytope);
    EXPECT_TRUE(w.report.converged);
    // inner: every vertex satisfies the original constraints
    EXPECT_LT(max_constraint_violation(p, w), 1e-9);
    // certified: every facet's true gap (CLP, original variables) within the reported tolerance
    const double gap = independent_max_facet_gap(p, w.polytope);
    EXPECT_LE(gap, w.report.tolerance_reached + 1e-8 * size);
    EXPECT_LE(w.report.tolerance_reached, options.tolerance + 1e-8 * size);
    // the same set as a cold solve, up to the facet criterion (an inner polytope within the
    // tolerance along each of its facet normals is within a small multiple of it everywhere)
    const double h = hausdorff_distance(w.polytope, c.polytope);
    figures.worst_hausdorff_over_tol = std::max(figures.worst_hausdorff_over_tol, h / options.tolerance);
    EXPECT_LE(h, 3 * options.tolerance);
    if (k == 0) {
      EXPECT_EQ(w.report.start, IchmStart::cold);
    }
    if (w.report.start == IchmStart::warm) {
      ++figures.warm_frames;
      figures.saved += w.report.vertices_from_bases + w.report.facets_certified_by_bounds;
    }
    figures.warm_lps += w.report.lp_count;
    figures.cold_lps += c.report.lp_count;
  }
  return figures;
}

std::vector<IchmProblem> force_frames(const ForceMotion& m, int count, double step) {
  std::vector<IchmProblem> frames;
  for (int k = 0; k < count; ++k) frames.push_back(m.at(step * k));
  return frames;
}

// Force polytopes along a motion in 3-D (the triangle hull), 4-D (Qhull's general hull) and 2-D:
// every warm frame certified by check_sequence's oracles; where the hull carries most facets over
// (3-D), the warm start saves most LPs.
struct ForceSequence {
  const char* name;
  Eigen::Index dim, joints, muscles;
  unsigned seed;
  bool bias;
  int frames;
  double tolerance;  ///< a fraction of the first frame's extent
  enum class Saving { most, some, unchecked } lps;
};

class IchmWarmStartForce : public ::testing::TestWithParam<ForceSequence> {};

TEST_P(IchmWarmStartForce, EveryFrameIsWarmAndCertified) {
  const ForceSequence& s = GetParam();
  const ForceMotion m = force_motion(s.dim, s.joints, s.muscles, s.seed, s.bias);
  const std::vector<IchmProblem> frames = force_frames(m, s.frames, 0.004);
  const IchmResult probe = ichm(frames[0], IchmOptions{0.0});
  const SequenceFigures f = check_sequence(frames, IchmOptions{s.tolerance * extent_of(probe.polytope)});
  EXPECT_EQ(f.warm_frames, s.frames - 1);
  if (s.lps == ForceSequence::Saving::most) {
    EXPECT_LT(f.warm_lps, f.cold_lps / 2) << "the warm start saves most LPs";
    EXPECT_GT(f.saved, 0);
  } else if (s.lps == ForceSequence::Saving::some) {
    EXPECT_LT(f.warm_lps, f.cold_lps);
  }
}

INSTANTIATE_TEST_SUITE_P(
    IchmWarmStart, IchmWarmStartForce,
    ::testing::Values(ForceSequence{"ThreeDimensional", 3, 7, 30, 11, true, 30, 0.02, ForceSequence::Saving::most},
                      ForceSequence{"FourDimensionalGeneralHull", 4, 7, 16, 12, false, 12, 0.05,
                                    ForceSequence::Saving::some},
                      ForceSequence{"Planar", 2, 5, 12, 13, true, 12, 0.01, ForceSequence::Saving::unchecked}),
    [](const ::testing::TestParamInfo<ForceSequence>& sequence) { return std::string(sequence.param.name); });

TEST(IchmWarmStart, DualFormVelocitySets) {
  const ForceMotion m = force_motion(3, 7, 30, 14, false);
  std::vector<IchmProblem> frames;
  for (int k = 0; k < 20; ++k) frames.push_back(velocity_problem(m, 0.004 * k));
  const IchmResult probe = ichm(frames[0], IchmOptions{0.0});
  ASSERT_EQ(probe.report.formulation, IchmFormulation::dual_in_z);
  const SequenceFigures f = check_sequence(frames, IchmOptions{0.02 * extent_of(probe.polytope)});
  EXPECT_EQ(f.warm_frames, 19);
  EXPECT_LT(f.warm_lps, f.cold_lps / 2);
}

TEST(IchmWarmStart, RandomWalkWithJumpsFallsBackToColdAndSaysSo) {
  const ForceMotion m = force_motion(3, 7, 24, 15, true);
  std::mt19937 rng(16);
  std::normal_distribution<double> small(0.0, 0.004);
  std::vector<IchmProblem> frames;
  std::vector<bool> jump;
  double t = 0;
  for (int k = 0; k < 40; ++k) {
    const bool j = k % 13 == 12;
    t += j ? 1.3 : small(rng);
    frames.push_back(m.at(t));
    jump.push_back(j);
  }
  const IchmResult probe = ichm(frames[0], IchmOptions{0.0});
  const IchmOptions options{0.02 * extent_of(probe.polytope)};
  check_sequence(frames, options);
  IchmWarmStart warm;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const IchmResult w = ichm(frames[k], options, warm);
    if (!jump[k]) continue;
    EXPECT_EQ(w.report.start, IchmStart::cold_fallback) << "frame " << k;
    EXPECT_NE(w.report.start_note.find("jump"), std::string::npos) << w.report.start_note;
    EXPECT_NE(w.report.summary().find("did not fit"), std::string::npos);
    // a fallback is a cold solve: the same polytope exactly
    const IchmResult c = ichm(frames[k], options);
    EXPECT_EQ(w.polytope.vertices(), c.polytope.vertices());
    EXPECT_EQ(w.report.lp_count, c.report.lp_count);
  }
}

TEST(IchmWarmStart, AnotherShapeOrAChangeOfRankFallsBack) {
  const ForceMotion m = force_motion(3, 7, 20, 17, false);
  const IchmOptions options{0.05};
  IchmWarmStart warm;
  static_cast<void>(ichm(m.at(0), options, warm));
  ASSERT_FALSE(warm.empty());
  EXPECT_GT(warm.vertex_count(), 4);
  EXPECT_GT(warm.facet_count(), 4u);
  // one muscle more: another LP shape
  const ForceMotion other = force_motion(3, 7, 21, 18, false);
  const IchmResult shape = ichm(other.at(0), options, warm);
  EXPECT_EQ(shape.report.start, IchmStart::cold_fallback);
  EXPECT_NE(shape.report.start_note.find("shape"), std::string::npos) << shape.report.start_note;
  // the velocity set of a Jacobian losing a row's rank: the set turns flat
  IchmProblem full = velocity_problem(m, 0);
  IchmWarmStart velocity;
  static_cast<void>(ichm(full, options, velocity));
  IchmProblem flat = full;
  flat.P.row(2) = 0.5 * flat.P.row(0) - 0.25 * flat.P.row(1);
  const IchmResult r = ichm(flat, options, velocity);
  EXPECT_EQ(r.report.start, IchmStart::cold_fallback);
  EXPECT_NE(r.report.start_note.find("rank"), std::string::npos) << r.report.start_note;
  EXPECT_EQ(r.report.affine_dimension, 2);
  EXPECT_TRUE(velocity.empty()) << "a flat set leaves no warm start";
  EXPECT_EQ(ichm(full, options, velocity).report.start, IchmStart::cold);
}

TEST(IchmWarmStart, TheSameInputGivesTheSameOutput) {
  const ForceMotion m = force_motion(3, 7, 30, 19, true);
  const std::vector<IchmProblem> frames = force_frames(m, 10, 0.004);
  const IchmOptions options{0.05};
  IchmWarmStart a, b;
  for (const IchmProblem& p : frames) {
    const IchmWarmStart before = a;  // a copy seeds an identical sequence
    const IchmResult ra = ichm(p, options, a);
    IchmWarmStart c = before;
    const IchmResult rc = ichm(p, options, c);
    const IchmResult rb = ichm(p, options, b);
    EXPECT_EQ(ra.polytope.vertices(), rb.polytope.vertices());
    EXPECT_EQ(ra.polytope.vertices(), rc.polytope.vertices());
    EXPECT_EQ(ra.report.lp_count, rb.report.lp_count);
  }
}

// A solve reuses the storage of the one before on its thread (or its warm start's): never a value.
// Every problem solved after others of other shapes, after a failed solve, and warm-started
// sequences interleaved with it, gives exactly what it gives as the first solve of a new thread.
TEST(IchmWarmStart, SolvesShareStorageButNoValues) {
  const ForceMotion a = force_motion(3, 7, 30, 21, true), b = force_motion(2, 5, 12, 22, false);
  const ForceMotion c = force_motion(3, 7, 40, 23, false);
  std::vector<std::pair<IchmProblem, IchmOptions>> cases = {
      {a.at(0.1), IchmOptions{0.05}}, {b.at(0.2), IchmOptions{0.01}}, {velocity_problem(c, 0.3), IchmOptions{0.02}},
      {c.at(0.4), IchmOptions{0.0}}, {a.at(0.5), IchmOptions{0.2}}};
  cases.back().second.max_lps = 12;  // the budget runs out
  std::vector<IchmResult> first;  // each the first solve of its own thread
  for (const auto& [p, o] : cases)
    std::thread([&first, &p = p, &o = o] { first.push_back(ichm(p, o)); }).join();
  IchmProblem empty = a.at(0);  // Σ y = −1 with y ≥ 0: EmptySet, thrown mid-solve
  empty.G_eq = Eigen::MatrixXd::Ones(1, empty.B.cols());
  empty.h_eq = -Eigen::VectorXd::Ones(1);
  IchmWarmStart warm;
  for (int pass = 0; pass < 2; ++pass)
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const std::size_t k = pass == 0 ? i : cases.size() - 1 - i;
      static_cast<void>(ichm(a.at(0.01 * static_cast<double>(i)), IchmOptions{0.05}, warm));  // warm, between
      if (k == 2) {
        EXPECT_THROW(static_cast<void>(ichm(empty)), EmptySet);
      }
      const IchmResult again = ichm(cases[k].first, cases[k].second);
      SCOPED_TRACE("case " + std::to_string(k) + ", pass " + std::to_string(pass));
      testing::expect_identical(again.polytope, first[k].polytope);
      EXPECT_EQ(again.inputs.y, first[k].inputs.y);
      EXPECT_EQ(again.report.lp_count, first[k].report.lp_count);
      EXPECT_EQ(again.report.simplex_iterations, first[k].report.simplex_iterations);
      EXPECT_EQ(again.report.tolerance_reached, first[k].report.tolerance_reached);
      EXPECT_EQ(again.report.lp_budget_exhausted, first[k].report.lp_budget_exhausted);
    }
}

TEST(IchmWarmStart, AFailedSolveEmptiesTheWarmStart) {
  const ForceMotion m = force_motion(3, 7, 20, 20, false);
  IchmWarmStart warm;
  static_cast<void>(ichm(m.at(0), IchmOptions{0.05}, warm));
  ASSERT_FALSE(warm.empty());
  IchmProblem impossible = m.at(0.001);
  impossible.b = -impossible.B * Eigen::VectorXd::Constant(impossible.B.cols(), 10.0);  // beyond the box
  EXPECT_THROW(static_cast<void>(ichm(impossible, IchmOptions{0.05}, warm)), EmptySet);
  EXPECT_TRUE(warm.empty());
  IchmOptions bad;
  bad.tolerance = -1;
  EXPECT_THROW(static_cast<void>(ichm(m.at(0), bad, warm)), InvalidArgument);
}

}  // namespace
}  // namespace capkit
