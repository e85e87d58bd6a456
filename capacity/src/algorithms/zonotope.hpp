#pragma once
// Building blocks shared by the zonotope (HPSM) and polytope-section (VEPOLI²) algorithms.
#include <Eigen/Core>
#include <cstdint>
#include <algorithm>
#include <functional>
#include <vector>

namespace capkit::detail {

/// The argument checks HPSM and VEPOLI² share, naming `where`: `matrix` (argument `name`) has at
/// least one row and one column and is finite; the limits `min_name` <= `max_name` have `count`
/// entries (`count_note` says which); `tolerance` (options.tolerance) is in (0, 1e-2).
/// @throws InvalidArgument naming the argument.
void check_matrix_and_limits(const char* where, const char* name,
                             const Eigen::Ref<const Eigen::MatrixXd>& matrix, const char* min_name,
                             const Eigen::Ref<const Eigen::VectorXd>& min, const char* max_name,
                             const Eigen::Ref<const Eigen::VectorXd>& max, Eigen::Index count,
                             const char* count_note, double tolerance);

/// C(n, k), saturating at INT64_MAX.
std::int64_t binomial(std::int64_t n, std::int64_t k);

/// The vertices of the planar zonotope Σ_j [−1, 1] h_j (h 2 × q, pairwise non-parallel, non-zero),
/// counter-clockwise: generator j is flipped (flip[j] = −1) into the upper half-plane, `order` sorts
/// the flipped generators by angle; vertex v ∈ [0, 2q) has sign(v, t) on generator order[t].
struct Walk {
  std::vector<int> order;
  std::vector<int> flip;
  [[nodiscard]] int sign(Eigen::Index vertex, Eigen::Index position) const {
    const Eigen::Index q = static_cast<Eigen::Index>(order.size());
    const int canonical = vertex <= q ? (position < vertex ? 1 : -1) : (position < vertex - q ? -1 : 1);
    return canonical * flip[order[position]];
  }
};
/// Fills `w` (its vectors are reused: no allocation once they are large enough).
void walk_polygon(const Eigen::Ref<const Eigen::Matrix2Xd>& h, Walk& w);

/// The generalised cross product n (k) of the k − 1 columns of A (k × (k−1)): orthogonal to all of
/// them, zero when they are dependent.
void generalized_cross(const Eigen::Ref<const Eigen::MatrixXd>& A, Eigen::Ref<Eigen::VectorXd> n);

/// An orthonormal basis (e1, e2) of the plane n^⊥ (n unit, 3-D) with e1 × e2 = n.
[[nodiscard]] Eigen::Matrix<double, 3, 2> facet_basis_3d(const Eigen::Vector3d& n);

/// An orthonormal basis (k × (k−1)) of the hyperplane n^⊥ (n unit); in 3-D facet_basis_3d.
[[nodiscard]] Eigen::MatrixXd facet_basis(const Eigen::VectorXd& n);

/// Calls facet(n, p, in_plane) once for each facet pair ±n of the full-dimensional zonotope
/// Σ [−1, 1] G_i (G k × m, k >= 2, columns non-zero and pairwise non-parallel): n unit, p = Gᵀn,
/// in_plane the ascending indices of the generators orthogonal to n (|p_i| <= tolerance·|G_i|).
void for_each_facet(const Eigen::Ref<const Eigen::MatrixXd>& G, double tolerance,
                    const std::function<void(const Eigen::VectorXd& normal,
                                             const Eigen::VectorXd& projections,
                                             const std::vector<int>& in_plane)>& facet);

/// The sign vectors (±1 per generator) of all vertices of Σ [−1, 1] G_i (G k × q, spanning R^k,
/// columns non-zero and pairwise non-parallel), each once.
[[nodiscard]] std::vector<std::vector<signed char>> zonotope_sign_vectors(
    const Eigen::Ref<const Eigen::MatrixXd>& G, double tolerance);

/// Bit-vector keys (e.g. sign vectors, bit i set for s_i = +1) → dense indices 0, 1, ...; open
/// addressing, no allocation per lookup.
class BitKeyTable {
 public:
  /// For keys of `bits` bits, with room for `expected` keys before the slots grow.
  explicit BitKeyTable(Eigen::Index bits, Eigen::Index expected = 512) { reset(bits, expected); }
  /// Empties the table for keys of `bits` bits, keeping its storage (slots for at least `expected`
  /// keys): a table reused from call to call allocates nothing once it has seen its largest size.
  void reset(Eigen::Index bits, Eigen::Index expected) {
    words_ = std::max<Eigen::Index>(1, (bits + 63) / 64);
    keys_.clear();
    std::size_t slots = 16;
    while (slots < 2 * static_cast<std::size_t>(std::max<Eigen::Index>(expected, 1))) slots *= 2;
    slots_.assign(std::max(slots, slots_.size()), -1);
  }
  Eigen::Index words() const { return words_; }
  Eigen::Index size() const { return static_cast<Eigen::Index>(keys_.size()) / words_; }
  const std::uint64_t* key(Eigen::Index i) const { return &keys_[i * words_]; }
  /// Index of `key`, inserting it when new (`inserted` tells).
  Eigen::Index insert(const std::uint64_t* k, bool& inserted) {
    if (2 * (size() + 1) > static_cast<Eigen::Index>(slots_.size())) grow();
    std::size_t slot = hash(k) & (slots_.size() - 1);
    for (;; slot = (slot + 1) & (slots_.size() - 1)) {
      const std::int64_t i = slots_[slot];
      if (i < 0) break;
      if (same_key(k, key(i))) {
        inserted = false;
        return i;
      }
    }
    const Eigen::Index index = size();
    slots_[slot] = index;
    keys_.insert(keys_.end(), k, k + words_);
    inserted = true;
    return index;
  }

 private:
  bool same_key(const std::uint64_t* a, const std::uint64_t* b) const {  // (std::equal calls memcmp)
    for (Eigen::Index w = 0; w < words_; ++w)
      if (a[w] != b[w]) return false;
    return true;
  }
  std::size_t hash(const std::uint64_t* k) const {
    std::uint64_t h = 0x9E3779B97F4A7C15ull;
    for (Eigen::Index w = 0; w < words_; ++w) {
      h ^= k[w] + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
      h *= 0xBF58476D1CE4E5B9ull;
      h ^= h >> 31;
    }
    return static_cast<std::size_t>(h);
  }
  void grow() {
    std::vector<std::int64_t> old(slots_.size() * 2, -1);
    slots_.swap(old);
    for (Eigen::Index i = 0; i < size(); ++i) {
      std::size_t slot = hash(key(i)) & (slots_.size() - 1);
      while (slots_[slot] >= 0) slot = (slot + 1) & (slots_.size() - 1);
      slots_[slot] = i;
    }
  }
  Eigen::Index words_;
  std::vector<std::uint64_t> keys_;
  std::vector<std::int64_t> slots_;
};

inline void set_bit(std::uint64_t* key, Eigen::Index i, bool on) {
  const std::uint64_t mask = std::uint64_t{1} << (i % 64);
  if (on)
    key[i / 64] |= mask;
  else
    key[i / 64] &= ~mask;
}
inline bool get_bit(const std::uint64_t* key, Eigen::Index i) { return (key[i / 64] >> (i % 64)) & 1u; }


/// Dimension of the affine hull of the columns of P (k × n), relative to their spread: the number
/// of orthogonal directions needed until every point lies within tolerance · spread of the affine
/// span of the centroid and those directions (spread = the largest distance to the centroid).
[[nodiscard]] Eigen::Index affine_rank(const Eigen::Ref<const Eigen::MatrixXd>& P, double tolerance);
/// The same, working in `scratch` (resized as needed; reused across calls, it allocates nothing once
/// large enough); with `enough`, min(rank, enough) (it stops at `enough` directions).
[[nodiscard]] Eigen::Index affine_rank(const Eigen::Ref<const Eigen::MatrixXd>& P, double tolerance,
                                       Eigen::MatrixXd& scratch, Eigen::Index enough = Eigen::Dynamic);

}  // namespace capkit::detail
