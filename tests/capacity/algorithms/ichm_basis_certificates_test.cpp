// The bases ICHM keeps, evaluated without a simplex (capacity/src/algorithms/ichm_basis_certificates.cpp):
// the y-form's bound of a basis, kept as linear maps of the direction (π = M u, d = D u) once per
// basis, is an upper bound on the support in every direction and the support itself in the
// direction the basis is optimal for — both against CLP on the original constraints (z, y); a
// basis adopted twice is one basis. On the reachable spaces of random 7-joint arms, whose LPs have
// torque rows, and on the bench cases' arms when ../shared is there.
#include <gtest/gtest.h>

#include <algorithm>

#include <Eigen/Core>
#include <cstdio>
#include <filesystem>
#include <random>
#include <vector>

#include "algorithms/ichm_steps.hpp"
#include "algorithms/ichm_test_util.hpp"
#include "capkit/capacity/metrics/reachable_space.hpp"
#include "shared_data.hpp"

namespace capkit::detail::ichm_steps {
namespace {

using capkit::testing::OriginalLp;
using capkit::testing::random_matrix;
using capkit::testing::random_reachable_problem;
using metrics::robot::ReachableSpaceProblem;

std::vector<IchmProblem> problems() {
  std::vector<IchmProblem> out;
  std::mt19937 rng(41);
  for (int k = 0; k < 6; ++k) out.push_back(metrics::robot::reachable_space_problem(random_reachable_problem(rng, 7)));
  for (int index = 0; index < 3; ++index) {  // the bench cases' arms, when ../shared is there
    char name[64];
    std::snprintf(name, sizeof name, "bench-cases/robot_reachable_space/%03d.json", index);
    const std::filesystem::path path = capkit::testing::shared_dir() / name;
    if (!std::filesystem::exists(path)) continue;
    const nlohmann::json c = capkit::testing::load_json(path);
    out.push_back(metrics::robot::reachable_space_problem(capkit::testing::reachable_problem_of_case(c)));
  }
  return out;
}

OutputVector unit_direction(std::mt19937& rng) {
  const Eigen::Vector3d v = random_matrix(3, 1, rng);
  return v.normalized();
}

TEST(IchmBasisCertificates, BoundOfABasisIsAnUpperBoundAndTightWhereItIsOptimal) {
  std::mt19937 rng(7);
  int with_rows = 0;
  for (const IchmProblem& p : problems()) {
    const Reduction r = reduce(p);
    ASSERT_FALSE(r.z_form);
    if (r.rows.rows() == 0) continue;  // a box: no basis, no bound
    ++with_rows;
    SupportSolver lp;
    lp.reset(r);
    OriginalLp clp(p);
    std::vector<int> bases;
    for (int k = 0; k < 12; ++k) {
      const OutputVector u = unit_direction(rng);
      Optimum o;
      lp.maximize(u, bases.empty() ? -1 : bases.back(), o);
      ASSERT_GE(o.basis, 0);
      bases.push_back(o.basis);
      const double h = clp.support(u);
      const double eps = 1e-9 * (1 + std::abs(h));
      // optimal for u: the bound is h_X(u), once computed and again from the kept factor
      const double first = lp.bound_from_basis(o.basis, u);
      EXPECT_NEAR(first, h, 1e-7 * (1 + std::abs(h))) << "direction " << k;
      EXPECT_EQ(lp.bound_from_basis(o.basis, u), first);
      // any other direction: an upper bound (weak duality), whichever basis gives it
      for (int b : bases) {
        const OutputVector v = unit_direction(rng);
        const double bound = lp.bound_from_basis(b, v);
        EXPECT_GE(bound, clp.support(v) - eps) << "basis " << b << ", direction " << k;
      }
    }
  }
  EXPECT_GT(with_rows, 0);
}

// An adopted basis (a warm start's, stored as statuses) is the basis found: the same statuses, its
// basic solution that optimum, and the same bound in every direction.
TEST(IchmBasisCertificates, AnAdoptedBasisIsTheBasisFound) {
  std::mt19937 rng(8);
  const IchmProblem p = metrics::robot::reachable_space_problem(random_reachable_problem(rng, 7));
  const Reduction r = reduce(p);
  ASSERT_GT(r.rows.rows(), 0);
  SupportSolver lp;
  lp.reset(r);
  std::vector<int> found;
  Optimum o;
  for (int k = 0; k < 40; ++k) {
    lp.maximize(unit_direction(rng), -1, o);
    found.push_back(o.basis);
  }
  const std::size_t size = lp.basis_size();
  std::vector<std::vector<VariableStatus>> statuses;
  for (int b : found) statuses.emplace_back(lp.statuses(b), lp.statuses(b) + size);
  for (std::size_t i = 0; i < statuses.size(); ++i) {
    const int adopted = lp.adopt(statuses[i].data());
    EXPECT_EQ(adopted, lp.basis_count() - 1);
    EXPECT_TRUE(std::equal(statuses[i].begin(), statuses[i].end(), lp.statuses(adopted)));
    Optimum from_basis;
    ASSERT_TRUE(lp.point_from_basis(adopted, from_basis));
    Optimum original;
    ASSERT_TRUE(lp.point_from_basis(found[i], original));
    EXPECT_LE((from_basis.x - original.x).cwiseAbs().maxCoeff(), 1e-12);
    // the direct bound of the adopted basis and the factored one of the LP's agree
    const OutputVector u = unit_direction(rng);
    const double direct = lp.bound_from_basis(adopted, u), factored = lp.bound_from_basis(found[i], u);
    EXPECT_NEAR(direct, factored, 1e-9 * (1 + std::abs(factored)));
  }
}

}  // namespace
}  // namespace capkit::detail::ichm_steps
