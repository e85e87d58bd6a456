#include "capkit/musculoskeletal/physical_checks.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "capkit/capacity/checks.hpp"
#include "capkit/musculoskeletal/moving_coordinates.hpp"

namespace capkit::musculoskeletal {
namespace {

using checks::formatted;

std::string metres(double v) { return formatted(v) + " m"; }

PhysicalCheck named(const char* name) {
  PhysicalCheck c;
  c.name = name;
  return c;
}

// The model with every muscle's wraps taken away: its lengths are the straight paths.
Model without_wraps(Model model) {
  for (Muscle& m : model.muscles) m.wraps.clear();
  return model;
}

// Per muscle, Σ_w 2π ρ_w over its wraps (the file comment), in m.
Eigen::VectorXd wrap_allowances(const Model& model) {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model.muscles.size()));
  for (std::size_t k = 0; k < model.muscles.size(); ++k)
    for (const PathWrap& w : model.muscles[k].wraps)
      for (const WrapObject& o : model.wrap_surfaces)
        if (o.name == w.surface) {
          const Eigen::Vector3d& r = o.surface.radii();
          double largest = 0;
          for (Eigen::Index i = 0; i < 3; ++i)
            if (std::isfinite(r(i))) largest = std::max(largest, r(i));
          out(static_cast<Eigen::Index>(k)) += 2.0 * M_PI * largest;
        }
  return out;
}

PhysicalCheck length_checks(const Model& model, const Eigen::VectorXd& l, const Eigen::VectorXd& s,
                            const Eigen::VectorXd& allowances, double tolerance, PhysicalCheck& beyond) {
  PhysicalCheck below = named(kWrappedLengthBelowStraightPath);
  below.threshold = beyond.threshold = tolerance;
  below.unit = beyond.unit = "m";
  below.figure = beyond.figure = -std::numeric_limits<double>::infinity();
  std::string worst_below, worst_beyond;
  for (std::size_t k = 0; k < model.muscles.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    const std::string& name = model.muscles[k].name;
    const double allowance = allowances(i);
    const double shortfall = s(i) - l(i), excess = l(i) - s(i) - allowance;
    if (shortfall > below.figure) below.figure = shortfall, worst_below = name;
    if (excess > beyond.figure) beyond.figure = excess, worst_beyond = name;
    if (shortfall > tolerance)
      below.violations.push_back({below.name, name, l(i), s(i), "m",
                                  "muscle '" + name + "': its wrapped length " + metres(l(i)) + " is " +
                                      metres(shortfall) + " shorter than its straight path " + metres(s(i)) +
                                      " (a wrap can only lengthen a path): the path is probably wrong"});
    if (excess > tolerance)
      beyond.violations.push_back({beyond.name, name, l(i), s(i) + allowance, "m",
                                   "muscle '" + name + "': its wrapped length " + metres(l(i)) + " is " +
                                       metres(excess) + " longer than its straight path " + metres(s(i)) +
                                       " plus what its wrap surfaces explain (" + metres(allowance) +
                                       "): the path is probably wrong"});
  }
  if (model.muscles.empty()) below.figure = beyond.figure = 0;
  below.detail = "the largest shortfall of a wrapped length below its straight path" +
                 (worst_below.empty() ? std::string() : " (muscle '" + worst_below + "')") +
                 "; at most the tolerance";
  beyond.detail = "the largest excess of a wrapped length over its straight path plus 2 pi x the largest radius of "
                  "each of its wrap surfaces" +
                  (worst_beyond.empty() ? std::string() : " (muscle '" + worst_beyond + "')") +
                  "; at most the tolerance (negative: the smallest margin)";
  return below;
}

PhysicalCheck passive_forces(const Model& model, const Eigen::VectorXd& l, double limit,
                             std::vector<bool>& non_physical) {
  PhysicalCheck c = named(kPassiveForceAbove10F0);
  c.threshold = limit;
  c.unit = "F0";
  c.figure = 0;
  std::string worst;
  non_physical.assign(model.muscles.size(), false);
  for (std::size_t k = 0; k < model.muscles.size(); ++k) {
    const Muscle& m = model.muscles[k];
    const FiberState fiber = fiber_state(m.parameters, l(static_cast<Eigen::Index>(k)));
    const double f = fiber.slack ? 0.0 : passive_force_length(m.parameters.curves, fiber.normalized_fiber_length);
    if (f > c.figure) c.figure = f, worst = m.name;
    if (!(f > limit)) continue;
    non_physical[k] = true;
    const double F0 = m.parameters.max_isometric_force;
    c.violations.push_back({c.name, m.name, F0 * f, limit * F0, "N",
                            "muscle '" + m.name + "': its passive force " + formatted(F0 * f) + " N is above " +
                                formatted(limit) + " F0 = " + formatted(limit * F0) +
                                " N (normalised fibre length " + formatted(fiber.normalized_fiber_length) +
                                "): the path is probably wrong"});
  }
  c.detail = "the largest passive fibre force f_PE(l~) in units of the muscle's F0" +
             (worst.empty() ? std::string() : " (muscle '" + worst + "')") + "; at most the threshold";
  return c;
}

// The largest |component| of `direction`: its coordinate's index.
Eigen::Index dominant(const Eigen::VectorXd& direction) {
  Eigen::Index j = 0;
  direction.cwiseAbs().maxCoeff(&j);
  return j;
}

PhysicalCheck mass_matrix(const Evaluator& evaluator, const Evaluation& ev, const PhysicalCheckOptions& o) {
  PhysicalCheck c = named(kIllConditionedMassMatrix);
  c.threshold = o.max_mass_matrix_condition;
  if (ev.M.size() == 0) {
    c.detail = "not computed: the evaluation has no mass matrix";
    return c;
  }
  const std::vector<std::string>& names = evaluator.coordinate_names();
  const Eigen::Index n = ev.M.rows();
  // The coordinates that move something (a model without muscles: all of them).
  const MovingCoordinates m = ev.N.cols() > 0 ? moving_coordinates(ev, Eigen::Matrix3d::Identity(), SetsOf::acceleration)
                                               : MovingCoordinates{Eigen::MatrixXd(n, 0), Eigen::MatrixXd::Identity(n, n),
                                                                   false, ev.J, ev.N, ev.M, ev.gravity};
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (m.M + m.M.transpose()));
  const Eigen::VectorXd& lambda = eig.eigenvalues();
  const double smallest = lambda(0), largest = lambda(lambda.size() - 1);
  c.figure = smallest > 0 ? largest / smallest : std::numeric_limits<double>::infinity();
  const std::string& soft = names[static_cast<std::size_t>(dominant(m.lift(eig.eigenvectors().col(0))))];
  c.detail = "the condition number of M (in the coordinates that move something), at most the threshold, "
             "and every diagonal entry of M^-1 at most " + formatted(o.max_inverse_inertia) +
             "; the smallest eigenvalue " + formatted(smallest) + " is mostly along coordinate '" + soft + "'";
  if (c.figure > c.threshold)
    c.violations.push_back({c.name, soft, c.figure, c.threshold, "",
                            "coordinate '" + soft + "': the mass matrix has the condition number " + formatted(c.figure) +
                                " (above " + formatted(c.threshold) + "; its smallest eigenvalue " + formatted(smallest) +
                                " is mostly along '" + soft +
                                "'): the acceleration sets' scale comes from an ill-conditioned mass matrix"});
  if (!(smallest > 0)) return c;
  const Eigen::VectorXd inverse = (m.basis * eig.eigenvectors() * lambda.cwiseInverse().asDiagonal() *
                                   eig.eigenvectors().transpose() * m.basis.transpose())
                                      .diagonal();
  for (Eigen::Index j = 0; j < inverse.size(); ++j)
    if (inverse(j) > o.max_inverse_inertia) {
      const std::string& name = names[static_cast<std::size_t>(j)];
      c.violations.push_back({c.name, name, inverse(j), o.max_inverse_inertia, "",
                              "coordinate '" + name + "': its diagonal entry of M^-1 is " + formatted(inverse(j)) +
                                  " (above " + formatted(o.max_inverse_inertia) + "; an inertia of " +
                                  formatted(1 / inverse(j)) +
                                  " about it): the acceleration sets' scale comes from an ill-conditioned mass matrix"});
    }
  return c;
}

}  // namespace

bool PhysicalChecks::passed() const {
  return std::all_of(checks.begin(), checks.end(), [](const PhysicalCheck& c) { return c.passed(); });
}

std::vector<PhysicalViolation> PhysicalChecks::violations() const {
  std::vector<PhysicalViolation> out;
  for (const PhysicalCheck& c : checks) out.insert(out.end(), c.violations.begin(), c.violations.end());
  return out;
}

const PhysicalCheck& PhysicalChecks::check(const std::string& name) const {
  for (const PhysicalCheck& c : checks)
    if (c.name == name) return c;
  checks::fail("PhysicalChecks::check", "name", "is '" + name + "', not one of the four physical checks");
}

PhysicalChecker::PhysicalChecker(const Evaluator& evaluator, PhysicalCheckOptions options)
    : evaluator_(evaluator),
      straight_(without_wraps(evaluator.model())),
      allowances_(wrap_allowances(evaluator.model())),
      options_(options) {
  const std::string where = "PhysicalChecker";
  checks::non_negative(where, "options.length_tolerance", options_.length_tolerance);
  checks::non_negative(where, "options.max_passive_force", options_.max_passive_force, true);
  checks::non_negative(where, "options.max_inverse_inertia", options_.max_inverse_inertia, true);
  if (!(options_.max_mass_matrix_condition > 1) || !std::isfinite(options_.max_mass_matrix_condition))
    checks::fail(where, "options.max_mass_matrix_condition",
                 "is " + formatted(options_.max_mass_matrix_condition) + ", expected a finite number > 1");
}

PhysicalChecks PhysicalChecker::check(const Evaluation& evaluation) const {
  const std::string where = "PhysicalChecker::check";
  evaluator_.check_posture(where, evaluation.q);
  const Model& model = evaluator_.model();
  checks::size(where, "evaluation.l", evaluation.l, static_cast<Eigen::Index>(model.muscles.size()));
  const Eigen::VectorXd straight = muscle_lengths(straight_, evaluation.q);
  PhysicalChecks out;
  PhysicalCheck beyond = named(kWrappedLengthBeyondWrapSurfaces);
  out.checks.push_back(length_checks(model, evaluation.l, straight, allowances_, options_.length_tolerance, beyond));
  out.checks.push_back(std::move(beyond));
  out.checks.push_back(passive_forces(model, evaluation.l, options_.max_passive_force, out.non_physical_force));
  out.checks.push_back(mass_matrix(evaluator_, evaluation, options_));
  return out;
}

}  // namespace capkit::musculoskeletal
