// OpenSim's static-optimisation forces × our moment arms vs its inverse dynamics
// (opensim_results.hpp), on results made for the planar arm with an independent oracle: τ = N F
// with N from central differences of the muscle lengths (not from the analytic moment arms the
// check uses). They pass with a figure near 0; one muscle's forces doubled fail the coordinates it
// crosses; missing files, columns and frames are errors naming the file. OpenSim's own arm26
// results: arm26_validation_test.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "capkit/capacity/errors.hpp"
#include "capkit/musculoskeletal/model_file.hpp"
#include "capkit/musculoskeletal/opensim_results.hpp"
#include "error_message.hpp"
#include "shared_data.hpp"

namespace capkit::musculoskeletal {
namespace {

struct Results {
  Evaluator evaluator{load_model(capkit::testing::source_dir() / "data/models/planar_arm.yaml")};
  Eigen::VectorXd time;
  Eigen::MatrixXd q;  // n × frames
  multibody::Storage forces, moments;
  // one folder per test: ctest runs the tests of this file in parallel processes
  std::filesystem::path dir = std::filesystem::temp_directory_path() /
                              ("capkit_opensim_results_test_" +
                               std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));

  Results() {
    const Eigen::Index frames = 12, n = evaluator.dof();
    const auto L = static_cast<Eigen::Index>(evaluator.muscle_names().size());
    time = Eigen::VectorXd::LinSpaced(frames, 0.0, 0.55);
    q.resize(n, frames);
    Eigen::MatrixXd F(frames, L), tau(frames, n);
    for (Eigen::Index k = 0; k < frames; ++k) {
      const double s = static_cast<double>(k) / static_cast<double>(frames - 1);
      q.col(k) << 0.2 + 1.2 * s, 0.4 + 1.5 * s * s;
      for (Eigen::Index m = 0; m < L; ++m) F(k, m) = 50.0 + 30.0 * static_cast<double>(m) + 100.0 * s;
      const double h = 1e-6;
      for (Eigen::Index i = 0; i < n; ++i) {
        Eigen::VectorXd qp = q.col(k), qm = q.col(k);
        qp(i) += h;
        qm(i) -= h;
        const Eigen::VectorXd arm = -(muscle_lengths(evaluator, qp) - muscle_lengths(evaluator, qm)) / (2 * h);
        tau(k, i) = arm.dot(F.row(k).transpose());
      }
    }
    forces = table("Static Optimization", evaluator.muscle_names(), "", F);
    moments = table("Inverse Dynamics", evaluator.coordinate_names(), "_moment", tau);
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }

  multibody::Storage table(const std::string& name, const std::vector<std::string>& labels, const std::string& suffix,
                           const Eigen::MatrixXd& data) const {
    multibody::Storage s;
    s.name = name;
    s.labels = {"time"};
    for (const std::string& l : labels) s.labels.push_back(l + suffix);
    s.time = time;
    s.data = data;
    return s;
  }

  // Writes both files under OpenSim's names and reads them back as the check's input.
  OpenSimResults written() const {
    multibody::write_storage(dir / "planar_arm_StaticOptimization_force.sto", forces);
    multibody::write_storage(dir / "planar_arm_InverseDynamics.sto", moments);
    return read_opensim_results(opensim_result_files(dir, "planar_arm"));
  }
};

TEST(OpenSimResults, ForcesTimesMomentArmsGiveTheMoments) {
  const Results r;
  const std::vector<ValidationCheck> checks = check_opensim_moments(r.evaluator, r.time, r.q, r.written());
  ASSERT_EQ(checks.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const ValidationCheck& c = checks[i];
    EXPECT_EQ(c.name, "OpenSim moments " + r.evaluator.coordinate_names()[i]);
    EXPECT_TRUE(c.passed) << c.detail;
    EXPECT_LT(c.figure, 1e-5);  // %: finite differences against the analytic moment arms
    EXPECT_EQ(c.threshold, 2.0);
    EXPECT_EQ(c.unit, "%");
    EXPECT_NE(c.detail.find("over 12 frames"), std::string::npos) << c.detail;
    EXPECT_NE(c.detail.find("RMS"), std::string::npos) << c.detail;
  }
}

TEST(OpenSimResults, OneMuscleTwiceAsStrongFailsTheCoordinatesItCrosses) {
  Results r;
  // The elbow flexor crosses the elbow only: the shoulder still agrees, the elbow does not.
  const Eigen::Index flexor = r.forces.column("elbow_flexor");
  ASSERT_GE(flexor, 0);
  r.forces.data.col(flexor) *= 2.0;
  const std::vector<ValidationCheck> checks = check_opensim_moments(r.evaluator, r.time, r.q, r.written());
  ASSERT_EQ(checks.size(), 2u);
  EXPECT_EQ(checks[0].name, "OpenSim moments shoulder_flexion");
  EXPECT_TRUE(checks[0].passed) << checks[0].detail;
  EXPECT_EQ(checks[1].name, "OpenSim moments elbow_flexion");
  EXPECT_FALSE(checks[1].passed);
  EXPECT_GT(checks[1].figure, 10.0) << checks[1].detail;
}

TEST(OpenSimResults, UnsolvedFramesAndUnknownColumnsAreLeftOutAndSaid) {
  Results r;
  r.forces.data.row(3).setConstant(std::numeric_limits<double>::quiet_NaN());  // OpenSim's nan row
  r.forces.labels.push_back("shoulder_flexion_reserve");
  r.forces.data.conservativeResize(Eigen::NoChange, r.forces.data.cols() + 1);
  r.forces.data.col(r.forces.data.cols() - 1).setZero();
  const std::vector<ValidationCheck> checks = check_opensim_moments(r.evaluator, r.time, r.q, r.written());
  EXPECT_TRUE(checks[0].passed && checks[1].passed) << checks[0].detail;
  EXPECT_NE(checks[0].detail.find("over 11 frames"), std::string::npos) << checks[0].detail;
  EXPECT_NE(checks[0].detail.find("1 frames left out"), std::string::npos) << checks[0].detail;
  EXPECT_NE(checks[0].detail.find("not used (reserve actuators?): shoulder_flexion_reserve"), std::string::npos)
      << checks[0].detail;
}

TEST(OpenSimResults, MissingFilesColumnsAndFramesAreErrorsNamingTheFile) {
  Results r;
  const std::filesystem::path empty = r.dir / "empty";
  std::filesystem::create_directories(empty);
  capkit::testing::expect_message<InvalidArgument>(
      [&] { (void)opensim_result_files(empty, "planar_arm"); },
      {(empty / "planar_arm_StaticOptimization_force.sto").string() + ": no such file (OpenSim's static-optimisation "
                                                                      "muscle forces"});
  (void)r.written();
  capkit::testing::expect_message<InvalidArgument>(
      [&] { (void)opensim_result_files(r.dir, "planar_arm", {"", "other_ID.sto"}); },
      {(r.dir / "other_ID.sto").string() + ": no such file (OpenSim's inverse-dynamics moments, given by name)"});

  OpenSimResults results = r.written();
  const std::string id_file = results.files.inverse_dynamics.string();
  const std::string so_file = results.files.static_optimization_forces.string();
  results.inverse_dynamics.labels[2] = "elbow_moment";
  capkit::testing::expect_message<InvalidArgument>(
      [&] { (void)check_opensim_moments(r.evaluator, r.time, r.q, results); },
      {id_file + ": no column 'elbow_flexion_moment' or 'elbow_flexion_force'"});
  results = r.written();
  results.static_optimization_forces.labels[1] = "flexor";
  capkit::testing::expect_message<InvalidArgument>(
      [&] { (void)check_opensim_moments(r.evaluator, r.time, r.q, results); },
      {so_file + ": no column 'shoulder_flexor'"});
  results = r.written();
  results.inverse_dynamics.time(4) += 0.02;  // half a frame off
  capkit::testing::expect_message<InvalidArgument>(
      [&] { (void)check_opensim_moments(r.evaluator, r.time, r.q, results); },
      {id_file + ": row 5 at time 0.22 s matches no frame of the motion (nearest: 0.2 s)"});
  capkit::testing::expect_message<InvalidArgument>(
      [&] { (void)check_opensim_moments(r.evaluator, r.time, r.q.topRows(1), r.written()); },
      {"check_opensim_moments: argument 'q'"});

  // A file that is not a Storage table: read_storage's error, naming the file.
  std::ofstream(r.dir / "planar_arm_InverseDynamics.sto") << "not a table\n";
  capkit::testing::expect_message<InvalidArgument>(
      [&] { (void)read_opensim_results(opensim_result_files(r.dir, "planar_arm")); },
      {(r.dir / "planar_arm_InverseDynamics.sto").string() + ":"});
}

TEST(OpenSimResults, SeriesDifference) {
  Eigen::VectorXd ours(4), theirs(4);
  ours << 1, 2, 3, 4;
  theirs << 1, 2, 5, -6;
  const SeriesDifference d = series_difference(ours, theirs);
  EXPECT_DOUBLE_EQ(d.max, 10.0);
  EXPECT_DOUBLE_EQ(d.peak, 6.0);
  EXPECT_DOUBLE_EQ(d.rms, std::sqrt((4.0 + 100.0) / 4.0));
  capkit::testing::expect_message<InvalidArgument>([&] { (void)series_difference(ours, theirs.head(3)); },
                                                   {"series_difference: argument 'theirs' has 3 values, expected 4"});
}

}  // namespace
}  // namespace capkit::musculoskeletal
