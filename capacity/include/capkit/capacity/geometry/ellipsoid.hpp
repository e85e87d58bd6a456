#pragma once
/// @file
/// Ellipsoid: the set
///
///     E = {c + R diag(r) u | u ∈ R^dim, ‖u‖ <= 1}
///       = {x | Σ_i (R_iᵀ (x − c))² / r_i² <= 1, R_iᵀ (x − c) = 0 where r_i = 0},
///
/// centre c (dim), axes R (dim × dim, orthonormal columns: R_i is the i-th principal axis) and radii
/// r (dim, r_i >= 0). Zero radii are allowed: the ellipsoid is then degenerate (flat), contained in
/// the affine subspace c + span{R_i | r_i > 0}; all radii zero gives the point {c}.
/// This is pycapacity's (radii, rotation) convention. Units are those of the space (SI).
///
/// Value type: copyable (a copy is independent), invariants checked on construction, no mutators;
/// its value changes only as a whole (assignment, or a metric's overload that writes a new ellipsoid
/// into its storage, e.g. metrics::robot::velocity_ellipsoid(J, dq_max, out)).
///
/// Storage: c, R and r in one block owned by the Ellipsoid, inside the object itself up to dim 6
/// (no heap allocation: a metric returning an Ellipsoid by value allocates nothing for it), on the
/// heap beyond. The accessors return read-only views of that block, valid while the Ellipsoid lives
/// and is not assigned to or written into.

#include <Eigen/Core>

namespace capkit {

namespace detail {

/// Where an Ellipsoid's block keeps c (dim), R (dim × dim, column-major) and r (dim): each starts on
/// Eigen's largest alignment, as in an Eigen array of its own (the same vectorised code, and the same
/// sums, as on separate arrays).
struct EllipsoidLayout {
  static constexpr Eigen::Index kAlignment =
      EIGEN_MAX_ALIGN_BYTES > sizeof(double) ? Eigen::Index(EIGEN_MAX_ALIGN_BYTES / sizeof(double)) : 1;
  static constexpr Eigen::Index padded(Eigen::Index n) { return (n + kAlignment - 1) / kAlignment * kAlignment; }
  static constexpr Eigen::Index axes_offset(Eigen::Index dim) { return padded(dim); }
  static constexpr Eigen::Index radii_offset(Eigen::Index dim) { return padded(dim) + padded(dim * dim); }
  static constexpr Eigen::Index storage_size(Eigen::Index dim) { return radii_offset(dim) + dim; }
  /// The largest dimension stored inside the Ellipsoid object (no heap allocation).
  static constexpr Eigen::Index kInlineDim = 6;
};

}  // namespace detail

class Ellipsoid {
 public:
  /// A read-only view of a vector (c or r) in the Ellipsoid's storage; converts to Eigen::VectorXd.
  using VectorView = Eigen::Map<const Eigen::VectorXd, Eigen::AlignedMax>;
  /// A read-only view of the dim × dim axes R in the Ellipsoid's storage; converts to Eigen::MatrixXd.
  using MatrixView = Eigen::Map<const Eigen::MatrixXd, Eigen::AlignedMax>;

  /// @param center c (dim >= 1)
  /// @param axes   R (dim × dim), columns orthonormal within 1e-8 (RᵀR = I); a reflection is
  ///               accepted (det R = −1)
  /// @param radii  r (dim), finite, >= 0
  /// @throws InvalidArgument naming the offending argument.
  Ellipsoid(const Eigen::Ref<const Eigen::VectorXd>& center, const Eigen::Ref<const Eigen::MatrixXd>& axes,
            const Eigen::Ref<const Eigen::VectorXd>& radii);

  /// E = {c + S^{1/2} u | ‖u‖ <= 1} for a symmetric positive semi-definite shape matrix S
  /// (dim × dim; e.g. J Jᵀ for a velocity ellipsoid): radii = sqrt(eigenvalues) in decreasing
  /// order, axes = eigenvectors. Eigenvalues down to −1e-12·max|λ| are clamped to 0.
  /// @throws InvalidArgument if S is not square, not symmetric (relative 1e-9), not finite, or
  ///         has a clearly negative eigenvalue.
  [[nodiscard]] static Ellipsoid from_shape_matrix(const Eigen::Ref<const Eigen::VectorXd>& center,
                                                   const Eigen::Ref<const Eigen::MatrixXd>& S);

  /// A copy is independent of its source and copies only the numbers in use; a move takes over the
  /// heap block of dim > 6 and leaves the source of dimension 0 (as a moved-from Eigen array is empty).
  Ellipsoid(const Ellipsoid& other);
  Ellipsoid(Ellipsoid&& other) noexcept;
  Ellipsoid& operator=(const Ellipsoid& other);
  Ellipsoid& operator=(Ellipsoid&& other) noexcept;
  ~Ellipsoid() = default;

  [[nodiscard]] Eigen::Index dim() const { return dim_; }
  [[nodiscard]] VectorView center() const { return VectorView(data(), dim_); }
  /// dim × dim, orthonormal columns (the principal axes).
  [[nodiscard]] MatrixView axes() const { return MatrixView(data() + Layout::axes_offset(dim_), dim_, dim_); }
  /// dim, >= 0 (the semi-axis lengths along the columns of axes()).
  [[nodiscard]] VectorView radii() const { return VectorView(data() + Layout::radii_offset(dim_), dim_); }
  /// The shape matrix S = R diag(r²) Rᵀ.
  [[nodiscard]] Eigen::MatrixXd shape_matrix() const;

 private:
  friend struct EllipsoidAccess;  // the metrics in capacity/src, whose parts are valid by construction
                                  // (ellipsoid_building.hpp)

  using Layout = detail::EllipsoidLayout;
  static constexpr Eigen::Index kInlineDim = Layout::kInlineDim;

  /// An ellipsoid of dimension dim (>= 0) whose numbers are not written yet.
  explicit Ellipsoid(Eigen::Index dim) { set_dim(dim); }
  /// Makes the dimension dim, the numbers unspecified until written; allocates only for dim > 6
  /// when the heap block has another size.
  void set_dim(Eigen::Index dim) {
    if (dim > kInlineDim || heap_.size() != 0) size_heap_block(dim);
    dim_ = dim;
  }
  /// heap_ of the size dim needs (none for dim <= 6), allocated before the old block is released.
  void size_heap_block(Eigen::Index dim);
  [[nodiscard]] const double* data() const { return dim_ <= kInlineDim ? inline_ : heap_.data(); }
  [[nodiscard]] double* data() { return dim_ <= kInlineDim ? inline_ : heap_.data(); }

  Eigen::Index dim_ = 0;
  Eigen::VectorXd heap_;  // the block when dim > kInlineDim, else empty
  alignas(EIGEN_MAX_ALIGN_BYTES > alignof(double) ? EIGEN_MAX_ALIGN_BYTES : alignof(double))
      double inline_[Layout::storage_size(kInlineDim)];  // the block when dim <= kInlineDim
};

/// h_E(c) = cᵀ center + ‖diag(r) Rᵀ c‖ (closed form).
/// @throws InvalidArgument when c has the wrong size or non-finite entries.
[[nodiscard]] double support(const Ellipsoid& E, const Eigen::Ref<const Eigen::VectorXd>& c);

/// The point of E attaining support(E, c): center + R diag(r) u*, u* = diag(r) Rᵀ c / ‖diag(r) Rᵀ c‖
/// (the centre when that norm is 0).
[[nodiscard]] Eigen::VectorXd support_point(const Ellipsoid& E,
                                            const Eigen::Ref<const Eigen::VectorXd>& c);

/// Whether x ∈ E up to a relative tolerance: Σ_{r_i > 0} (R_iᵀ(x − c)/r_i)² <= (1 + tolerance)²
/// and |R_iᵀ(x − c)| <= tolerance · max_j r_j for the zero radii.
[[nodiscard]] bool contains(const Ellipsoid& E, const Eigen::Ref<const Eigen::VectorXd>& x,
                            double tolerance = 1e-9);

/// Deterministic points on the boundary of E (dim × count), images c + R diag(r) u of unit vectors
/// u: 1-D the two ends (count must be 2); 2-D equally spaced angles; 3-D a Fibonacci lattice;
/// higher dimensions normalised Gaussian vectors from a fixed-seed generator.
/// @throws InvalidArgument when count < 1 (or != 2 in 1-D).
[[nodiscard]] Eigen::MatrixXd boundary_points(const Ellipsoid& E, Eigen::Index count);

}  // namespace capkit
