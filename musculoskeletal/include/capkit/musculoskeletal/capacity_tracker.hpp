#pragma once
/// @file
/// A person's capacity sets followed along a motion, for online use (a control loop): construct
/// once from a model, the options and the hand, then update(q) per frame. Each update is
/// human_capacity() (human_capacity.hpp) at q, every polytope warm-started from the previous
/// frame's (ichm.hpp "Warm start": the previous vertices re-solved from their LP bases, the facets
/// certified by weak-duality bounds, a cold solve where that does not fit — a jump, a change of
/// rank — each set's IchmReport saying which). The task space is fixed at construction (the
/// automatic one of hand_motion_task_space, or the given axes), so frames are comparable.
///
/// The result of a frame depends only on (q, the previous frames since the last reset): the same
/// sequence gives the same sets. One tracker per thread (it holds the warm starts); trackers of one
/// Evaluator may run in parallel threads. Memory: each update allocates what an evaluation and
/// each ICHM solve's LP solver, reduction and result need (Eigen matrices, Qhull's where the
/// triangle hull falls back to it; ≈ 340 allocations a warm force polytope of the bundled arm); the
/// warm starts' storage, with each solve's working storage (hull, bases, refinement), is reused,
/// and so is the result's: the tracker keeps the last two results and
/// writes each update into one that nobody else holds (shared_current), so a loop that keeps one
/// frame's result at a time neither allocates nor frees one per frame (the frees of a result's
/// members happen in update, in C++, not where the holder lets it go).
#include <Eigen/Core>
#include <chrono>
#include <memory>

#include "capkit/musculoskeletal/human_capacity.hpp"

namespace capkit::musculoskeletal {

class CapacityTracker {
 public:
  /// @throws what task_space() throws (an unknown end effector, bad task axes).
  CapacityTracker(const Evaluator& evaluator, multibody::EndEffector end_effector,
                  HumanCapacityOptions options = {});

  /// The sets at posture q (n independent coordinates), warm-started from the previous update.
  /// A set that fails at q is in failures (as in human_capacity) and its next update is cold.
  /// @throws what evaluate() throws for a bad q (its size, NaN/Inf), the tracker unchanged.
  const HumanCapacity& update(const Eigen::Ref<const Eigen::VectorXd>& q);

  /// The last update's result (empty sets before the first).
  [[nodiscard]] const HumanCapacity& current() const { return *current_; }
  /// The last update's result, shared: an update writes a new result while a holder keeps the one
  /// before (unchanged), so a caller keeps each frame's sets without copying them (Python's
  /// CapacityTracker.update returns this).
  [[nodiscard]] std::shared_ptr<const HumanCapacity> shared_current() const { return current_; }
  /// Wall time of the last update (evaluation and sets), s.
  [[nodiscard]] double last_update_seconds() const { return last_seconds_; }
  /// Updates since construction or the last reset.
  [[nodiscard]] long updates() const { return updates_; }
  /// Forgets the previous frame: the next update is cold.
  void reset();

  [[nodiscard]] const TaskSpace& task_directions() const { return directions_; }
  [[nodiscard]] const HumanCapacityOptions& options() const { return options_; }

 private:
  const Evaluator* evaluator_;
  multibody::EndEffector end_effector_;
  HumanCapacityOptions options_;
  TaskSpace directions_;
  HumanWarmStarts warm_;
  std::shared_ptr<HumanCapacity> current_;   // never null
  std::shared_ptr<HumanCapacity> previous_;  // the result before, kept for reuse (may be null)
  double last_seconds_ = 0;
  long updates_ = 0;
};

}  // namespace capkit::musculoskeletal
