#pragma once
// Input checks and helpers shared by the robot and human metrics.
#include <Eigen/Core>
#include <string>

namespace capkit::detail {

/// J is dim × n with dim >= 1, n >= 1, finite.
void check_jacobian(const std::string& where, const std::string& name,
                    const Eigen::Ref<const Eigen::MatrixXd>& J);

/// The checks of a Jacobian J and its limits `v` (named `v_name`): check_jacobian(where, "J", J),
/// then checks::size (the columns of J) and checks::limits (strict: > 0, else >= 0) of v, with
/// their messages in their order — but J's entries are checked here only when another check fails.
/// When J's shape and v pass, the caller must check J's entries: the ellipsoids do so in the one
/// pass that scales J's columns (image_of_unit_ball returns whether those are finite) and call
/// check_jacobian when they are not. No text is built when everything passes.
void check_jacobian_shape_and_limits(const std::string& where, const Eigen::Ref<const Eigen::MatrixXd>& J,
                                     const std::string& v_name, const Eigen::Ref<const Eigen::VectorXd>& v,
                                     bool strict);

/// M⁻¹ X for a joint-space inertia M of n = X.rows() joints, checked by checks::inertia (which
/// names 'M').
[[nodiscard]] Eigen::MatrixXd solve_inertia(const std::string& where,
                                            const Eigen::Ref<const Eigen::MatrixXd>& M,
                                            const Eigen::Ref<const Eigen::MatrixXd>& X);

/// J M⁻¹ (k × n) for a Jacobian J (k × n) and a joint-space inertia M of n joints, checked by
/// checks::inertia (which names 'M'); for n <= 8 without heap allocation but the result's.
[[nodiscard]] Eigen::MatrixXd jacobian_inverse_inertia(const std::string& where,
                                                       const Eigen::Ref<const Eigen::MatrixXd>& J,
                                                       const Eigen::Ref<const Eigen::MatrixXd>& M);

/// The bias b (size n or empty = none): finite, right size; returns it (zeros when empty).
[[nodiscard]] Eigen::VectorXd bias_or_zero(const std::string& where, const std::string& name,
                                           const Eigen::Ref<const Eigen::VectorXd>& b,
                                           Eigen::Index n, const std::string& why);

}  // namespace capkit::detail
