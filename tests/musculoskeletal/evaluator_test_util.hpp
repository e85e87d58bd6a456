#pragma once
// Helpers of the evaluator tests: the test arm, seeded random postures, central differences and
// evaluation on several threads.

#include <Eigen/Core>
#include <gtest/gtest.h>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "capkit/musculoskeletal/evaluator.hpp"
#include "capkit/musculoskeletal/model_yaml.hpp"
#include "shared_data.hpp"

namespace capkit::testing {

/// tests/musculoskeletal/data/test_arm.yaml.
inline musculoskeletal::Model test_arm() {
  return musculoskeletal::load_model(source_dir() / "tests/musculoskeletal/data/test_arm.yaml");
}

/// A muscle from `origin` on body `origin_body` to `insertion` on `insertion_body`, wrapping over
/// the surface `wrap`.
inline musculoskeletal::Muscle wrapping_muscle(const std::string& name, double max_isometric_force,
                                               double optimal_fiber_length, double tendon_slack_length,
                                               const std::string& origin_body, const Eigen::Vector3d& origin,
                                               const std::string& insertion_body, const Eigen::Vector3d& insertion,
                                               const std::string& wrap) {
  musculoskeletal::PathPoint first, last;
  first.body = origin_body;
  first.location = origin;
  last.body = insertion_body;
  last.location = insertion;
  musculoskeletal::Muscle mu;
  mu.name = name;
  mu.parameters.max_isometric_force = max_isometric_force;
  mu.parameters.optimal_fiber_length = optimal_fiber_length;
  mu.parameters.tendon_slack_length = tendon_slack_length;
  mu.path = {first, last};
  mu.wraps = {musculoskeletal::PathWrap{wrap, 0, -1}};
  return mu;
}

/// Random postures strictly inside the joint ranges (fixed seed).
inline std::vector<Eigen::VectorXd> random_postures(const musculoskeletal::Evaluator& e, int count,
                                                    unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.05, 0.95);
  std::vector<Eigen::VectorXd> out;
  for (int k = 0; k < count; ++k) {
    Eigen::VectorXd q(e.dof());
    for (Eigen::Index i = 0; i < e.dof(); ++i) q(i) = e.q_min()(i) + u(rng) * (e.q_max()(i) - e.q_min()(i));
    out.push_back(q);
  }
  return out;
}

/// Central differences of f at q: column i is (f(q + h eᵢ) − f(q − h eᵢ)) / 2h.
template <class F>
Eigen::MatrixXd central_difference(F f, const Eigen::VectorXd& q, double h) {
  const Eigen::VectorXd f0 = f(q);
  Eigen::MatrixXd D(f0.size(), q.size());
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    Eigen::VectorXd a = q, b = q;
    a(i) += h;
    b(i) -= h;
    D.col(i) = (f(a) - f(b)) / (2 * h);
  }
  return D;
}

/// The evaluations of `postures` at `frame`, posture k on thread k % threads, each thread with its
/// own workspace.
inline std::vector<musculoskeletal::Evaluation> evaluate_in_threads(const musculoskeletal::Evaluator& e,
                                                                    const std::vector<Eigen::VectorXd>& postures,
                                                                    int threads, const std::string& frame) {
  std::vector<musculoskeletal::Evaluation> out(postures.size());
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      musculoskeletal::Workspace own(e);
      for (std::size_t k = static_cast<std::size_t>(t); k < postures.size(); k += static_cast<std::size_t>(threads))
        out[k] = musculoskeletal::evaluate(e, own, postures[k], {frame});
    });
  for (auto& th : pool) th.join();
  return out;
}

/// Evaluating `postures` on `threads` threads (evaluate_in_threads) gives what one workspace gives
/// serially, bit for bit: J6, M, gravity, l, L, N and F_max at every posture.
inline void expect_parallel_equals_serial(const musculoskeletal::Evaluator& e,
                                          const std::vector<Eigen::VectorXd>& postures, int threads,
                                          const std::string& frame) {
  musculoskeletal::Workspace w(e);
  const std::vector<musculoskeletal::Evaluation> parallel = evaluate_in_threads(e, postures, threads, frame);
  for (std::size_t k = 0; k < postures.size(); ++k) {
    const musculoskeletal::Evaluation serial = musculoskeletal::evaluate(e, w, postures[k], {frame});
    EXPECT_EQ(serial.J6, parallel[k].J6);
    EXPECT_EQ(serial.M, parallel[k].M);
    EXPECT_EQ(serial.gravity, parallel[k].gravity);
    EXPECT_EQ(serial.l, parallel[k].l);
    EXPECT_EQ(serial.L, parallel[k].L);
    EXPECT_EQ(serial.N, parallel[k].N);
    EXPECT_EQ(serial.F_max, parallel[k].F_max);
  }
}

}  // namespace capkit::testing
