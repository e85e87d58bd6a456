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

namespace capkit::multibody::model_checks {

/// "list[i]", the field path of item i of a list.
[[nodiscard]] std::string indexed(const std::string& list, std::size_t i);

/// v printed with 12 significant digits (for messages).
[[nodiscard]] std::string number(double v);

/// Every entry of v is finite, else "<what> is not finite".
void finite(const std::string& field, const Eigen::Ref<const Eigen::MatrixXd>& v, const std::string& what);

/// X is finite and its rotation proper orthonormal (RᵀR = I within 1e-9, det R > 0).
void pose(const std::string& field, const Eigen::Isometry3d& X);

/// A unit axis (norm 1 within 1e-9), finite.
void axis(const std::string& field, const Eigen::Vector3d& axis);

/// `name` is not empty and not yet in `names` (a name of `kind`); inserts it.
void unique(std::set<std::string>& names, const std::string& field, const std::string& kind,
            const std::string& name);

/// An item of `kind` (e.g. "marker") named `name`, fixed on `body`: `name` is unique among `names`
/// (a name of `names_kind`, e.g. "frame/marker/body"; inserted) and `body` is one of `bodies`
/// ("<kind> '<name>': unknown body '<body>'" at field "<field>.body").
void on_body(std::set<std::string>& names, const std::string& names_kind, const std::set<std::string>& bodies,
             const std::string& field, const std::string& kind, const std::string& name, const std::string& body);

/// A finite range, min <= max ("<who>: range ...").
void range(const std::string& field, const std::string& who, double min, double max);

/// v finite and >= 0, or > 0 when `strict` ("<who> must be > 0, got ...").
void positive(const std::string& field, const std::string& who, double v, bool strict);

}  // namespace capkit::multibody::model_checks
