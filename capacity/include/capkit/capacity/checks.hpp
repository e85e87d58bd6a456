#pragma once
/// @file
/// Input checks shared by every public function of capkit.
///
/// User errors throw capkit::InvalidArgument whose message names the argument, what was expected and
/// what came, e.g. "force_polytope: argument 'F_max' has size 49, expected 50 (the columns of N)".
/// Internal bugs are asserts, never exceptions.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <string>

#include "capkit/capacity/errors.hpp"

namespace capkit {

namespace checks {

/// @throws InvalidArgument "<where>: argument '<name>' <what>", always.
[[noreturn]] void fail(const std::string& where, const std::string& name, const std::string& what);

/// Every entry is finite (no NaN, no Inf).
/// @throws InvalidArgument "<where>: argument '<name>' …" when the check fails.
void finite(const std::string& where, const std::string& name,
            const Eigen::Ref<const Eigen::MatrixXd>& value);

/// value has exactly rows × cols; `why` explains the expectation, e.g. "(the columns of N)".
/// @throws InvalidArgument "<where>: argument '<name>' …" when the check fails.
void shape(const std::string& where, const std::string& name,
           const Eigen::Ref<const Eigen::MatrixXd>& value, Eigen::Index rows, Eigen::Index cols,
           const std::string& why = "");

/// value is a vector (one column) of exactly `size` entries.
/// @throws InvalidArgument "<where>: argument '<name>' …" when the check fails.
void size(const std::string& where, const std::string& name,
          const Eigen::Ref<const Eigen::MatrixXd>& value, Eigen::Index size,
          const std::string& why = "");

/// min and max are finite vectors of equal size with min(i) <= max(i) (never silently swapped).
/// @throws InvalidArgument "<where>: argument '<name>' …" when the check fails.
void bounds(const std::string& where, const std::string& min_name,
            const Eigen::Ref<const Eigen::VectorXd>& min, const std::string& max_name,
            const Eigen::Ref<const Eigen::VectorXd>& max);

/// As above, after checking that min and max each have exactly `size` entries (size(), with `why`).
/// @throws InvalidArgument "<where>: argument '<name>' …" when the check fails.
void bounds(const std::string& where, const std::string& min_name,
            const Eigen::Ref<const Eigen::VectorXd>& min, const std::string& max_name,
            const Eigen::Ref<const Eigen::VectorXd>& max, Eigen::Index size, const std::string& why);

/// R is a finite 3 × 3 rotation matrix: orthonormal (RᵀR = I within 1e-9), determinant +1.
/// @throws InvalidArgument "<where>: argument '<name>' …" when the check fails.
void rotation(const std::string& where, const std::string& name, const Eigen::Ref<const Eigen::MatrixXd>& R);

/// M is a joint-space inertia matrix of n joints: n × n, finite, symmetric within a relative
/// 1e-9 (|M(i, j) − M(j, i)| <= 1e-9 · max |M|) and positive definite: its Cholesky
/// factorisation M = L Lᵀ exists with every pivot L_ii² > 1e-12 · max |M| (so a numerically
/// singular M fails too). The one check of every metric that takes M.
/// Messages: "<where>: argument '<name>' is not symmetric (M(i, j) = a, M(j, i) = b), expected a
/// symmetric positive definite inertia" (i < j, the pair farthest apart), "… is not positive
/// definite (eigenvalues from λ_min to λ_max), expected a symmetric positive definite inertia";
/// shape and finiteness as shape() (expecting "(the joint-space inertia, n x n)") and finite().
/// @tparam Factor the matrix type the factorisation is stored in: Eigen::MatrixXd, or for small n
///         a type of fixed capacity such as Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic,
///         0, 8, 8>, which factorises without touching the heap.
/// @returns the factorisation the check computed, so that callers solve with M without
///          factorising it again.
/// @throws InvalidArgument with the messages above.
template <class Factor = Eigen::MatrixXd>
Eigen::LLT<Factor> inertia(const std::string& where, const std::string& name,
                           const Eigen::Ref<const Eigen::MatrixXd>& M, Eigen::Index n);

/// The first half of inertia(): M is n × n, finite and symmetric (same rule and messages).
/// @returns max |M| (0 for n = 0).
/// @throws InvalidArgument "<where>: argument '<name>' …" when the check fails.
double symmetric_inertia(const std::string& where, const std::string& name,
                       const Eigen::Ref<const Eigen::MatrixXd>& M, Eigen::Index n);

/// inertia()'s test of a Cholesky factorisation of M, without throwing: it succeeded (`factorised`)
/// and its smallest pivot L_ii = `smallest_pivot` has L_ii² > 1e-12 · `scale` (scale = max |M| > 0).
/// @throws nothing.
[[nodiscard]] bool inertia_pivots_pass(double scale, bool factorised, double smallest_pivot);

/// The second half of inertia(): inertia_pivots_pass(scale, factorised, smallest_pivot) (scale =
/// max |M|, as symmetric_inertia() returns it), else the message above.
/// @throws InvalidArgument "<where>: argument '<name>' …" when the check fails.
void positive_definite_inertia(const std::string& where, const std::string& name,
                               const Eigen::Ref<const Eigen::MatrixXd>& M, double scale,
                               bool factorised, double smallest_pivot);

template <class Factor>
Eigen::LLT<Factor> inertia(const std::string& where, const std::string& name,
                           const Eigen::Ref<const Eigen::MatrixXd>& M, Eigen::Index n) {
  const double scale = symmetric_inertia(where, name, M, n);
  Eigen::LLT<Factor> llt(M);
  if (n > 0)
    positive_definite_inertia(where, name, M, scale, llt.info() == Eigen::Success,
                              llt.info() == Eigen::Success ? llt.matrixLLT().diagonal().minCoeff() : 0.0);
  return llt;
}

/// Limits v are finite and each >= 0 (or > 0 when strict): "<where>: argument '<name>' is v_i at
/// index i, expected limits >= 0" (or "> 0").
/// @throws InvalidArgument "<where>: argument '<name>' …" when the check fails.
void limits(const std::string& where, const std::string& name, const Eigen::Ref<const Eigen::VectorXd>& v,
            bool strict);

/// A scalar is finite and >= 0 (or > 0 when strict).
/// @throws InvalidArgument "<where>: argument '<name>' …" when the check fails.
void non_negative(const std::string& where, const std::string& name, double value,
                  bool strict = false);

/// `value` written for a message or a report, with `significant` significant digits (e.g. 0.0123,
/// 1.24e+03), the one number format of the library's messages.
/// @throws nothing (but std::bad_alloc).
[[nodiscard]] std::string formatted(double value, int significant = 3);

}  // namespace checks
}  // namespace capkit
