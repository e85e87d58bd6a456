#pragma once
/// @file
/// The field checks behind validate(Model), for the layers that add items to a multibody model
/// (capkit::musculoskeletal's wrap surfaces and muscles) and check them with the same rules and
/// messages. Each throws ModelError(field, message) — `field` the item's path in the model, e.g.
/// "muscles[3].path[0].location" — and returns normally otherwise.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <set>
#include <string>

#include "capkit/capacity/errors.hpp"
#include "capkit/multibody/function.hpp"

namespace capkit::multibody::model_checks {

/// "list[i]", the field path of item i of a list.
/// @throws nothing (but std::bad_alloc).
[[nodiscard]] std::string indexed(const std::string& list, std::size_t i);

/// v printed with 12 significant digits (for messages).
/// @throws nothing (but std::bad_alloc).
[[nodiscard]] std::string number(double v);

/// Every entry of v is finite, else "<what> is not finite".
/// @throws ModelError(field, …) when the check fails.
void finite(const std::string& field, const Eigen::Ref<const Eigen::MatrixXd>& v, const std::string& what);

/// The pose `what` (e.g. "joint 'elbow' parent_frame") is finite, its translation within max_length
/// (location()) and its rotation proper orthonormal (RᵀR = I within 1e-9, det R > 0).
/// @throws ModelError(field, …) when the check fails.
void pose(const std::string& field, const Eigen::Isometry3d& X, const std::string& what);

/// A unit axis (norm 1 within 1e-9), finite.
/// @throws ModelError(field, …) when the check fails.
void axis(const std::string& field, const Eigen::Vector3d& axis);

/// `name` is not empty and not yet in `names` (a name of `kind`); inserts it.
/// @throws ModelError(field, …) when the check fails.
void unique(std::set<std::string>& names, const std::string& field, const std::string& kind,
            const std::string& name);

/// An item of `kind` (e.g. "marker") named `name`, fixed on `body`: `name` is unique among `names`
/// (a name of `names_kind`, e.g. "frame/marker/body"; inserted) and `body` is one of `bodies`
/// ("<kind> '<name>': unknown body '<body>'" at field "<field>.body").
/// @throws ModelError(field, …) when the check fails.
void on_body(std::set<std::string>& names, const std::string& names_kind, const std::set<std::string>& bodies,
             const std::string& field, const std::string& kind, const std::string& name, const std::string& body);

/// The function `what` of a coordinate whose range is [min, max] (a joint motion, a coupler, a moving
/// path point) at scales the dynamics can take, at 101 evenly spaced points of the range and at the
/// knots inside it: f finite, and within max_length when it is a length (`length`: a translation,
/// a point's coordinate; angles may take any value), f' finite and within max_length (per unit of
/// the coordinate) ("<what> is 1e+308 at 0.5", "<what> has slope 1e+308 at 0.5").
/// @throws ModelError(field, …) when the check fails.
void function_on_range(const std::string& field, const std::string& what, const Function& f, double min, double max,
                       bool length);

/// A finite range, min <= max ("<who>: range ...").
/// @throws ModelError(field, …) when the check fails.
void range(const std::string& field, const std::string& who, double min, double max);

/// v finite and >= 0, or > 0 when `strict` ("<who> must be > 0, got ...").
/// @throws ModelError(field, …) when the check fails.
void positive(const std::string& field, const std::string& who, double v, bool strict);

/// The largest mass of a body (kg) and length of a model (m: a centre of mass, joint frame, frame or
/// marker from its body origin, a radius of gyration): far beyond any arm or robot, and far below
/// where Simbody's products of masses and squared lengths (the mass matrix m·r², its
/// factorisation's squares of those) lose their digits or overflow.
inline constexpr double max_mass = 1e12;
inline constexpr double max_length = 1e6;
/// The largest gravity, m/s² (1e5 g).
inline constexpr double max_gravity = 1e6;
/// The largest muscle force (N) and maximal contraction velocity (optimal fibre lengths per s).
inline constexpr double max_force = 1e12;
inline constexpr double max_contraction_rate = 1e6;

/// v <= max ("<who> 1e+18 kg is beyond 1e+12 kg (what the dynamics can take)", `unit` "kg").
/// @throws ModelError(field, …) when the check fails.
void at_most(const std::string& field, const std::string& who, double v, double max, const std::string& unit);

/// A point or offset in a body's frame (`what`, e.g. "marker 'tip' location"): finite ("<what> is
/// not finite") and within max_length of the body origin ("<what> is 2e+07 m from the body origin,
/// beyond 1000000 m (what the dynamics can take)").
/// @throws ModelError(field, …) when the check fails.
void location(const std::string& field, const Eigen::Vector3d& p, const std::string& what);

/// The mass properties of a rigid body (multibody::Body, named `who`, at `field`): mass m finite,
/// 0 <= m <= max_mass ("<field>.mass"); centre of mass a location() ("<field>.com"); inertia about
/// the centre of mass ("<field>.inertia") finite, symmetric (1e-12 relative), zero when m = 0, else
/// that of a rigid body: principal moments I₁ <= I₂ <= I₃ positive semi-definite (I₁ >= −1e-12 I₃;
/// zero: a point mass, as OpenSim's double pendulum; 0, I, I: a rod) and satisfying the triangle
/// inequality I₁ + I₂ >= I₃ (within 1e-9 I₃), with a radius of gyration sqrt(I₃ / m) <= max_length.
/// Whether the model's mass matrix is then positive definite (every coordinate moves some mass) is
/// the mass-matrix check's (musculoskeletal/validation.hpp).
/// @throws ModelError(field, …) when the check fails.
void mass_properties(const std::string& field, const std::string& who, double mass, const Eigen::Vector3d& com,
                     const Eigen::Matrix3d& inertia);

}  // namespace capkit::multibody::model_checks
