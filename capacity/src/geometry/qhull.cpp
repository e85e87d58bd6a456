#include "geometry/qhull.hpp"

#include "capkit/capacity/errors.hpp"
#include "capkit/capacity/numerical_rank.hpp"

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

#include <Eigen/SVD>
#include <cassert>
#include <csetjmp>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace capkit::detail {
namespace {

/// Qhull's messages go to a memory stream, never to stdout/stderr.
class CapturedStream {
 public:
  CapturedStream() : file_(open_memstream(&buffer_, &size_)) {}
  ~CapturedStream() {
    if (file_) std::fclose(file_);
    std::free(buffer_);
  }
  CapturedStream(const CapturedStream&) = delete;
  CapturedStream& operator=(const CapturedStream&) = delete;
  FILE* file() const { return file_; }
  std::string text() {
    if (!file_) return "";
    std::fflush(file_);
    std::string text(buffer_, size_);
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    return text;
  }

 private:
  char* buffer_ = nullptr;
  std::size_t size_ = 0;
  FILE* file_ = nullptr;
};

/// qh_addpoint in the setjmp frame Qhull's error handling needs (no C++ objects in this frame).
/// Returns 1 if the point was added, 0 if it is inside the hull (or coplanar), -1 on a Qhull error.
int add_point_c(qhT* qh, pointT* point) {
  const int exitcode = setjmp(qh->errexit);
  if (exitcode != 0) {
    qh->NOerrexit = True;
    return -1;
  }
  qh->NOerrexit = False;
  boolT isoutside = False;
  realT bestdist = 0;
  facetT* facet = qh_findbestfacet(qh, point, !qh_ALL, &bestdist, &isoutside);
  int added = 0;
  if (isoutside) added = qh_addpoint(qh, point, facet, False) ? 1 : -1;
  qh->NOerrexit = True;
  return added;
}

// The gist of Qhull's messages: its first line up to the first sentence's end, e.g. "QH6421 qhull
// internal error (qh_maxsimplex): qh.MAXwidth required for qh_maxsimplex" (the rest — "While
// executing", the options, the request to mail qhull_bug@qhull.org — is for the detail).
std::string gist(const std::string& text) {
  std::string line = text.substr(0, text.find('\n'));
  if (const std::size_t end = line.find(". "); end != std::string::npos) line.resize(end);
  while (!line.empty() && (line.back() == '.' || line.back() == ' ')) line.pop_back();
  constexpr std::size_t kLongest = 160;
  if (line.size() > kLongest) line = line.substr(0, kLongest) + "...";
  return line.empty() ? "no message" : line;
}

// What the points (k × n, column-major) span, in words: their count, whether they span a
// full-dimensional volume, their widths along the coordinates.
std::string span(const std::vector<coordT>& coordinates, int k) {
  const auto n = static_cast<Eigen::Index>(coordinates.size()) / k;
  const Eigen::Map<const Eigen::MatrixXd> P(coordinates.data(), k, n);
  std::ostringstream s;
  s.precision(3);
  s << n << " points";
  if (n == 0) return s.str();
  const Eigen::VectorXd widths = P.rowwise().maxCoeff() - P.rowwise().minCoeff();
  if (!P.allFinite()) {
    s << ", not all finite";
  } else {
    const Eigen::MatrixXd centred = P.colwise() - P.rowwise().mean();
    const Eigen::VectorXd sigma = Eigen::JacobiSVD<Eigen::MatrixXd>(centred).singularValues();
    const Eigen::Index rank = numerical_rank(sigma);
    if (rank < k)
      s << ": they span no full-dimensional volume (" << rank << " of " << k << " dimensions)";
    else
      s << ", spanning " << k << " dimensions (smallest/largest singular value " << sigma(k - 1) / sigma(0) << ")";
  }
  s << "; their widths";
  for (Eigen::Index i = 0; i < widths.size(); ++i) s << (i ? ", " : " ") << widths(i);
  return s.str();
}

}  // namespace

struct Qhull::State {
  std::string where;
  std::string command;
  int k = 0;
  std::vector<coordT> initial;                    // Qhull points into it: never resized
  // The added points, k coordinates and the point's number each, in blocks that never move
  // (Qhull points into them): one allocation per kBlock points.
  static constexpr int kBlock = 64;
  std::vector<std::unique_ptr<coordT[]>> blocks;
  int added = 0;
  CapturedStream messages;
  qhT qh{};
  bool started = false;
  std::vector<int> positions;  // facet_neighbours()' workspace

  int number(const coordT* point) const {
    const coordT* first = initial.data();
    if (point >= first && point < first + initial.size())
      return static_cast<int>((point - first) / k);
    return static_cast<int>(point[k]);
  }
  [[noreturn]] void fail(const char* what, int exitcode) {
    const std::string text = messages.text();
    const bool adding = started && added > 0;
    throw SolverError(where + ": Qhull could not " + what + ": " + gist(text) + " (" +
                          (adding ? "the hull was built from " : "") + span(initial, k) + ")",
                      "Qhull exit code " + std::to_string(exitcode) + ", '" + command + "':\n" + text);
  }
};

Qhull::Qhull(std::string where, const Eigen::Ref<const Eigen::MatrixXd>& points,
             const std::string& options)
    : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.where = std::move(where);
  s.command = "qhull " + options;
  s.k = static_cast<int>(points.rows());
  assert(s.k >= 2);
  const auto n = static_cast<int>(points.cols());
  s.initial.resize(static_cast<std::size_t>(s.k) * static_cast<std::size_t>(n));
  Eigen::Map<Eigen::MatrixXd>(s.initial.data(), s.k, n) = points;
  if (!s.messages.file())
    throw SolverError(s.where + ": cannot open a memory stream for Qhull's messages");
  qh_zero(&s.qh, s.messages.file());
  const int exitcode = qh_new_qhull(&s.qh, s.k, n, s.initial.data(), False, s.command.data(),
                                    nullptr, s.messages.file());
  s.started = true;
  if (exitcode != 0) s.fail("build the hull", exitcode);
}

Qhull::~Qhull() {
  if (!state_->started) return;
  qhT* qh = &state_->qh;
  qh_freeqhull(qh, !qh_ALL);
  int long_count = 0, long_bytes = 0;
  qh_memfreeshort(qh, &long_count, &long_bytes);
}

int Qhull::dimension() const { return state_->k; }

int Qhull::num_points() const {
  const State& s = *state_;
  return static_cast<int>(s.initial.size()) / s.k + s.added;
}

bool Qhull::add(const double* point) {
  State& s = *state_;
  const int number = num_points();
  const auto stride = static_cast<std::size_t>(s.k) + 1;
  if (s.added % State::kBlock == 0)
    s.blocks.push_back(std::make_unique<coordT[]>(State::kBlock * stride));
  coordT* stored = s.blocks.back().get() + static_cast<std::size_t>(s.added % State::kBlock) * stride;
  ++s.added;
  for (int i = 0; i < s.k; ++i) stored[i] = point[i];
  stored[s.k] = number;  // Qhull reads only the k coordinates before it
  const int status = add_point_c(&s.qh, stored);
  if (status < 0) s.fail("add a point to the hull", status);
  return status == 1;
}

void Qhull::facets(std::vector<Facet>& out) const {
  const State& s = *state_;
  out.clear();
  facetT* facet = nullptr;
  FORALLfacet_(s.qh.facet_list) {
    if (facet->visible) continue;
    out.push_back(Facet{facet->id, facet->normal, facet->offset,
                        s.number(SETfirstt_(facet->vertices, vertexT)->point)});
  }
}

void Qhull::facet_neighbours(std::vector<int>& first, std::vector<int>& neighbours) const {
  State& s = *state_;
  const qhT* qh = &s.qh;
  s.positions.assign(qh->facet_id, -1);  // by facet id (ids only grow: qh->facet_id is the next)
  int count = 0;
  facetT* facet = nullptr;
  FORALLfacet_(qh->facet_list) {
    if (!facet->visible) s.positions[facet->id] = count++;
  }
  first.clear();
  neighbours.clear();
  facetT* neighbor = nullptr;
  facetT** neighborp = nullptr;
  FORALLfacet_(qh->facet_list) {
    if (facet->visible) continue;
    first.push_back(static_cast<int>(neighbours.size()));
    FOREACHneighbor_(facet) {
      if (!neighbor->visible) neighbours.push_back(s.positions[neighbor->id]);
    }
  }
  first.push_back(static_cast<int>(neighbours.size()));
}

std::vector<std::vector<int>> Qhull::facet_vertices(bool ordered) const {
  State& s = *state_;
  assert(!ordered || s.k == 3);
  qhT* qh = &s.qh;
  std::vector<std::vector<int>> out;
  out.reserve(static_cast<std::size_t>(qh->num_facets));
  facetT* facet = nullptr;
  vertexT* vertex = nullptr;
  vertexT** vertexp = nullptr;
  FORALLfacet_(qh->facet_list) {
    if (facet->visible) continue;
    std::vector<int> ids;
    if (ordered) {
      setT* ring = qh_facet3vertex(qh, facet);
      FOREACHvertex_(ring) ids.push_back(s.number(vertex->point));
      qh_settempfree(qh, &ring);
    } else {
      FOREACHvertex_(facet->vertices) ids.push_back(s.number(vertex->point));
    }
    out.push_back(std::move(ids));
  }
  return out;
}

std::vector<int> Qhull::vertices() const {
  const State& s = *state_;
  std::vector<int> out;
  vertexT* vertex = nullptr;
  FORALLvertex_(s.qh.vertex_list) out.push_back(s.number(vertex->point));
  return out;
}

double Qhull::volume() {
  qhT* qh = &state_->qh;
  qh_getarea(qh, qh->facet_list);
  return qh->totvol;
}

}  // namespace capkit::detail
