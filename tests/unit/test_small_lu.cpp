//! Unit tests of the small dense solver (src/fdyn/math/small_lu.hpp).
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

#include "fdyn/math/small_lu.hpp"
#include "../support/test_util.hpp"

namespace fdyn {
namespace {

using test::Uniform;

// Reference: Eigen's PartialPivLU, whose steps lu_solve follows, multiplying by the pivots'
// reciprocals where Eigen divides: over random well- and badly-scaled 6x6 and 3x3 systems the two
// solutions agree to 16 N eps times the condition number kappa_inf = |A|_inf |A^-1|_inf (the
// forward-error bound of two backward-stable solves differing by one rounding per operation), and
// the residual of the solution is at round-off (1e-12 relative) as a check of the solve itself.
template <int N>
void check_against_eigen(int trials) {
  using M = Eigen::Matrix<double, N, N>;
  using V = Eigen::Matrix<double, N, 1>;
  Uniform uni{777};
  for (int t = 0; t < trials; ++t) {
    M A;
    V b;
    const double scale = t % 2 ? 1e4 : 1.0;
    for (int r = 0; r < N; ++r) {
      b(r) = 100.0 * uni();
      for (int c = 0; c < N; ++c) A(r, c) = scale * uni() + (r == c ? (t % 3) * 5.0 : 0.0);
    }
    const V x = lu_solve<N>(A, b), ref = A.partialPivLu().solve(b);
    const double kappa = A.cwiseAbs().rowwise().sum().maxCoeff() * A.inverse().cwiseAbs().rowwise().sum().maxCoeff();
    const double tol = 16.0 * N * std::numeric_limits<double>::epsilon() * kappa * ref.cwiseAbs().maxCoeff();
    for (int r = 0; r < N; ++r) ASSERT_NEAR(x(r), ref(r), tol) << "trial " << t << " row " << r;
    EXPECT_LE((A * x - b).norm(), 1e-12 * (A.norm() * x.norm() + b.norm()));
  }
}

TEST(SmallLu, SixBySixEqualsEigenPartialPivLu) { check_against_eigen<6>(20000); }
TEST(SmallLu, ThreeByThreeEqualsEigenPartialPivLu) { check_against_eigen<3>(20000); }

// The elimination without row exchanges is taken when partial pivoting keeps every diagonal pivot;
// it must give the pivoting form's bits then, and the pivoting form's result otherwise. Systems
// like the rotor/body coupling (a dominant diagonal plus a rank-6 sum of outer products) take the
// first path; general random ones mostly the second; a zero leading entry always the second.
template <int N>
void check_paths_agree(int trials) {
  using M = Eigen::Matrix<double, N, N>;
  using V = Eigen::Matrix<double, N, 1>;
  Uniform uni{4242};
  int kept = 0;
  for (int t = 0; t < trials; ++t) {
    M A = M::Zero();
    V b;
    for (int r = 0; r < N; ++r) b(r) = 1e4 * uni();
    if (t % 3 == 0) {  // general
      for (int r = 0; r < N; ++r)
        for (int c = 0; c < N; ++c) A(r, c) = uni();
    } else {  // dominant diagonal (mass, inertia) minus outer products
      for (int r = 0; r < N; ++r) A(r, r) = 2000.0 + 8000.0 * std::abs(uni());
      for (int k = 0; k < N; ++k) {
        V u, g;
        for (int r = 0; r < N; ++r) u(r) = 30.0 * uni(), g(r) = 3.0 * uni();
        A -= u * g.transpose();
      }
    }
    if (t % 7 == 0) A(0, 0) = 0.0;  // needs an exchange
    bool diagonal_kept = true;  // what partial pivoting decides, column by column
    {
      M work = A;
      for (int k = 0; k < N - 1 && diagonal_kept; ++k) {
        for (int r = k + 1; r < N; ++r) diagonal_kept &= !(std::abs(work(r, k)) > std::abs(work(k, k)));
        diagonal_kept &= work(k, k) != 0.0;
        for (int r = k + 1; r < N; ++r) {
          const double l = work(r, k) * (1.0 / work(k, k));
          for (int c = k + 1; c < N; ++c) work(r, c) -= work(k, c) * l;
        }
      }
    }
    kept += diagonal_kept;
    const V x = lu_solve<N>(A, b), ref = small_lu_detail::lu_solve_pivoting<N>(A, b);
    for (int r = 0; r < N; ++r) ASSERT_EQ(x(r), ref(r)) << "trial " << t << " row " << r;
  }
  // Both paths were exercised.
  EXPECT_GT(kept, trials / 2);
  EXPECT_LT(kept, trials);
}

TEST(SmallLu, WithoutExchangesEqualsPivotingBitForBit) {
  check_paths_agree<6>(20000);
  check_paths_agree<3>(20000);
}

TEST(SmallLu, PivotsOnTheLargestEntry) {
  // A zero leading entry needs the row swap; exact solution (1, 2, 3).
  Eigen::Matrix3d A;
  A << 0.0, 1.0, 2.0, 1.0, 0.0, 1.0, 2.0, 1.0, 0.0;
  const Eigen::Vector3d x = lu_solve<3>(A, Eigen::Vector3d(8.0, 4.0, 4.0));
  EXPECT_NEAR(x(0), 1.0, 1e-15);
  EXPECT_NEAR(x(1), 2.0, 1e-15);
  EXPECT_NEAR(x(2), 3.0, 1e-15);
}

}  // namespace
}  // namespace fdyn
