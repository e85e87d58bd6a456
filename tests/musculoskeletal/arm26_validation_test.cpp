// Proof on OpenSim's own arm26 results (../shared/models/arm26, ../shared/datasets/arm26_elbow_flex;
// skipped with a message when absent): (1) lengths and moment arms along the motion are smooth and
// are central differences of the lengths (relative 1e-6), wrapping included; (2) OpenSim's static-
// optimisation forces times our moment arms reproduce OpenSim's inverse-dynamics moments within 2 %
// of each coordinate's peak at every frame; (3) our inverse dynamics (6 Hz low-pass as OpenSim's
// setup) reproduces OpenSim's within 2 % of peak; (4) our static optimisation follows OpenSim's:
// per-muscle RMS difference <= 5 % of the largest peak force. The figures are printed (and quoted in
// docs/validation.md).
#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <iostream>

#include "capkit/multibody/inverse_dynamics.hpp"
#include "capkit/musculoskeletal/evaluator.hpp"
#include "capkit/musculoskeletal/model_file.hpp"
#include "capkit/musculoskeletal/muscle_analysis.hpp"
#include "capkit/musculoskeletal/opensim_results.hpp"
#include "capkit/musculoskeletal/static_optimization.hpp"
#include "shared_data.hpp"

namespace capkit::musculoskeletal {
namespace {

struct Arm26 {
  Evaluator evaluator;
  multibody::Motion motion;
  multibody::MotionKinematics filtered;  // 6 Hz, as OpenSim's setup files
  OpenSimResults opensim;                // OpenSim's results
};

Arm26 load(const std::filesystem::path& model, const std::filesystem::path& data) {
  Evaluator e(load_model(model));
  multibody::Motion m = multibody::read_motion(data / "arm26_InverseKinematics.mot", e.model());
  multibody::MotionKinematicsOptions o;
  o.lowpass = true;
  o.filter.cutoff = 6.0;
  multibody::MotionKinematics k = multibody::motion_kinematics(m, o);
  return {std::move(e), std::move(m), std::move(k), read_opensim_results(opensim_result_files(data, "arm26"))};
}

#define ARM26_OR_SKIP(var)                                                        \
  CAPKIT_SHARED_FILE_OR_SKIP(model_path, "models/arm26/arm26.osim");              \
  CAPKIT_SHARED_FILE_OR_SKIP(data_path, "datasets/arm26_elbow_flex");            \
  const Arm26 var = load(model_path, data_path)

TEST(Arm26, MomentArmsAreSmoothDerivativesOfTheLengths) {
  ARM26_OR_SKIP(a);
  const Evaluator& e = a.evaluator;
  const MuscleAnalysis ma = muscle_analysis(e, a.motion);
  ASSERT_EQ(ma.coordinates, (std::vector<std::string>{"r_shoulder_elev", "r_elbow_flex"}));
  const double h = 1e-6;
  double worst = 0.0;
  for (Eigen::Index k = 0; k < a.motion.time.size(); ++k) {
    const Eigen::VectorXd q = a.motion.q.col(k);
    for (Eigen::Index i = 0; i < 2; ++i) {
      Eigen::VectorXd qp = q, qm = q;
      qp(i) += h;
      qm(i) -= h;
      const Eigen::VectorXd fd = -(muscle_lengths(e, qp) - muscle_lengths(e, qm)) / (2 * h);
      const Eigen::VectorXd r = ma.moment_arms[static_cast<std::size_t>(i)].row(k).transpose();
      const double err = (r - fd).cwiseAbs().maxCoeff() / fd.cwiseAbs().maxCoeff();
      worst = std::max(worst, err);
      EXPECT_LT(err, 1e-6) << ma.coordinates[static_cast<std::size_t>(i)] << " frame " << k;
    }
  }
  // smooth: the lengths' increments are the moment arms integrated along the motion (trapezoid rule)
  double integration = 0.0;
  for (Eigen::Index k = 0; k + 1 < a.motion.time.size(); ++k) {
    const Eigen::VectorXd dq = a.motion.q.col(k + 1) - a.motion.q.col(k);
    Eigen::VectorXd predicted = Eigen::VectorXd::Zero(ma.muscles.size());
    for (Eigen::Index i = 0; i < 2; ++i)
      predicted -= 0.5 * dq(i) * (ma.moment_arms[static_cast<std::size_t>(i)].row(k) +
                                  ma.moment_arms[static_cast<std::size_t>(i)].row(k + 1)).transpose();
    const Eigen::VectorXd actual = (ma.lengths.row(k + 1) - ma.lengths.row(k)).transpose();
    integration = std::max(integration, (actual - predicted).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(integration, 2e-5);  // m, per frame (the elbow moves up to ~2 deg per frame)
  std::cout << "arm26 moment arms vs central differences: worst relative error " << worst
            << "; lengths vs integrated moment arms: worst " << integration << " m per frame\n";
}

TEST(Arm26, OpenSimsForcesTimesOurMomentArmsGiveOpenSimsMoments) {
  ARM26_OR_SKIP(a);
  const std::vector<ValidationCheck> checks =
      check_opensim_moments(a.evaluator, a.filtered.time, a.filtered.q, a.opensim);
  ASSERT_EQ(checks.size(), 2u);
  for (const ValidationCheck& c : checks) {
    std::cout << "arm26 " << c.name << ": " << c.detail << "\n";
    EXPECT_TRUE(c.passed) << c.detail;
    EXPECT_LT(c.figure, 2.0);
  }
}

TEST(Arm26, InverseDynamicsFollowsOpenSims) {
  ARM26_OR_SKIP(a);
  const Evaluator& e = a.evaluator;
  const Eigen::MatrixXd tau = storage_columns(a.opensim.inverse_dynamics, e.coordinate_names(), "_moment", "arm26 ID");
  const Eigen::MatrixXd ours = multibody::inverse_dynamics(e, a.filtered).transpose();
  ASSERT_EQ(ours.rows(), tau.rows());
  for (Eigen::Index i = 0; i < 2; ++i) {
    const SeriesDifference d = series_difference(ours.col(i), tau.col(i));
    std::cout << "arm26 " << e.coordinate_names()[static_cast<std::size_t>(i)] << ": our ID vs OpenSim's: RMS "
              << d.rms << " N m, max " << d.max << " N m, peak " << d.peak << " N m (" << 100 * d.max / d.peak
              << " % of peak)\n";
    EXPECT_LT(d.max, 0.02 * d.peak);
  }
}

TEST(Arm26, StaticOptimizationFollowsOpenSims) {
  ARM26_OR_SKIP(a);
  const Evaluator& e = a.evaluator;
  const Eigen::MatrixXd theirs = storage_columns(a.opensim.static_optimization_forces, e.muscle_names(), "", "arm26 SO");
  const double largest = theirs.cwiseAbs().maxCoeff();
  for (const bool passive : {false, true}) {
    StaticOptimizationOptions o;
    o.passive_forces = passive;
    const MotionStaticOptimization so =
        static_optimization(e, a.filtered, multibody::inverse_dynamics(e, a.filtered), o);
    ASSERT_TRUE(so.infeasible.empty());
    double worst = 0.0;
    for (Eigen::Index m = 0; m < theirs.cols(); ++m) {
      const SeriesDifference d = series_difference(so.force.col(m), theirs.col(m));
      worst = std::max(worst, d.rms);
      std::cout << "arm26 SO " << (passive ? "(passive forces in)  " : "(passive forces out) ")
                << e.muscle_names()[static_cast<std::size_t>(m)] << ": RMS " << d.rms << " N, max " << d.max
                << " N, OpenSim's peak " << d.peak << " N\n";
    }
    std::cout << "arm26 SO " << (passive ? "with" : "without") << " passive forces: worst per-muscle RMS " << worst
              << " N = " << 100 * worst / largest << " % of the largest peak force " << largest << " N\n";
    if (!passive) {
      EXPECT_LT(worst, 0.05 * largest);  // OpenSim's formulation
    }
  }
}

}  // namespace
}  // namespace capkit::musculoskeletal
