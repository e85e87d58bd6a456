// RobotCapacityTracker (capacity_tracker.hpp) along a smooth Panda trajectory: each frame against a
// cold robot_capacity() at the same posture (the exact sets vertex for vertex, the reachable space
// within the tolerance and certified by CLP on the frame's own constraints), the fallback on a
// jump, another end effector, reset, bad input, threads, and what an update allocates.
#include "capkit/robots/capacity_tracker.hpp"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <atomic>
#include <cstdlib>
#include <limits>
#include <iomanip>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "../capacity/algorithms/ichm_test_util.hpp"
#include "capkit/capacity/errors.hpp"
#include "capkit/capacity/geometry/hausdorff_distance.hpp"
#include "capkit/robots/urdf.hpp"
#include "error_message.hpp"
#include "shared_data.hpp"
#include "smooth_joint_path.hpp"

// Every heap allocation of this test binary, counted while `counting` is set. Eigen allocates with
// std::malloc (glibc's malloc is 16-byte aligned) and libstdc++'s operator new calls malloc, so
// malloc, calloc and realloc are interposed here and forwarded to glibc's own allocator (free stays
// glibc's). Not under AddressSanitizer, whose allocator must see every allocation: the counting
// test then skips.
#if defined(__SANITIZE_ADDRESS__)
#define CAPKIT_COUNT_ALLOCATIONS 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CAPKIT_COUNT_ALLOCATIONS 0
#endif
#endif
#ifndef CAPKIT_COUNT_ALLOCATIONS
#define CAPKIT_COUNT_ALLOCATIONS 1
#endif
namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
}  // namespace
#if CAPKIT_COUNT_ALLOCATIONS
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);
void* malloc(std::size_t size) {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(count, size);
}
void* realloc(void* pointer, std::size_t size) {
  if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(pointer, size);
}
}
#endif

namespace capkit::robots {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

const Robot& panda() {
  static const Robot robot = load_urdf(capkit::testing::source_dir() / "data/robots/panda.urdf");
  return robot;
}

/// The allocations made by f().
template <typename F>
long allocations_of(F&& f) {
  const long before = allocations.load();
  counting = true;
  f();
  counting = false;
  return allocations.load() - before;
}

/// The polytope moved by −x0 (into the Δx coordinates of reachable_space_problem).
Polytope unshifted(const Polytope& P, const Eigen::Vector3d& x0) {
  return Polytope::from_vertices_and_halfspaces(P.vertices().colwise() - x0, P.H(), P.d() - P.H() * x0, P.faces());
}

void expect_same_ellipsoid(const std::optional<Ellipsoid>& a, const std::optional<Ellipsoid>& b) {
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->center(), b->center());
  EXPECT_EQ(a->axes(), b->axes());
  EXPECT_EQ(a->radii(), b->radii());
}

template <typename Set>
void expect_same_polytope(const std::optional<Set>& a, const std::optional<Set>& b) {
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->polytope.vertices(), b->polytope.vertices());
  EXPECT_EQ(a->polytope.H(), b->polytope.H());
  EXPECT_EQ(a->polytope.d(), b->polytope.d());
  EXPECT_EQ(a->polytope.faces(), b->polytope.faces());
  EXPECT_EQ(a->inputs.joint_torques, b->inputs.joint_torques);
  EXPECT_EQ(a->inputs.joint_velocities, b->inputs.joint_velocities);
}

// The Panda's reachable space at the default 0.2 s: the velocity box implies every torque row, so
// ICHM's LPs are corners of the box (no LP bases for the warm start to re-solve from). Over 0.05 s
// the torque rows bind: LPs with bases, vertices re-solved from them, facets certified by bounds.
RobotCapacityOptions torque_bound() {
  RobotCapacityOptions o;
  o.horizon = 0.05;
  o.reachable_space.tolerance = 5e-4;
  return o;
}

// Each frame of the smooth path: the tracker's sets against robot_capacity's at the same posture.
void follows_the_path_as_cold_computations_do(const RobotCapacityOptions& options, bool with_bases) {
  const double tolerance = options.reachable_space.tolerance;
  RobotCapacityTracker tracker(panda(), panda().end_effector(), options);
  multibody::Workspace workspace(panda().evaluator());
  const Eigen::Index frames = 60;
  const MatrixXd path = capkit::testing::smooth_joint_path(panda(), frames);
  int warm = 0, from_bases = 0, by_bounds = 0;
  double worst_hausdorff = 0;
  for (Eigen::Index k = 0; k < frames; ++k) {
    SCOPED_TRACE("frame " + std::to_string(k));
    const RobotCapacity& w = tracker.update(path.col(k));
    const RobotCapacity c = robot_capacity(panda(), workspace, path.col(k), options);
    ASSERT_TRUE(w.failures.empty()) << w.failures.begin()->first << ": " << w.failures.begin()->second;
    EXPECT_EQ(w.evaluation.J, c.evaluation.J);
    // the exact sets: the cold computation's, vertex for vertex
    expect_same_polytope(w.velocity_polytope, c.velocity_polytope);
    expect_same_polytope(w.acceleration_polytope, c.acceleration_polytope);
    expect_same_polytope(w.force_polytope, c.force_polytope);
    expect_same_ellipsoid(w.velocity_ellipsoid, c.velocity_ellipsoid);
    expect_same_ellipsoid(w.acceleration_ellipsoid, c.acceleration_ellipsoid);
    expect_same_ellipsoid(w.force_ellipsoid, c.force_ellipsoid);
    // the reachable space: certified as a cold solve, checked again by CLP on the original
    // constraints of this frame, and within the tolerance of the cold set
    ASSERT_TRUE(w.reachable_space && c.reachable_space);
    const IchmReport& r = w.reachable_space->report;
    if (k == 0) {
      EXPECT_EQ(r.start, IchmStart::cold);
    }
    EXPECT_TRUE(r.converged) << r.summary();
    EXPECT_LE(r.tolerance_reached, tolerance * (1 + 1e-9));
    // the set of Δx = J Δq (x0 only shifts it), for the CLP oracle
    const IchmProblem p = metrics::robot::reachable_space_problem(reachable_space_inputs(panda(), w.evaluation, options));
    const Polytope inner = unshifted(w.reachable_space->polytope, w.evaluation.position);
    EXPECT_LE(capkit::testing::independent_max_facet_gap(p, inner), tolerance + 1e-9);
    // every vertex is a point of the set: τ within its limits, Δq within its box, x = x0 + J Δq
    const MatrixXd& dq = w.reachable_space->inputs.joint_displacements;
    const MatrixXd& tau = w.reachable_space->inputs.joint_torques;
    const RobotLimits& l = panda().limits();
    for (Eigen::Index j = 0; j < dq.cols(); ++j) {
      EXPECT_TRUE(((tau.col(j) - l.t_min).array() >= -1e-6).all() && ((l.t_max - tau.col(j)).array() >= -1e-6).all());
      EXPECT_TRUE(((dq.col(j) - p.y_min).array() >= -1e-12).all() && ((p.y_max - dq.col(j)).array() >= -1e-12).all());
    }
    const MatrixXd x = (w.evaluation.J * dq).colwise() + w.evaluation.position;
    EXPECT_LT((x - w.reachable_space->polytope.vertices()).cwiseAbs().maxCoeff(), 1e-12);
    const double hausdorff = hausdorff_distance(w.reachable_space->polytope, c.reachable_space->polytope);
    worst_hausdorff = std::max(worst_hausdorff, hausdorff);
    EXPECT_LE(hausdorff, tolerance);
    if (k > 0) {
      warm += r.start == IchmStart::warm;
      from_bases += r.vertices_from_bases;
      by_bounds += r.facets_certified_by_bounds;
    }
    EXPECT_GT(tracker.timing().total, 0);
    EXPECT_GE(tracker.timing().total, tracker.timing().evaluation + tracker.timing().reachable_space);
  }
  EXPECT_GE(warm, frames - 4) << "a smooth path is followed warm";
  if (with_bases) {
    EXPECT_GT(from_bases, 20 * (frames - 1)) << "vertices re-solved from their bases";
    EXPECT_GT(by_bounds, 20 * (frames - 1)) << "facets certified by bounds";
  }
  EXPECT_EQ(tracker.updates(), frames);
  std::ostringstream worst;
  worst << std::setprecision(6) << worst_hausdorff;
  ::testing::Test::RecordProperty("reachable_space_worst_hausdorff_m", worst.str());
}

TEST(RobotCapacityTracker, FollowsASmoothPathAsColdComputationsDo) {
  follows_the_path_as_cold_computations_do(RobotCapacityOptions{}, false);
}

TEST(RobotCapacityTracker, FollowsASmoothPathWhereTheTorquesBind) {
  follows_the_path_as_cold_computations_do(torque_bound(), true);
}

TEST(RobotCapacityTracker, AJumpFallsBackToAColdSolveAndResetForgets) {
  RobotCapacityOptions options = torque_bound();  // a jump is told by the LP bases that change
  options.compute = {false, false, false, false, false, false, true};
  RobotCapacityTracker tracker(panda(), panda().end_effector(), options);
  multibody::Workspace workspace(panda().evaluator());
  const MatrixXd path = capkit::testing::smooth_joint_path(panda(), 3);
  for (Eigen::Index k = 0; k < 3; ++k) static_cast<void>(tracker.update(path.col(k)));
  // a jump: another posture far from the path (Franka's "ready" pose)
  VectorXd ready(7);
  ready << 0, -0.785398, 0, -2.356194, 0, 1.570796, 0.785398;
  const RobotCapacity& jumped = tracker.update(ready);
  ASSERT_TRUE(jumped.reachable_space) << jumped.failures.begin()->second;
  EXPECT_EQ(jumped.reachable_space->report.start, IchmStart::cold_fallback);
  EXPECT_FALSE(jumped.reachable_space->report.start_note.empty());
  EXPECT_TRUE(jumped.reachable_space->report.converged);
  const RobotCapacity cold = robot_capacity(panda(), workspace, ready, options);
  EXPECT_LE(hausdorff_distance(jumped.reachable_space->polytope, cold.reachable_space->polytope),
            options.reachable_space.tolerance);
  // after the jump the next frame near it is warm again
  VectorXd near = ready;
  near(0) += 0.005;
  EXPECT_EQ(tracker.update(near).reachable_space->report.start, IchmStart::warm);
  tracker.reset();
  EXPECT_EQ(tracker.updates(), 0);
  EXPECT_EQ(tracker.update(near).reachable_space->report.start, IchmStart::cold);
  // a failed frame (outside the position limits: an empty set) leaves the next one cold
  VectorXd outside = near;
  outside(3) = 0.5;  // q_max(3) = −0.0698
  const RobotCapacity& failed = tracker.update(outside);
  EXPECT_FALSE(failed.reachable_space);
  EXPECT_EQ(failed.failure_kinds.at("reachable_space").kind, metrics::FailureKind::empty_set);
  EXPECT_EQ(tracker.update(near).reachable_space->report.start, IchmStart::cold);
}

TEST(RobotCapacityTracker, AnotherToolFrameGivesThatRobotsSets) {
  const multibody::EndEffector link6{"panda_link6", Eigen::Vector3d(0.05, 0, 0.02)};
  const Robot other(panda().model(), link6, panda().limits());
  RobotCapacityOptions options;
  options.compute.reachable_space = false;
  RobotCapacityTracker tracker(panda(), link6, options);
  multibody::Workspace workspace(other.evaluator());
  const MatrixXd path = capkit::testing::smooth_joint_path(panda(), 4);
  for (Eigen::Index k = 0; k < 4; ++k) {
    const RobotCapacity& w = tracker.update(path.col(k));
    const RobotCapacity c = robot_capacity(other, workspace, path.col(k), options);
    EXPECT_EQ(w.evaluation.position, c.evaluation.position);
    expect_same_polytope(w.force_polytope, c.force_polytope);
    expect_same_polytope(w.velocity_polytope, c.velocity_polytope);
  }
}

TEST(RobotCapacityTracker, RejectsBadInputAndStaysAsItWas) {
  EXPECT_EQ(capkit::testing::message_of([] { RobotCapacityTracker t(panda(), {"no_such_frame", {}}); }),
            "RobotCapacityTracker: argument 'end_effector' names 'no_such_frame', which is no body, frame or marker of "
            "robot 'panda'");
  EXPECT_THROW(RobotCapacityTracker(panda(), {"panda_link8", Eigen::Vector3d(NAN, 0, 0)}), InvalidArgument);
  RobotCapacityOptions bad_horizon;
  bad_horizon.horizon = 0;
  EXPECT_NE(capkit::testing::message_of([&] { RobotCapacityTracker t(panda(), panda().end_effector(), bad_horizon); })
                .find("argument 'options.horizon' is 0, expected a finite horizon > 0"),
            std::string::npos);
  RobotCapacityTracker tracker(panda(), panda().end_effector());
  const MatrixXd path = capkit::testing::smooth_joint_path(panda(), 2);
  const MatrixXd before = tracker.update(path.col(0)).force_polytope->polytope.vertices();
  VectorXd nan = path.col(1);
  nan(2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(static_cast<void>(tracker.update(nan)), InvalidArgument);
  EXPECT_THROW(static_cast<void>(tracker.update(VectorXd::Zero(6))), InvalidArgument);
  EXPECT_EQ(tracker.updates(), 1);
  EXPECT_EQ(tracker.current().force_polytope->polytope.vertices(), before);
  EXPECT_EQ(tracker.current().evaluation.q, path.col(0));
  EXPECT_EQ(tracker.update(path.col(1)).reachable_space->report.start, IchmStart::warm);
}

TEST(RobotCapacityTracker, OnePerThreadGivesTheSameSequence) {
  const MatrixXd path = capkit::testing::smooth_joint_path(panda(), 12);
  const auto run = [&] {
    RobotCapacityTracker tracker(panda(), panda().end_effector());
    std::vector<MatrixXd> vertices;
    for (Eigen::Index k = 0; k < path.cols(); ++k) {
      const RobotCapacity& c = tracker.update(path.col(k));
      vertices.push_back(c.force_polytope->polytope.vertices());
      vertices.push_back(c.reachable_space->polytope.vertices());
    }
    return vertices;
  };
  const std::vector<MatrixXd> serial = run();
  std::vector<std::vector<MatrixXd>> threaded(3);
  std::vector<std::thread> threads;
  for (auto& out : threaded) threads.emplace_back([&] { out = run(); });
  for (auto& t : threads) t.join();
  for (const auto& t : threaded) EXPECT_EQ(t, serial);
}

/// The sizes of a polytope's matrices (vertices, facets, faces; 0 when absent).
template <typename Set>
std::vector<Eigen::Index> matrix_sizes(const std::optional<Set>& set) {
  if (!set) return {0, 0, 0};
  return {set->polytope.num_vertices(), set->polytope.H().rows(), set->polytope.faces().rows()};
}

// The force and velocity polytopes alone (the control-loop configuration): after the first frame an
// update allocates nothing — the evaluation and both polytopes are written into the previous frame's
// matrices with the tracker's workspaces — on every frame whose polytopes have the previous frame's
// vertex, facet and face counts (an Eigen matrix keeps its storage only at its size). A frame where a
// count changes reallocates those matrices (a polytope's V, H, d, faces and its joint quantities:
// at most 10), and the workspaces' lists grow the first time a count exceeds all before: along the
// benchmark's 500-frame path, a second pass (the workspaces at their largest) allocates only on the
// frames where a count changes. The counts are recorded (RecordProperty).
TEST(RobotCapacityTracker, ForceAndVelocityPolytopesAllocateNothingAfterTheFirstFrame) {
  if (!CAPKIT_COUNT_ALLOCATIONS) GTEST_SKIP() << "skipped: allocations are not counted under AddressSanitizer";
  RobotCapacityOptions options;
  options.compute = {true, false, true, false, false, false, false};
  RobotCapacityTracker tracker(panda(), panda().end_effector(), options);
  const MatrixXd path = capkit::testing::smooth_joint_path(panda(), 500);
  const long first = allocations_of([&] { static_cast<void>(tracker.update(path.col(0))); });
  EXPECT_GT(first, 0) << "the first frame sizes the result (the counter counts)";
  for (int pass = 0; pass < 2; ++pass) {
    SCOPED_TRACE("pass " + std::to_string(pass));
    long total = 0, resized_frames = 0, steady_frames = 0;
    for (Eigen::Index k = pass == 0 ? 1 : 0; k < path.cols(); ++k) {
      SCOPED_TRACE("frame " + std::to_string(k));
      const auto before = std::make_pair(matrix_sizes(tracker.current().velocity_polytope),
                                         matrix_sizes(tracker.current().force_polytope));
      const long update = allocations_of([&] { static_cast<void>(tracker.update(path.col(k))); });
      const RobotCapacity& c = tracker.current();
      ASSERT_TRUE(c.velocity_polytope && c.force_polytope) << "both sets at every frame of the path";
      ASSERT_TRUE(c.failures.empty());
      total += update;
      if (std::make_pair(matrix_sizes(c.velocity_polytope), matrix_sizes(c.force_polytope)) == before) {
        ++steady_frames;
        EXPECT_EQ(update, 0) << "an update allocated with the sets' sizes unchanged";
      } else {
        ++resized_frames;
        if (pass == 1) {
          EXPECT_LE(update, 10) << "a size change reallocates the result's matrices only";
        }
      }
    }
    EXPECT_GT(steady_frames, 400) << "steady frames along the path";
    const std::string name = pass == 0 ? "first_pass" : "second_pass";
    RecordProperty("allocations_" + name, std::to_string(total));
    RecordProperty("frames_with_a_size_change_" + name, std::to_string(resized_frames));
  }
  RecordProperty("allocations_first_update", std::to_string(first));
}

// What an update allocates with every set on, frame after frame (the sizes of the sets steady):
// nothing for the evaluation and the force and velocity polytopes (above), and exactly what the
// other sets' computations allocate when called alone, and nothing of the tracker's own beyond the
// reachable space's problem (its result, failure maps and warm start are reused). The counts are
// recorded (RecordProperty) and quoted in capacity_tracker.hpp.
TEST(RobotCapacityTracker, AllocatesOnlyWhatItsComputationsAllocate) {
  if (!CAPKIT_COUNT_ALLOCATIONS) GTEST_SKIP() << "skipped: allocations are not counted under AddressSanitizer";
  const RobotCapacityOptions options;  // every set
  RobotCapacityTracker tracker(panda(), panda().end_effector(), options);
  multibody::Workspace workspace(panda().evaluator());
  const MatrixXd path = capkit::testing::smooth_joint_path(panda(), 40);
  static_cast<void>(tracker.update(path.col(0)));
  IchmWarmStart warm;  // the reachable space alone, warm-started along the same frames
  static_cast<void>(metrics::robot::reachable_space_approximation(
      reachable_space_inputs(panda(), evaluate(panda(), workspace, path.col(0)), options), options.reachable_space, &warm));
  // the in-place computations alone, into results of their own
  multibody::Evaluation e = evaluate(panda(), workspace, path.col(0));
  metrics::robot::RobotPolytopeWorkspace polytopes;
  CapacityPolytope<HpsmReport> velocity;
  CapacityPolytope<Vepoli2Report> force;
  const RobotLimits& l = panda().limits();
  metrics::robot::velocity_polytope(e.J, l.dq_min, l.dq_max, options.hpsm, polytopes, velocity);
  metrics::robot::force_polytope(e.J, l.t_min, l.t_max, e.gravity, options.vepoli2, polytopes, force);
  Ellipsoid velocity_ellipsoid = metrics::robot::velocity_ellipsoid(e.J, l.dq_max),
            acceleration_ellipsoid = metrics::robot::acceleration_ellipsoid(e.J, e.M, l.t_max),
            force_ellipsoid = metrics::robot::force_ellipsoid(e.J, l.t_max);
  int steady = 0;
  long fewest = std::numeric_limits<long>::max(), most = 0;
  for (Eigen::Index k = 1; k < path.cols(); ++k) {
    SCOPED_TRACE("frame " + std::to_string(k));
    const auto sizes = [](const RobotCapacity& c) {
      return std::vector<std::vector<Eigen::Index>>{matrix_sizes(c.velocity_polytope), matrix_sizes(c.acceleration_polytope),
                                                    matrix_sizes(c.force_polytope), matrix_sizes(c.reachable_space)};
    };
    const auto before = sizes(tracker.current());
    const long update = allocations_of([&] { static_cast<void>(tracker.update(path.col(k))); });
    const RobotCapacity& c = tracker.current();
    const long evaluation = allocations_of([&] {
      multibody::evaluate(panda().evaluator(), workspace, path.col(k), panda().end_effector(), {true}, e);
    });
    const metrics::robot::ReachableSpaceProblem problem = reachable_space_inputs(panda(), e, options);
    std::map<std::string, long> counts{
        {"evaluation", evaluation},
        {"velocity_polytope", allocations_of([&] {
           metrics::robot::velocity_polytope(e.J, l.dq_min, l.dq_max, options.hpsm, polytopes, velocity);
         })},
        {"acceleration_polytope", allocations_of([&] {
           static_cast<void>(metrics::robot::acceleration_polytope(e.J, e.M, l.t_min, l.t_max, e.gravity, options.hpsm));
         })},
        {"force_polytope", allocations_of([&] {
           metrics::robot::force_polytope(e.J, l.t_min, l.t_max, e.gravity, options.vepoli2, polytopes, force);
         })},
        {"ellipsoids", allocations_of([&] {  // into the previous frame's, as the tracker writes them
           metrics::robot::velocity_ellipsoid(e.J, l.dq_max, velocity_ellipsoid);
           metrics::robot::acceleration_ellipsoid(e.J, e.M, l.t_max, acceleration_ellipsoid);
           metrics::robot::force_ellipsoid(e.J, l.t_max, force_ellipsoid);
         })},
        {"reachable_space", allocations_of([&] {
           static_cast<void>(metrics::robot::reachable_space_approximation(problem, options.reachable_space, &warm));
         })}};
    if (sizes(c) != before) continue;  // the sizes changed: not a steady frame
    EXPECT_EQ(counts["evaluation"], 0);
    long sum = 0;
    for (const auto& [name, count] : counts) sum += count;
    // the reachable space's problem is assembled once more by the tracker (its J, M, limits: a few
    // vectors and matrices): within 16 of the sum
    EXPECT_LE(update, sum + 16) << "the tracker itself allocates";
    EXPECT_GE(update, counts["acceleration_polytope"] + counts["ellipsoids"]);
    fewest = std::min(fewest, update);
    most = std::max(most, update);
    if (steady++ == 0) {
      RecordProperty("allocations_per_update", std::to_string(update));
      for (const auto& [name, count] : counts) RecordProperty("allocations_" + name, std::to_string(count));
    }
  }
  EXPECT_GT(steady, 10) << "steady frames along the path";
  RecordProperty("allocations_per_update_range", std::to_string(fewest) + " to " + std::to_string(most));
}

// The ellipsoids are written into the previous frame's (RobotCapacityTracker's memory note): their
// arrays are the same from frame to frame, and an update with the velocity and force ellipsoids on
// allocates exactly what one with no set on does (the evaluation, the bias); the acceleration
// ellipsoid adds its J M⁻¹ alone. The values are the cold computation's (FollowsASmoothPath…).
TEST(RobotCapacityTracker, EllipsoidsKeepTheirStorageFromFrameToFrame) {
  RobotCapacityOptions none;
  none.compute = {false, false, false, false, false, false, false};
  RobotCapacityOptions ellipsoids = none, acceleration = none;
  ellipsoids.compute.velocity_ellipsoid = ellipsoids.compute.force_ellipsoid = true;
  acceleration.compute.acceleration_ellipsoid = true;
  RobotCapacityTracker bare(panda(), panda().end_effector(), none), tracker(panda(), panda().end_effector(), ellipsoids),
      with_acceleration(panda(), panda().end_effector(), acceleration);
  const MatrixXd path = capkit::testing::smooth_joint_path(panda(), 8);
  for (RobotCapacityTracker* t : {&bare, &tracker, &with_acceleration}) static_cast<void>(t->update(path.col(0)));
  const double* velocity_axes = tracker.current().velocity_ellipsoid->axes().data();
  const double* force_radii = tracker.current().force_ellipsoid->radii().data();
  for (Eigen::Index k = 1; k < path.cols(); ++k) {
    SCOPED_TRACE("frame " + std::to_string(k));
    const long base = allocations_of([&] { static_cast<void>(bare.update(path.col(k))); });
    const long with_ellipsoids = allocations_of([&] { static_cast<void>(tracker.update(path.col(k))); });
    const long with_inverse = allocations_of([&] { static_cast<void>(with_acceleration.update(path.col(k))); });
    if (CAPKIT_COUNT_ALLOCATIONS) {
      EXPECT_EQ(with_ellipsoids, base);
      EXPECT_EQ(with_inverse, base + 1);
    }
    ASSERT_TRUE(tracker.current().velocity_ellipsoid && tracker.current().force_ellipsoid);
    EXPECT_EQ(tracker.current().velocity_ellipsoid->axes().data(), velocity_axes);
    EXPECT_EQ(tracker.current().force_ellipsoid->radii().data(), force_radii);
    EXPECT_TRUE(tracker.current().failures.empty());
  }
}

}  // namespace
}  // namespace capkit::robots
