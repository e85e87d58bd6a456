#pragma once
/// @file
/// The one result family of every polytope that capkit computes: the polytope, what produces each
/// of its vertices, and the report of the algorithm that found it.
///
///  - the algorithms on bare matrices return PolytopeResult<their inputs, their report>:
///      hpsm     { B y | y_min ≤ y ≤ y_max }          inputs: y (L × k)        HpsmReport
///      vepoli2  { x | b_min ≤ A x ≤ b_max }          inputs: b = A x (n × k)  Vepoli2Report
///      ichm     { P z | A z = B y + b, y ∈ Y }       inputs: y and z          IchmReport
///  - the capacity metrics (robot and human, on matrices or from a model) return
///    CapacityPolytope<Report> = PolytopeResult<VertexInputs, Report>: the joint and muscle
///    quantities at each vertex, named.
///
/// Column j of every per-vertex matrix belongs to vertex j, column j of polytope.vertices().
///
/// @throws nothing: plain aggregates without checks (their fields are checked where they are made).

#include <Eigen/Core>
#include <optional>

#include "capkit/capacity/geometry/polytope.hpp"

namespace capkit {

template <class Inputs, class Report>
struct PolytopeResult {
  Polytope polytope;              ///< vertices dim × k, H, d, faces (see geometry/polytope.hpp)
  Inputs inputs;                  ///< what produces each vertex (a column per vertex)
  Report report;                  ///< what the algorithm did and what it guarantees
  std::optional<Polytope> outer;  ///< ⊇ the set, when the algorithm bounds it from outside (ICHM)
};

/// The physical quantities that produce each vertex of a capacity polytope, a column per vertex.
/// A metric fills the ones its set is made of and leaves the others empty (0 × 0).
struct VertexInputs {
  Eigen::MatrixXd joint_torques;        ///< n × k: τ, the bias included (N·m)
  Eigen::MatrixXd joint_velocities;     ///< n × k: q̇ (rad/s)
  Eigen::MatrixXd joint_accelerations;  ///< n × k: q̈ (rad/s²)
  Eigen::MatrixXd joint_displacements;  ///< n × k: Δq over the horizon (rad)
  Eigen::MatrixXd muscle_forces;        ///< L × k: F (N)
  Eigen::MatrixXd muscle_velocities;    ///< L × k: l̇ = −Nᵀ q̇ (m/s)
};

/// A capacity metric's polytope: the set, the joint and muscle quantities at its vertices, and the
/// report of the algorithm (HpsmReport, Vepoli2Report or IchmReport).
template <class Report>
using CapacityPolytope = PolytopeResult<VertexInputs, Report>;

}  // namespace capkit
