// The ICHM case metrics against a second algorithm: with J = I the human force polytope
// {f | f = N F − τ_bias, F in box} is the zonotope of N shifted by −τ_bias, which the `hpsm` metric
// computes exactly; ICHM at tolerance 0 must give the same set.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "capkit/capacity/geometry/hausdorff_distance.hpp"
#include "cli/cases/case_file.hpp"
#include "cli/cases/case_metrics.hpp"

namespace capkit::cli {
namespace {

nlohmann::json rows(const Eigen::MatrixXd& m) {
  nlohmann::json r = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    r.push_back(row);
  }
  return r;
}
nlohmann::json list(const Eigen::VectorXd& v) {
  return nlohmann::json(std::vector<double>(v.data(), v.data() + v.size()));
}

TEST(CaseMetricsIchm, HumanForcePolytopeEqualsTheZonotopeWhenJIsTheIdentity) {
  std::srand(7);
  const Eigen::MatrixXd N = Eigen::MatrixXd::Random(3, 6);
  const Eigen::VectorXd F_min = Eigen::VectorXd::Zero(6), F_max = Eigen::VectorXd::Constant(6, 2.0);
  const Eigen::VectorXd tau_bias = Eigen::Vector3d(0.1, -0.2, 0.05);
  nlohmann::json force = {{"format", "capkit-case/1"}, {"case", "t"}, {"index", 0},
                          {"metric", "human.force_polytope"}, {"options", {{"tolerance", 0}}},
                          {"inputs", {{"J", rows(Eigen::Matrix3d::Identity())}, {"N", rows(N)},
                                      {"F_min", list(F_min)}, {"F_max", list(F_max)},
                                      {"tau_bias", list(tau_bias)}}}};
  nlohmann::json zonotope = {{"format", "capkit-case/1"}, {"case", "z"}, {"index", 0},
                             {"metric", "hpsm"}, {"options", nlohmann::json::object()},
                             {"inputs", {{"B", rows(N)}, {"y_min", list(F_min)},
                                         {"y_max", list(F_max)}}}};
  const CaseResult ichm = solve_case(CaseFile::from_json(force, "force.json"));
  const CaseResult exact = solve_case(CaseFile::from_json(zonotope, "zonotope.json"));
  ASSERT_TRUE(ichm.polytope && exact.polytope);
  EXPECT_EQ(ichm.report["algorithm"], "ichm");
  EXPECT_TRUE(ichm.report["converged"].get<bool>());
  Eigen::MatrixXd shifted = exact.polytope->vertices();
  shifted.colwise() -= tau_bias;
  const Polytope expected = Polytope::from_vertices(shifted);
  EXPECT_LT(hausdorff_distance(*ichm.polytope, expected), 1e-8);
  EXPECT_EQ(ichm.polytope->num_vertices(), expected.num_vertices());
}

TEST(CaseMetricsIchm, TheGenericIchmCaseRespectsItsTolerance) {
  std::srand(11);
  const Eigen::MatrixXd B = Eigen::MatrixXd::Random(3, 8);
  nlohmann::json c = {{"format", "capkit-case/1"}, {"case", "g"}, {"index", 0}, {"metric", "ichm"},
                      {"options", {{"tolerance", 0.05}}},
                      {"inputs", {{"A", rows(Eigen::Matrix3d::Identity())}, {"B", rows(B)},
                                  {"y_min", list(-Eigen::VectorXd::Ones(8))},
                                  {"y_max", list(Eigen::VectorXd::Ones(8))}}}};
  const CaseResult r = solve_case(CaseFile::from_json(c, "generic.json"));
  ASSERT_TRUE(r.polytope);
  // Oracle: the support of the zonotope {B y | |y| <= 1} along each facet normal is ‖Bᵀ n‖₁.
  const Polytope& p = *r.polytope;
  for (Eigen::Index k = 0; k < p.H().rows(); ++k) {
    const double true_support = (B.transpose() * p.H().row(k).transpose()).lpNorm<1>();
    EXPECT_LE(true_support - p.d()(k), 0.05 + 1e-9);
    EXPECT_GE(true_support - p.d()(k), -1e-9);  // inner approximation
  }
  EXPECT_LE(r.report["tolerance_reached"].get<double>(), 0.05);
}

}  // namespace
}  // namespace capkit::cli
