#include "capkit/capacity/geometry/ellipsoid.hpp"

#include "capkit/capacity/checks.hpp"
#include "geometry/ellipsoid_building.hpp"
#include "geometry/polytope_building.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <sstream>
#include <type_traits>
#include <utility>

namespace capkit {

Ellipsoid::Ellipsoid(const Eigen::Ref<const Eigen::VectorXd>& center, const Eigen::Ref<const Eigen::MatrixXd>& axes,
                     const Eigen::Ref<const Eigen::VectorXd>& radii) {
  // The texts of the checks are made once (the closed-form metrics construct millions of these).
  static const std::string where = "Ellipsoid", axes_shape = "(dim x dim, dim = size of 'center')",
                           radii_size = "(the size of 'center')";
  if (center.size() < 1) checks::fail(where, "center", "is empty, expected dimension >= 1");
  checks::finite(where, "center", center);
  const Eigen::Index n = center.size();
  checks::shape(where, "axes", axes, n, n, axes_shape);
  checks::finite(where, "axes", axes);
  checks::size(where, "radii", radii, n, radii_size);
  checks::finite(where, "radii", radii);
  for (Eigen::Index i = 0; i < n; ++i)
    if (radii(i) < 0) {
      std::ostringstream s;
      s << "has " << radii(i) << " at index " << i << ", expected radii >= 0";
      checks::fail(where, "radii", s.str());
    }
  double error = 0;  // max |RᵀR − I|, without a temporary
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j <= i; ++j)
      error = std::max(error, std::abs(axes.col(i).dot(axes.col(j)) - (i == j ? 1.0 : 0.0)));
  if (error > 1e-8) {
    std::ostringstream s;
    s << "is not orthonormal (max |R^T R - I| = " << error << "), expected unit orthogonal columns";
    checks::fail(where, "axes", s.str());
  }
  set_dim(n);
  EllipsoidAccess::center(*this) = center;
  EllipsoidAccess::axes(*this) = axes;
  EllipsoidAccess::radii(*this) = radii;
}

Ellipsoid::Ellipsoid(const Ellipsoid& other) : dim_(other.dim_), heap_(other.heap_) {
  if (dim_ <= kInlineDim) std::copy_n(other.inline_, Layout::storage_size(dim_), inline_);
}

Ellipsoid::Ellipsoid(Ellipsoid&& other) noexcept : dim_(other.dim_), heap_(std::move(other.heap_)) {
  if (dim_ <= kInlineDim) std::copy_n(other.inline_, Layout::storage_size(dim_), inline_);
  other.dim_ = 0;  // other.heap_ is empty
}

Ellipsoid& Ellipsoid::operator=(const Ellipsoid& other) {
  if (this == &other) return *this;
  set_dim(other.dim_);  // keeps the heap block of the same size: no allocation
  std::copy_n(other.data(), Layout::storage_size(dim_), data());
  return *this;
}

Ellipsoid& Ellipsoid::operator=(Ellipsoid&& other) noexcept {
  if (this == &other) return *this;
  dim_ = other.dim_;
  heap_.swap(other.heap_);  // noexcept; this block is released with other's
  if (dim_ <= kInlineDim) std::copy_n(other.inline_, Layout::storage_size(dim_), inline_);
  other.dim_ = 0;
  other.heap_.resize(0);
  return *this;
}

void Ellipsoid::size_heap_block(Eigen::Index dim) {
  const Eigen::Index heap_size = dim > kInlineDim ? Layout::storage_size(dim) : 0;
  if (heap_.size() == heap_size) return;
  Eigen::VectorXd block(heap_size);  // allocated first: on bad_alloc this Ellipsoid is unchanged
  heap_.swap(block);
}

Ellipsoid Ellipsoid::from_shape_matrix(const Eigen::Ref<const Eigen::VectorXd>& center,
                                       const Eigen::Ref<const Eigen::MatrixXd>& S) {
  const std::string where = "Ellipsoid::from_shape_matrix";
  checks::shape(where, "S", S, center.size(), center.size(), "(dim x dim, dim = size of 'center')");
  checks::finite(where, "S", S);
  const double scale = S.cwiseAbs().maxCoeff();
  const double asymmetry = (S - S.transpose()).cwiseAbs().maxCoeff();
  if (asymmetry > 1e-9 * scale) {
    std::ostringstream s;
    s << "is not symmetric (max |S - S^T| = " << asymmetry << ")";
    checks::fail(where, "S", s.str());
  }
  const Eigen::MatrixXd sym = 0.5 * (S + S.transpose());
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(sym);
  const Eigen::Index n = center.size();
  const double largest = n > 0 ? eig.eigenvalues().cwiseAbs().maxCoeff() : 0.0;
  Eigen::VectorXd radii(n);
  Eigen::MatrixXd axes(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {  // decreasing order
    const double lambda = eig.eigenvalues()(n - 1 - i);
    if (lambda < -1e-12 * largest) {
      std::ostringstream s;
      s << "has eigenvalue " << lambda << ", expected positive semi-definite";
      checks::fail(where, "S", s.str());
    }
    radii(i) = std::sqrt(std::max(lambda, 0.0));
    axes.col(i) = eig.eigenvectors().col(n - 1 - i);
  }
  return Ellipsoid(center, axes, radii);
}

Eigen::MatrixXd Ellipsoid::shape_matrix() const {
  return axes() * radii().array().square().matrix().asDiagonal() * axes().transpose();
}

namespace {

void check_point(const std::string& where, const Ellipsoid& E,
                 const Eigen::Ref<const Eigen::VectorXd>& c, const std::string& name) {
  checks::size(where, name, c, E.dim(), "(the dimension of the ellipsoid)");
  checks::finite(where, name, c);
}

}  // namespace

double support(const Ellipsoid& E, const Eigen::Ref<const Eigen::VectorXd>& c) {
  check_point("support", E, c, "c");
  return c.dot(E.center()) + (E.radii().asDiagonal() * (E.axes().transpose() * c)).norm();
}

Eigen::VectorXd support_point(const Ellipsoid& E, const Eigen::Ref<const Eigen::VectorXd>& c) {
  check_point("support_point", E, c, "c");
  const Eigen::VectorXd w = E.radii().asDiagonal() * (E.axes().transpose() * c);
  const double norm = w.norm();
  if (!(norm > 0)) return E.center();
  return E.center() + E.axes() * (E.radii().asDiagonal() * (w / norm));
}

bool contains(const Ellipsoid& E, const Eigen::Ref<const Eigen::VectorXd>& x, double tolerance) {
  check_point("contains", E, x, "x");
  checks::non_negative("contains", "tolerance", tolerance);
  const Eigen::VectorXd local = E.axes().transpose() * (x - E.center());
  const double largest = E.radii().maxCoeff();
  double sum = 0;
  for (Eigen::Index i = 0; i < E.dim(); ++i) {
    const double r = E.radii()(i);
    if (r > 0) {
      sum += (local(i) / r) * (local(i) / r);
    } else if (std::abs(local(i)) > tolerance * largest) {
      return false;
    }
  }
  return sum <= (1 + tolerance) * (1 + tolerance);
}

Eigen::MatrixXd boundary_points(const Ellipsoid& E, Eigen::Index count) {
  const Eigen::Index n = E.dim();
  if (count < 1 || (n == 1 && count != 2)) {
    std::ostringstream s;
    s << "is " << count << ", expected " << (n == 1 ? "2 in 1-D (the two ends)" : "count >= 1");
    checks::fail("boundary_points", "count", s.str());
  }
  Eigen::MatrixXd unit(n, count);
  if (n == 1) {
    unit << -1, 1;
  } else if (n == 2) {
    for (Eigen::Index j = 0; j < count; ++j) {
      const double a = 2 * M_PI * static_cast<double>(j) / static_cast<double>(count);
      unit.col(j) << std::cos(a), std::sin(a);
    }
  } else if (n == 3) {
    const double golden = M_PI * (3 - std::sqrt(5.0));
    for (Eigen::Index j = 0; j < count; ++j) {
      const double z = 1 - (2 * static_cast<double>(j) + 1) / static_cast<double>(count);
      const double r = std::sqrt(std::max(0.0, 1 - z * z));
      const double a = golden * static_cast<double>(j);
      unit.col(j) << r * std::cos(a), r * std::sin(a), z;
    }
  } else {
    // Box–Muller on mt19937 (whose sequence the standard fixes), so the points are the same on
    // every platform.
    std::mt19937 generator(20261213u);
    const auto uniform = [&] {
      return (static_cast<double>(generator()) + 0.5) / 4294967296.0;
    };
    for (Eigen::Index j = 0; j < count; ++j) {
      do {
        for (Eigen::Index i = 0; i < n; ++i)
          unit(i, j) = std::sqrt(-2 * std::log(uniform())) * std::cos(2 * M_PI * uniform());
      } while (unit.col(j).norm() < 1e-12);
      unit.col(j).normalize();
    }
  }
  return (E.axes() * E.radii().asDiagonal() * unit).colwise() + E.center();
}

}  // namespace capkit

namespace capkit::detail {
namespace {

constexpr Eigen::Index kMaxFixedColumns = 128;

/// The one-sided Jacobi tolerance: rows i, j of W count as orthogonal when
/// |W_i · W_j| <= τ ‖W_i‖ ‖W_j‖, τ = 16 ε (ε = 2.2e-16, so τ = 3.6e-15). Then W Wᵀ = D^½ (I + F) D^½
/// (D = diag ‖W_i‖², |F_ij| <= τ) and its eigenvalues are those of D times factors within
/// [1 − ‖F‖, 1 + ‖F‖] (Ostrowski): each σ_i = ‖W_i‖ within a relative (dim − 1) τ / 2 of W's
/// singular value, however small (Demmel & Veselić 1992); the axes G orthonormal to the same τ.
constexpr double kOrthogonal = 16 * std::numeric_limits<double>::epsilon();

template <int Dim>
using Rows = Eigen::Matrix<double, Dim, Eigen::Dynamic, Eigen::RowMajor, Dim, kMaxFixedColumns>;

/// Modified Gram–Schmidt, twice ("twice is enough"), on the columns of G (nearly orthonormal).
template <int Dim>
void orthonormalise(Eigen::Matrix<double, Dim, Dim>& G) {
  for (int pass = 0; pass < 2; ++pass)
    for (int i = 0; i < Dim; ++i) {
      for (int j = 0; j < i; ++j) G.col(i) -= G.col(j).dot(G.col(i)) * G.col(j);
      G.col(i).normalize();
    }
}

/// The factor of column j of B = A diag(s) (or diag(s)⁻¹; 1 for an empty s).
double column_factor(const Eigen::Ref<const Eigen::VectorXd>& s, ColumnScale scale, Eigen::Index j) {
  return s.size() == 0 ? 1.0 : scale == ColumnScale::times ? s(j) : 1 / s(j);
}

/// One-sided Jacobi on the rows of B = A diag(s) (Dim × k): plane rotations G from the left make
/// the rows of W = Gᵀ B orthogonal; then B = G W = G diag(σ) V with σ the row norms of W. G starts
/// as the closed-form eigenvectors of B Bᵀ (computeDirect), made orthonormal to τ where they are
/// not (computeDirect's vectors are orthogonal only to ~1e-12 … 1e-9 at nearly repeated or widely
/// spread eigenvalues). W's rows are then usually orthogonal to τ at once: the test of W Wᵀ is the
/// certificate, and nothing is rotated. Otherwise (a nearly singular B, whose small σ the
/// eigenvalues of B Bᵀ give only to ~1e-8 σ_max; a B Bᵀ that overflowed) sweeps of rotations bring
/// W's rows there. B and W are row-major, in storage of Cols columns (k <= Cols = 8: fixed size,
/// the columns past k zero, which changes neither B Bᵀ nor W Wᵀ, and every product unrolled and
/// vectorised) or of k columns (Cols = Dynamic, k <= kMaxFixedColumns); never on the heap. G and σ
/// are written to out's axes and radii (out of dimension Dim).
template <int Dim, int Cols>
bool jacobi_axes_radii(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& s,
                       ColumnScale scale, Ellipsoid& out) {
  using Square = Eigen::Matrix<double, Dim, Dim>;
  using Block = std::conditional_t<Cols == Eigen::Dynamic, Rows<Dim>, Eigen::Matrix<double, Dim, Cols, Eigen::RowMajor>>;
  const Eigen::Index k = A.cols();
  Block B(Dim, Cols == Eigen::Dynamic ? k : Cols);
  double largest = 0;
  bool finite = true;  // |x| <= max is false for NaN and ±Inf
  if constexpr (Cols != Eigen::Dynamic) {
    B.setZero();  // the padding columns
    if (s.size() == 0) {
      for (Eigen::Index j = 0; j < k; ++j) B.col(j) = A.col(j).template head<Dim>();
    } else if (scale == ColumnScale::times) {
      for (Eigen::Index j = 0; j < k; ++j) B.col(j) = s(j) * A.col(j).template head<Dim>();
    } else {
      for (Eigen::Index j = 0; j < k; ++j) B.col(j) = (1 / s(j)) * A.col(j).template head<Dim>();
    }
    largest = B.cwiseAbs().template maxCoeff<Eigen::PropagateNaN>();  // vectorised, NaN propagated
    finite = largest <= std::numeric_limits<double>::max();
  } else {
    for (Eigen::Index j = 0; j < k; ++j) {
      const double f = column_factor(s, scale, j);
      for (int i = 0; i < Dim; ++i) {
        const double x = std::abs(B(i, j) = f * A(i, j));
        finite = finite && x <= std::numeric_limits<double>::max();
        largest = std::max(largest, x);
      }
    }
  }
  // Far from 1, B Bᵀ and the rotations' squared norms under- or overflow: work on B / 2^k (exact)
  // and scale the radii back.
  const double power = finite ? unit_power_of_two(largest) : 1.0;
  if (power != 1) B /= power;
  Square S;  // B Bᵀ: the upper triangle's dot products of rows, mirrored
  for (int i = 0; i < Dim; ++i)
    for (int j = i; j < Dim; ++j) S(i, j) = S(j, i) = B.row(i).dot(B.row(j));
  Eigen::SelfAdjointEigenSolver<Square> eigen;
  eigen.computeDirect(S);
  Square G = eigen.eigenvectors();
  if (!G.allFinite()) {
    G.setIdentity();  // B Bᵀ overflowed: start from the rows themselves
  } else {
    double error = 0;  // max |GᵀG − I| over the upper triangle
    for (int i = 0; i < Dim; ++i)
      for (int j = i; j < Dim; ++j) error = std::max(error, std::abs(G.col(i).dot(G.col(j)) - (i == j ? 1.0 : 0.0)));
    if (error > kOrthogonal) orthonormalise(G);
  }
  Block W(Dim, B.cols());
  W.noalias() = G.transpose().lazyProduct(B);
  Square P;  // W Wᵀ, likewise
  for (int i = 0; i < Dim; ++i)
    for (int j = i; j < Dim; ++j) P(i, j) = P(j, i) = W.row(i).dot(W.row(j));
  Eigen::Matrix<double, Dim, 1> a = P.diagonal();  // ‖W_i‖²
  const auto orthogonal = [](double c, double a_i, double a_j) {  // |c| <= τ √(a_i a_j)
    return !(c * c > kOrthogonal * kOrthogonal * a_i * a_j);
  };
  bool certified = true;
  for (int i = 0; i + 1 < Dim; ++i)
    for (int j = i + 1; j < Dim; ++j) certified = certified && orthogonal(P(i, j), a(i), a(j));
  if (!certified) {
    for (int sweep = 0; sweep < 30; ++sweep) {
      bool rotated = false;
      for (int i = 0; i + 1 < Dim; ++i)
        for (int j = i + 1; j < Dim; ++j) {
          const double c = W.row(i).dot(W.row(j));
          if (orthogonal(c, a(i), a(j))) continue;
          rotated = true;
          // tan θ = t, the smaller root of t² + 2ζt − 1 = 0: rows i, j orthogonal after the rotation
          const double zeta = (a(j) - a(i)) / (2 * c);
          const double t = (zeta >= 0 ? 1.0 : -1.0) / (std::abs(zeta) + std::sqrt(1 + zeta * zeta));
          const double cs = 1 / std::sqrt(1 + t * t), sn = cs * t;
          for (Eigen::Index m = 0; m < W.cols(); ++m) {
            const double x = W(i, m), y = W(j, m);
            W(i, m) = cs * x - sn * y;
            W(j, m) = sn * x + cs * y;
          }
          for (int m = 0; m < Dim; ++m) {
            const double x = G(m, i), y = G(m, j);
            G(m, i) = cs * x - sn * y;
            G(m, j) = sn * x + cs * y;
          }
          a(i) = W.row(i).squaredNorm();
          a(j) = W.row(j).squaredNorm();
        }
      if (!rotated) break;
    }
  }
  // decreasing radii: the order by insertion (Dim <= 3 entries), then the square roots, which
  // do not wait on one another
  int order[Dim];
  for (int i = 0; i < Dim; ++i) {
    int j = i;
    for (; j > 0 && a(order[j - 1]) < a(i); --j) order[j] = order[j - 1];
    order[j] = i;
  }
  EllipsoidAccess::MatrixMap<Dim> axes = EllipsoidAccess::axes<Dim>(out);  // fixed size: no call to memcpy
  EllipsoidAccess::VectorMap<Dim> radii = EllipsoidAccess::radii<Dim>(out);
  for (int i = 0; i < Dim; ++i) {
    radii(i) = power * std::sqrt(a(order[i]));
    axes.col(i) = G.col(order[i]);
  }
  return finite;
}

/// B = A diag(s) / power (power a power of two: exact).
void scaled_columns(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& s,
                    ColumnScale scale, double power, Eigen::MatrixXd& B) {
  for (Eigen::Index j = 0; j < A.cols(); ++j) B.col(j) = (column_factor(s, scale, j) / power) * A.col(j);
}

/// max |A diag(s)|, in one pass; NaN when an entry is NaN.
double largest_scaled_entry(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& s,
                            ColumnScale scale) {
  double largest = 0;
  for (Eigen::Index j = 0; j < A.cols(); ++j) {
    const double x = std::abs(column_factor(s, scale, j)) * A.col(j).cwiseAbs().maxCoeff<Eigen::PropagateNaN>();
    if (std::isnan(x)) return x;
    largest = std::max(largest, x);
  }
  return largest;
}

}  // namespace

bool image_of_unit_ball(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& s,
                        ColumnScale scale, Ellipsoid& out) {
  const Eigen::Index dim = A.rows(), k = A.cols();
  EllipsoidAccess::set_dim(out, dim);
  if (k <= 8 && dim == 3) return jacobi_axes_radii<3, 8>(A, s, scale, out);  // an arm's J
  if (k <= 8 && dim == 2) return jacobi_axes_radii<2, 8>(A, s, scale, out);
  if (k <= kMaxFixedColumns && dim == 3) return jacobi_axes_radii<3, Eigen::Dynamic>(A, s, scale, out);
  if (k <= kMaxFixedColumns && dim == 2) return jacobi_axes_radii<2, Eigen::Dynamic>(A, s, scale, out);
  EllipsoidAccess::Matrix axes = EllipsoidAccess::axes(out);
  EllipsoidAccess::Vector radii = EllipsoidAccess::radii(out);
  // Far from 1, B Bᵀ and the squared norms under- or overflow: work on B / 2^k (exact) and scale
  // the radii back.
  const double largest = A.size() > 0 ? largest_scaled_entry(A, s, scale) : 0.0;
  const bool finite = largest <= std::numeric_limits<double>::max();
  const double power = unit_power_of_two(largest);
  if (dim == 1) {  // a segment: U = [1], σ = ‖B‖
    double sum = 0;
    for (Eigen::Index j = 0; j < k; ++j) {
      const double b = (column_factor(s, scale, j) / power) * A(0, j);
      sum += b * b;
    }
    axes.setOnes();
    radii.setConstant(std::sqrt(sum) * power);
    return finite;
  }
  Eigen::MatrixXd B(dim, k);
  scaled_columns(A, s, scale, power, B);
  if (!finite) {  // JacobiSVD does not take non-finite entries: radii NaN, the caller reports
    axes.setIdentity();
    radii.setConstant(std::numeric_limits<double>::quiet_NaN());
    return false;
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(B, Eigen::ComputeFullU);
  radii.setZero();
  radii.head(svd.singularValues().size()) = power * svd.singularValues();
  axes = svd.matrixU();
  return true;
}

void reset_to_origin(Ellipsoid& out) {
  EllipsoidAccess::center(out).setZero();
  EllipsoidAccess::axes(out).setIdentity();
  EllipsoidAccess::radii(out).setZero();
}

void centre_at_origin(const std::string& where, Ellipsoid& out) {
  EllipsoidAccess::Vector center = EllipsoidAccess::center(out);
  std::fill_n(center.data(), center.size(), 0.0);  // one memset (Eigen's setZero: two, its packets and tail)
  if (!EllipsoidAccess::radii(out).allFinite()) {
    reset_to_origin(out);  // a valid Ellipsoid under the exception
    throw SolverError(where + ": the ellipsoid's radii overflowed (the inputs' scale is too large)");
  }
}

}  // namespace capkit::detail
