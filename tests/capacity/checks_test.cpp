#include "capkit/capacity/checks.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "error_message.hpp"

namespace capkit {
namespace {

using capkit::testing::message_of;

TEST(Checks, BoundsNameTheArgumentAndNeverSwap) {
  Eigen::VectorXd lo(3), hi(3);
  lo << -1, 0, 2;
  hi << 1, 0, 1;
  EXPECT_EQ(message_of([&] { checks::bounds("f", "F_min", lo, "F_max", hi); }),
            "f: argument 'F_max' is 1 at index 2, below 'F_min' = 2; expected F_min <= F_max "
            "(limits are never swapped)");
  hi(2) = 2;
  EXPECT_NO_THROW(checks::bounds("f", "F_min", lo, "F_max", hi));  // zero-width limits are valid
  // With a size: each vector's size first (the minimum's, then the maximum's), then the order.
  EXPECT_EQ(message_of([&] { checks::bounds("f", "F_min", lo, "F_max", hi, 4, "(the columns of N)"); }),
            "f: argument 'F_min' has size 3, expected 4 (the columns of N)");
  EXPECT_EQ(message_of([&] { checks::bounds("f", "F_min", lo, "F_max", hi.head(2), 3, "(the columns of N)"); }),
            "f: argument 'F_max' has size 2, expected 3 (the columns of N)");
  hi(2) = 1;
  EXPECT_EQ(message_of([&] { checks::bounds("f", "F_min", lo, "F_max", hi, 3, "(the columns of N)"); }),
            "f: argument 'F_max' is 1 at index 2, below 'F_min' = 2; expected F_min <= F_max "
            "(limits are never swapped)");
}

TEST(Checks, RotationsAreOrthonormalWithDeterminantOne) {
  const Eigen::Matrix3d R = (Eigen::Matrix3d() << 0, -1, 0, 1, 0, 0, 0, 0, 1).finished();  // 90° about z
  EXPECT_NO_THROW(checks::rotation("r", "R", R));
  const std::string expected = "r: argument 'R' is not a rotation matrix (orthonormal, determinant +1)";
  EXPECT_EQ(message_of([&] { checks::rotation("r", "R", 2 * R); }), expected);
  EXPECT_EQ(message_of([&] { checks::rotation("r", "R", -R); }), expected);  // a reflection
  EXPECT_EQ(message_of([&] { checks::rotation("r", "R", Eigen::Matrix2d::Identity()); }),
            "r: argument 'R' is 2x2, expected 3x3");
  Eigen::Matrix3d bad = R;
  bad(0, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(message_of([&] { checks::rotation("r", "R", bad); }),
            "r: argument 'R' has a non-finite entry nan at (0, 0), expected finite numbers");
}

TEST(Checks, NonFiniteEntriesAreLocated) {
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(2, 3);
  m(1, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(message_of([&] { checks::finite("g", "J", m); }),
            "g: argument 'J' has a non-finite entry nan at (1, 2), expected finite numbers");
  m(1, 2) = -std::numeric_limits<double>::infinity();
  EXPECT_NE(message_of([&] { checks::finite("g", "J", m); }).find("-inf at (1, 2)"),
            std::string::npos);
}

TEST(Checks, ShapesAndSizes) {
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(2, 3);
  EXPECT_EQ(message_of([&] { checks::shape("h", "N", m, 3, 3, "(n x L)"); }),
            "h: argument 'N' is 2x3, expected 3x3 (n x L)");
  EXPECT_EQ(message_of([&] { checks::size("h", "q", Eigen::VectorXd::Zero(4), 5); }),
            "h: argument 'q' has size 4, expected 5");
  EXPECT_EQ(message_of([&] { checks::size("h", "q", m, 5); }),
            "h: argument 'q' is 2x3, expected a vector of size 5");
  EXPECT_EQ(message_of([&] { checks::bounds("h", "a", Eigen::VectorXd::Zero(2), "b",
                                            Eigen::VectorXd::Zero(3)); }),
            "h: argument 'b' has size 3, expected 2 (the size of 'a')");
}

TEST(Checks, NonNegativeScalars) {
  EXPECT_NO_THROW(checks::non_negative("t", "tolerance", 0.0));
  EXPECT_EQ(message_of([&] { checks::non_negative("t", "tolerance", 0.0, true); }),
            "t: argument 'tolerance' is 0, expected a finite number > 0");
  EXPECT_EQ(message_of([&] { checks::non_negative("t", "tolerance", -1.0); }),
            "t: argument 'tolerance' is -1, expected a finite number >= 0");
}

TEST(Checks, InertiaIsSymmetricPositiveDefiniteWithinRelativeTolerances) {
  const Eigen::Matrix3d M = (Eigen::Matrix3d() << 2, 0.5, 0, 0.5, 1, 0.1, 0, 0.1, 3).finished();
  EXPECT_NO_THROW(checks::inertia("f", "M", M, 3));
  EXPECT_NO_THROW(checks::inertia("f", "M", 1e-6 * M, 3));  // relative: the scale does not matter
  Eigen::Matrix3d nearly = M;
  nearly(0, 1) += 1e-10 * 3;  // within 1e-9 of max |M| = 3
  EXPECT_NO_THROW(checks::inertia("f", "M", nearly, 3));
  Eigen::Matrix3d skewed = M;
  skewed(2, 1) = 0.2;
  EXPECT_EQ(message_of([&] { checks::inertia("f", "Mq", skewed, 3); }),
            "f: argument 'Mq' is not symmetric (Mq(1, 2) = 0.1, Mq(2, 1) = 0.2), expected a "
            "symmetric positive definite inertia");
  EXPECT_EQ(message_of([&] { checks::inertia("f", "M", -M, 3); })
                .rfind("f: argument 'M' is not positive definite (eigenvalues from -3.", 0),
            0u);
  // Semi-definite (eigenvalue 0), and definite but beyond 1e12 in condition: both rejected.
  const Eigen::Matrix2d flat = (Eigen::Matrix2d() << 1, 1, 1, 1).finished();
  EXPECT_EQ(message_of([&] { checks::inertia("f", "M", flat, 2); }).rfind(
                "f: argument 'M' is not positive definite (eigenvalues from ", 0),
            0u);
  EXPECT_EQ(message_of([&] { checks::inertia("f", "M", Eigen::Matrix2d(Eigen::Vector2d(1, 1e-13).asDiagonal()), 2); }),
            "f: argument 'M' is not positive definite (eigenvalues from 1e-13 to 1), expected a "
            "symmetric positive definite inertia");
  EXPECT_NO_THROW(checks::inertia("f", "M", Eigen::Matrix2d(Eigen::Vector2d(1, 1e-11).asDiagonal()), 2));
  EXPECT_EQ(message_of([&] { checks::inertia("f", "M", Eigen::Matrix2d::Zero(), 2); }),
            "f: argument 'M' is not positive definite (eigenvalues from 0 to 0), expected a "
            "symmetric positive definite inertia");
  EXPECT_EQ(message_of([&] { checks::inertia("f", "M", M, 4); }),
            "f: argument 'M' is 3x3, expected 4x4 (the joint-space inertia, n x n)");
  Eigen::Matrix3d bad = M;
  bad(1, 1) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(message_of([&] { checks::inertia("f", "M", bad, 3); }),
            "f: argument 'M' has a non-finite entry inf at (1, 1), expected finite numbers");
}

}  // namespace
}  // namespace capkit
