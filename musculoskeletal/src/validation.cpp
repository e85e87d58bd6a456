#include "capkit/musculoskeletal/validation.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <exception>

#include "capkit/capacity/algorithms/hpsm.hpp"
#include "capkit/capacity/checks.hpp"
#include "capkit/capacity/geometry/hausdorff_distance.hpp"
#include "capkit/capacity/metrics/human_metrics.hpp"
#include "capkit/capacity/metrics/human_metrics_ichm.hpp"
#include "capkit/multibody/kinematics.hpp"
#include "inertia_null_space.hpp"

namespace capkit::musculoskeletal {
namespace {

using checks::formatted;

// Central differences of f at q: column i is (f(q + h eᵢ) − f(q − h eᵢ)) / 2h.
template <class F>
Eigen::MatrixXd central_difference(F f, const Eigen::VectorXd& q, double h) {
  Eigen::MatrixXd D;
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    Eigen::VectorXd a = q, b = q;
    a(i) += h;
    b(i) -= h;
    const Eigen::VectorXd column = (f(a) - f(b)) / (2 * h);
    if (i == 0) D.resize(column.size(), q.size());
    D.col(i) = column;
  }
  return D;
}

ValidationCheck failed_to_compute(const std::string& name, const std::string& posture, const std::string& why) {
  ValidationCheck c{name, posture, false};
  c.detail = "could not be computed: " + why;
  return c;
}

ValidationCheck posture_in_range(const Evaluator& evaluator, const std::string& posture,
                                 const Eigen::Ref<const Eigen::VectorXd>& q) {
  ValidationCheck c{"posture in range", posture};
  const Eigen::VectorXd lo = evaluator.q_min(), hi = evaluator.q_max();
  const Eigen::VectorXd outside = (lo - q).cwiseMax(q - hi).cwiseMax(0.0);
  Eigen::Index worst = 0;
  c.figure = outside.size() ? outside.maxCoeff(&worst) : 0.0;
  c.threshold = 0.0;
  c.unit = "rad or m";
  c.passed = c.figure <= 0.0;
  c.detail = c.passed ? "every coordinate inside its range"
                      : "coordinate '" + evaluator.coordinate_names()[static_cast<std::size_t>(worst)] + "' = " +
                            formatted(q(worst)) + " is outside [" + formatted(lo(worst)) + ", " + formatted(hi(worst)) + "]";
  return c;
}

// ICHM (tolerance `relative` × the exact set's extent) against the exact polytope.
ValidationCheck agreement(const std::string& name, const std::string& posture, const Polytope& exact,
                          const IchmProblem& problem, double relative, const std::string& unit) {
  ValidationCheck c{name, posture};
  IchmOptions options;
  options.tolerance = relative * extent(exact);
  const IchmResult ichm_result = ichm(problem, options);
  c.figure = hausdorff_distance(ichm_result.polytope, exact);
  c.threshold = 2 * options.tolerance;
  c.unit = unit;
  c.passed = c.figure <= c.threshold;
  c.detail = "Hausdorff distance between ICHM (tolerance " + formatted(options.tolerance) + " " + unit + ", " +
             std::to_string(ichm_result.polytope.num_vertices()) + " vertices) and the exact set by HPSM (" +
             std::to_string(exact.num_vertices()) + " vertices), at most twice ICHM's tolerance";
  return c;
}

std::vector<ValidationCheck> cross_algorithm(const Evaluation& ev, const TaskSpace& task, const std::string& posture,
                                             const ValidationOptions& options) {
  std::vector<ValidationCheck> out;
  const char* acceleration = "acceleration polytope ICHM vs HPSM";
  try {
    const MovingCoordinates m = moving_coordinates(ev, task.basis, SetsOf::acceleration);
    const Polytope exact = metrics::human::acceleration_polytope(m.J, m.N, m.M, ev.F_min, ev.F_max).polytope;
    out.push_back(agreement(acceleration, posture, exact,
                            acceleration_polytope_problem(ev, task, false),
                            options.cross_algorithm_tolerance, "m/s^2"));
  } catch (const std::exception& e) {
    out.push_back(failed_to_compute(acceleration, posture, e.what()));
  }
  if (ev.N.rows() <= 3) {
    const char* torque = "joint torque polytope ICHM vs HPSM";
    try {
      const Polytope exact = metrics::human::joint_torques_polytope(ev.N, ev.F_min, ev.F_max).polytope;
      IchmProblem problem;
      problem.A = Eigen::MatrixXd::Identity(ev.N.rows(), ev.N.rows());
      problem.B = ev.N;
      problem.y_min = ev.F_min;
      problem.y_max = ev.F_max;
      out.push_back(agreement(torque, posture, exact, problem, options.cross_algorithm_tolerance, "N m"));
    } catch (const std::exception& e) {
      out.push_back(failed_to_compute(torque, posture, e.what()));
    }
  }
  return out;
}

// The moment arms N (n × L) at the samples of the sweep: coordinate i over its range, the others at
// their default; calls visit(i, N) for each sample.
template <class Visit>
void sweep_coordinates(const Evaluator& evaluator, int samples, Visit visit) {
  const multibody::Model& model = evaluator.model();
  if (model.bodies.empty()) return;
  EvaluationOptions options;
  options.mass_matrix = false;
  Workspace workspace(evaluator);
  const Eigen::VectorXd q0 = evaluator.default_posture(), lo = evaluator.q_min(), hi = evaluator.q_max();
  for (Eigen::Index i = 0; i < q0.size(); ++i)
    for (int s = 0; s < samples; ++s) {
      Eigen::VectorXd q = q0;
      q(i) = samples > 1 ? lo(i) + (hi(i) - lo(i)) * s / (samples - 1) : q0(i);
      visit(i, evaluate(evaluator, workspace, q, {model.bodies.front().name}, options).N);
    }
}

ValidationCheck coordinate_ranges(const Evaluator& evaluator) {
  ValidationCheck c{"coordinate ranges", ""};
  const std::vector<std::string>& names = evaluator.coordinate_names();
  const Eigen::VectorXd lo = evaluator.q_min(), hi = evaluator.q_max(), q0 = evaluator.default_posture();
  std::vector<std::string> bad;
  for (Eigen::Index i = 0; i < lo.size(); ++i) {
    const multibody::Coordinate* coordinate = nullptr;
    for (const multibody::Coordinate& k : evaluator.model().coordinates)
      if (k.name == names[static_cast<std::size_t>(i)]) coordinate = &k;
    const bool rotational = coordinate && coordinate->type == multibody::CoordinateType::rotational;
    if (!(lo(i) < hi(i))) bad.push_back(names[static_cast<std::size_t>(i)] + ": empty range [" + formatted(lo(i)) + ", " + formatted(hi(i)) + "]");
    else if (rotational && (lo(i) < -2 * M_PI || hi(i) > 2 * M_PI))
      bad.push_back(names[static_cast<std::size_t>(i)] + ": range [" + formatted(lo(i)) + ", " + formatted(hi(i)) + "] rad beyond ±2π");
    else if (q0(i) < lo(i) || q0(i) > hi(i))
      bad.push_back(names[static_cast<std::size_t>(i)] + ": default " + formatted(q0(i)) + " outside its range");
  }
  c.figure = static_cast<double>(bad.size());
  c.threshold = 0;
  c.passed = bad.empty();
  c.detail = bad.empty() ? std::to_string(lo.size()) + " independent coordinates, each with min < max and its default inside"
                         : "coordinates with a bad range: ";
  for (std::size_t k = 0; k < bad.size(); ++k) c.detail += (k ? "; " : "") + bad[k];
  return c;
}

}  // namespace

bool ModelValidation::passed() const {
  return std::all_of(checks.begin(), checks.end(), [](const ValidationCheck& c) { return c.passed || c.reported_only; });
}

ValidationCheck check_moment_arms(const Evaluator& evaluator, const Evaluation& ev, const ValidationOptions& options) {
  // Central differences, and where a muscle's length switches within a step of q (a conditional
  // point at its range end, a wrap changing segment or side: N is one-sided there, evaluator.hpp)
  // the one-sided difference that agrees: l at q, q ± h for each coordinate.
  const double h = options.finite_difference_step;
  const auto lengths = [&](const Eigen::VectorXd& x) { return muscle_lengths(evaluator, x, options.capacity.evaluation.wrapping); };
  ValidationCheck c{"moment arms", ""};
  const Eigen::VectorXd l0 = lengths(ev.q);
  if (ev.N.rows() != ev.q.size() || ev.N.cols() != l0.size())
    return failed_to_compute(c.name, "", "the evaluation has no moment arms N");
  Eigen::MatrixXd N_fd(ev.N.rows(), ev.N.cols()), error(ev.N.rows(), ev.N.cols());
  int one_sided = 0;
  for (Eigen::Index i = 0; i < ev.q.size(); ++i) {
    Eigen::VectorXd a = ev.q, b = ev.q;
    a(i) += h;
    b(i) -= h;
    const Eigen::VectorXd la = lengths(a), lb = lengths(b);
    for (Eigen::Index k = 0; k < l0.size(); ++k) {
      const double central = -(la(k) - lb(k)) / (2 * h), forward = -(la(k) - l0(k)) / h, backward = -(l0(k) - lb(k)) / h;
      N_fd(i, k) = central;
      error(i, k) = std::abs(ev.N(i, k) - central);
      if (std::abs(forward - backward) > 1e3 * options.moment_arm_tolerance) {  // a switch within h
        const double side = std::min(std::abs(ev.N(i, k) - forward), std::abs(ev.N(i, k) - backward));
        if (side < error(i, k)) {
          error(i, k) = side;
          N_fd(i, k) = std::abs(ev.N(i, k) - forward) < std::abs(ev.N(i, k) - backward) ? forward : backward;
          ++one_sided;
        }
      }
    }
  }
  Eigen::Index coordinate = 0, muscle = 0;
  c.figure = error.size() ? error.maxCoeff(&coordinate, &muscle) : 0.0;
  c.threshold = options.moment_arm_tolerance;
  c.unit = "m";
  c.passed = c.figure <= c.threshold;
  c.detail = "N = -dl/dq^T against central differences of the muscle lengths (step " + formatted(h) + ")";
  if (one_sided > 0)
    c.detail += ", one-sided for " + std::to_string(one_sided) +
                " moment arms whose muscle length switches within a step (N is one-sided there)";
  if (N_fd.size())
    c.detail += "; largest difference: muscle '" + evaluator.muscle_names()[static_cast<std::size_t>(muscle)] +
                "' about coordinate '" + evaluator.coordinate_names()[static_cast<std::size_t>(coordinate)] + "', N = " +
                formatted(ev.N(coordinate, muscle)) + " m, finite differences " + formatted(N_fd(coordinate, muscle)) + " m";
  return c;
}

ValidationCheck check_gravity_torques(const Evaluator& evaluator, const Evaluation& ev, const ValidationOptions& options) {
  const Eigen::VectorXd D = central_difference(
      [&](const Eigen::VectorXd& x) { return Eigen::VectorXd::Constant(1, multibody::potential_energy(evaluator, x)); },
      ev.q, options.finite_difference_step).transpose();
  double mass = 0;
  for (const multibody::Body& b : evaluator.model().bodies) mass += b.mass;
  const double scale = std::max(ev.gravity.norm(), mass * evaluator.model().gravity.norm() * 1.0);
  ValidationCheck c{"gravity torques", ""};
  c.figure = scale > 0 ? (ev.gravity - D).norm() / scale : 0.0;
  c.threshold = options.gravity_tolerance;
  c.passed = c.figure <= c.threshold;
  c.detail = "g(q) against central differences of the potential energy V (g = dV/dq, the torque that holds the "
             "posture): |g - dV/dq| = " + formatted((ev.gravity - D).norm()) + " N m, relative to " + formatted(scale) + " N m";
  return c;
}

ValidationCheck check_mass_matrix(const Evaluator& evaluator, const Evaluation& ev) {
  ValidationCheck c{"mass matrix", ""};
  const detail::InertiaNullSpace space(ev.M);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>& eig = space.eig;
  const Eigen::VectorXd& lambda = eig.eigenvalues();
  const double largest = space.largest;
  c.figure = largest > 0 ? lambda.minCoeff() / largest : 0.0;
  c.threshold = 1e-12;
  try {
    (void)checks::inertia("mass matrix", "M", ev.M, ev.M.rows());
    c.detail = "M symmetric positive definite (Cholesky); eigenvalues from " + formatted(lambda.minCoeff()) + " to " +
               formatted(largest) + " kg m^2 (figure: their ratio, above the threshold)";
    return c;
  } catch (const std::exception& e) {
    c.passed = false;
    c.detail = e.what();
  }
  const Eigen::Index n = ev.M.rows(), null = space.null;
  if (null == 0 || null == n || (ev.M - ev.M.transpose()).cwiseAbs().maxCoeff() > 1e-9 * ev.M.cwiseAbs().maxCoeff())
    return c;  // not symmetric, zero, or singular beyond its null space: as checks::inertia says
  // M's null directions: a coordinate singularity if they move no body, else bodies without inertia.
  const Eigen::MatrixXd V0 = eig.eigenvectors().leftCols(null);
  multibody::Workspace workspace(evaluator);
  const multibody::Kinematics& k = multibody::kinematics(evaluator, workspace, ev.q);
  double scale = 0, moved = 0;
  int mover = 0;
  for (int b = 1; b < k.bodies(); ++b) {
    scale = std::max(scale, k.jacobian(b).norm());
    const double motion = (k.jacobian(b) * V0).norm();
    if (motion > moved) moved = motion, mover = b;
  }
  std::string directions;
  for (Eigen::Index j = 0; j < null; ++j) {
    directions += j ? "; (" : "(";
    bool first = true;
    for (Eigen::Index i = 0; i < n; ++i)
      if (std::abs(V0(i, j)) > 1e-6) {
        directions += (first ? "" : ", ") + evaluator.coordinate_names()[static_cast<std::size_t>(i)] + " " + formatted(V0(i, j));
        first = false;
      }
    directions += ")";
  }
  if (moved > 1e-9 * scale) {
    c.detail += "; M is singular along " + directions + ", which moves body '" +
                evaluator.model().bodies[static_cast<std::size_t>(mover - 1)].name +
                "': a body that moves without inertia (a broken model)";
    return c;
  }
  c.passed = true;
  c.reported_only = true;
  c.figure = lambda(null) / largest;
  c.detail = "a coordinate singularity: M is singular along " + std::to_string(null) + " direction(s) of q that move no "
             "body, " + directions + " (e.g. two coordinates rotating about one axis at this posture); the sets are "
             "computed in the other directions (moving_coordinates.hpp), where M is positive definite: eigenvalues "
             "from " + formatted(lambda(null)) + " to " + formatted(largest) + " kg m^2 (figure: their ratio)";
  return c;
}

std::vector<ValidationCheck> check_physical(const PhysicalChecks& physical, const std::string& posture) {
  std::vector<ValidationCheck> out;
  for (const PhysicalCheck& c : physical.checks) {
    ValidationCheck v{c.name, posture, c.passed()};
    v.figure = c.figure;
    v.threshold = c.threshold;
    v.unit = c.unit;
    v.detail = c.detail;
    for (const PhysicalViolation& violation : c.violations) v.detail += "; " + violation.message;
    out.push_back(std::move(v));
  }
  return out;
}

ValidationCheck check_polytope_support(const std::string& set, const IchmProblem& constraints, const Polytope& polytope,
                                       double tolerance, const std::string& unit, const ValidationOptions& options) {
  const SupportCheckReport r = check_support(constraints, polytope, options.support);
  const double eps = 1e-6 * extent(polytope);
  ValidationCheck c{set + " support", ""};
  c.figure = r.max_facet_gap;
  c.threshold = tolerance;
  c.unit = unit;
  c.passed = r.ipopt_failures == 0 && r.max_facet_gap <= tolerance + eps && r.max_outer_violation <= eps;
  c.detail = "Ipopt on the original constraints in " + std::to_string(r.directions) + " directions (" +
             std::to_string(options.support.random_directions) + " random, seed " + std::to_string(options.support.seed) +
             ", and facet normals): largest facet gap " + formatted(r.max_facet_gap) + " " + unit + " (ICHM tolerance " +
             formatted(tolerance) + "), largest gap in any direction " + formatted(r.max_inner_gap) + ", polytope outside the set by " +
             formatted(r.max_outer_violation) + " " + unit + " (at most " + formatted(eps) + ")";
  if (r.ipopt_failures) c.detail += "; Ipopt failed in " + std::to_string(r.ipopt_failures) + " directions";
  return c;
}

namespace {

// validate_posture with its physical checker (built once per model: it holds the model without wraps).
std::vector<ValidationCheck> posture_checks(const Evaluator& evaluator, const PhysicalChecker& physical,
                                            const std::string& posture, const Eigen::Ref<const Eigen::VectorXd>& q,
                                            const multibody::EndEffector& end_effector,
                                            const ValidationOptions& options) {
  evaluator.check_posture("validate_posture", q);
  const HumanCapacity h = human_capacity(evaluator, q, end_effector, options.capacity);
  const Evaluation& ev = h.evaluation;
  std::vector<ValidationCheck> out{posture_in_range(evaluator, posture, q), check_mass_matrix(evaluator, ev),
                                   check_gravity_torques(evaluator, ev, options), check_moment_arms(evaluator, ev, options)};
  for (ValidationCheck& c : check_physical(physical.check(ev), posture))
    out.push_back(std::move(c));
  const HumanCapacityOptions& o = options.capacity;
  const auto support = [&](const char* name, const auto& set, const auto& problem, double tolerance, const char* unit) {
    if (set) {
      try {
        out.push_back(check_polytope_support(name, problem(), set->polytope, tolerance, unit, options));
      } catch (const std::exception& e) {
        out.push_back(failed_to_compute(std::string(name) + " support", posture, e.what()));
      }
    } else if (const auto failure = h.failures.find(name); failure != h.failures.end()) {
      out.push_back(failed_to_compute(std::string(name) + " support", posture, failure->second));
    }
  };
  if (o.compute.force_polytope)
    support("force_polytope", h.force_polytope, [&] { return force_polytope_problem(ev, h.task, o.gravity_bias); },
            o.force.tolerance, "N");
  if (o.compute.velocity_polytope)
    support("velocity_polytope", h.velocity_polytope, [&] { return velocity_polytope_problem(ev, h.task); },
            o.velocity.tolerance, "m/s");
  if (o.compute.acceleration_polytope)
    support("acceleration_polytope", h.acceleration_polytope,
            [&] { return acceleration_polytope_problem(ev, h.task, o.gravity_bias); }, o.acceleration.tolerance, "m/s^2");
  for (ValidationCheck& c : cross_algorithm(ev, h.task, posture, options)) out.push_back(std::move(c));
  for (ValidationCheck& c : out) c.posture = posture;
  return out;
}

}  // namespace

std::vector<ValidationCheck> validate_posture(const Evaluator& evaluator, const std::string& posture,
                                              const Eigen::Ref<const Eigen::VectorXd>& q,
                                              const multibody::EndEffector& end_effector, const ValidationOptions& options) {
  return posture_checks(evaluator, PhysicalChecker(evaluator, options.physical), posture, q, end_effector, options);
}

std::vector<ValidationCheck> validate_model(const Evaluator& evaluator, const ValidationOptions& options) {
  const Eigen::Index n = evaluator.dof();
  const std::vector<std::string> muscles = evaluator.muscle_names();
  const auto L = static_cast<Eigen::Index>(muscles.size());
  Eigen::MatrixXd largest = Eigen::MatrixXd::Zero(n, L), smallest = Eigen::MatrixXd::Zero(n, L);
  Eigen::VectorXd crossing = Eigen::VectorXd::Zero(L);
  sweep_coordinates(evaluator, options.samples, [&](Eigen::Index i, const Eigen::MatrixXd& N) {
    crossing = crossing.cwiseMax(N.cwiseAbs().colwise().maxCoeff().transpose());
    largest.row(i) = largest.row(i).cwiseMax(N.row(i));
    smallest.row(i) = smallest.row(i).cwiseMin(N.row(i));
  });
  ValidationCheck cross{"muscles cross coordinates", ""};
  std::vector<std::string> idle;
  for (Eigen::Index k = 0; k < L; ++k)
    if (crossing(k) <= 1e-6) idle.push_back(muscles[static_cast<std::size_t>(k)]);
  cross.figure = static_cast<double>(idle.size());
  cross.threshold = 0;
  cross.passed = idle.empty();
  cross.detail = "moment arms over " + std::to_string(options.samples) + " samples of each coordinate's range; ";
  if (idle.empty()) cross.detail += "every muscle moves some coordinate (|N| > 1e-6 m)";
  else cross.detail += "muscles that cross no coordinate (|N| <= 1e-6 m everywhere):";
  for (std::size_t k = 0; k < idle.size(); ++k) cross.detail += (k ? ", " : " ") + idle[k];

  ValidationCheck signs{"moment arm signs", ""};
  signs.reported_only = true;
  std::vector<std::string> flips;
  for (Eigen::Index k = 0; k < L; ++k)
    for (Eigen::Index i = 0; i < n; ++i)
      if (largest(i, k) > 1e-4 && smallest(i, k) < -1e-4)
        flips.push_back(muscles[static_cast<std::size_t>(k)] + " about " + evaluator.coordinate_names()[static_cast<std::size_t>(i)]);
  signs.figure = static_cast<double>(flips.size());
  signs.detail = "(muscle, coordinate) pairs whose moment arm changes sign (beyond ±0.1 mm) inside the range "
                 "(reported, not failed): " + (flips.empty() ? std::string("none") : std::to_string(flips.size()));
  for (std::size_t k = 0; k < flips.size() && k < 12; ++k) signs.detail += (k ? ", " : ": ") + flips[k];
  if (flips.size() > 12) signs.detail += ", ...";
  return {coordinate_ranges(evaluator), cross, signs};
}

ModelValidation validate(const Evaluator& evaluator, const std::vector<std::pair<std::string, Eigen::VectorXd>>& postures,
                         const multibody::EndEffector& end_effector, const ValidationOptions& options) {
  ModelValidation v{validate_model(evaluator, options)};
  const PhysicalChecker physical(evaluator, options.physical);
  for (const auto& [name, q] : postures)
    for (ValidationCheck& c : posture_checks(evaluator, physical, name, q, end_effector, options))
      v.checks.push_back(std::move(c));
  return v;
}

}  // namespace capkit::musculoskeletal
