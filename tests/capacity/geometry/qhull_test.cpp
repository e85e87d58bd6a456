// The Qhull wrapper (capacity/src/geometry/qhull.hpp, private) on degenerate input: Qhull's own
// text (its "While executing" block, its request to mail qhull_bug@qhull.org) stays out of the
// one-line message and is kept whole in SolverError::detail().
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <string>

#include "capkit/capacity/errors.hpp"
#include "geometry/qhull.hpp"

namespace {

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

capkit::SolverError failure(const Eigen::MatrixXd& points) {
  try {
    const capkit::detail::Qhull hull("test", points, "Pp C-1e-09");
  } catch (const capkit::SolverError& e) {
    return e;
  }
  ADD_FAILURE() << "Qhull built a hull of degenerate points";
  return capkit::SolverError("");
}

TEST(Qhull, FlatPointsGiveAOneLineMessageAndTheWholeTextInTheDetail) {
  Eigen::MatrixXd points(3, 5);  // five points in the plane z = 0.5
  points << 0, 1, 0, 1, 0.5,  //
      0, 0, 1, 1, 0.5,        //
      0.5, 0.5, 0.5, 0.5, 0.5;
  const capkit::SolverError e = failure(points);
  const std::string message = e.what();
  EXPECT_EQ(message.rfind("test: Qhull could not build the hull: QH", 0), 0u) << message;
  EXPECT_TRUE(contains(message, "(5 points: they span no full-dimensional volume (2 of 3 dimensions); their widths 1, 1, 0)"))
      << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_FALSE(contains(message, "While executing")) << message;
  EXPECT_FALSE(contains(message, "qhull_bug@qhull.org")) << message;
  EXPECT_TRUE(contains(e.detail(), "While executing")) << e.detail();
  EXPECT_TRUE(contains(e.detail(), "'qhull Pp C-1e-09'")) << e.detail();
}

TEST(Qhull, PointsOfNoWidthAreSaidToSpanNothing) {
  const capkit::SolverError e = failure(Eigen::MatrixXd::Ones(3, 6));
  EXPECT_TRUE(contains(e.what(), "(6 points: they span no full-dimensional volume (0 of 3 dimensions); their widths 0, 0, 0)"))
      << e.what();
  EXPECT_FALSE(contains(e.what(), "qhull_bug@qhull.org")) << e.what();
  EXPECT_FALSE(e.detail().empty());
}

}  // namespace
