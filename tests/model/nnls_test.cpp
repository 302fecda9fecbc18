// Lawson-Hanson NNLS against hand-solved problems and against brute force over every passive set.
#include "model/nnls.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <limits>
#include <vector>

namespace nvh {
namespace model_nnls_test {

TEST(Nnls, IdentityProjectsOntoTheOrthant) {
  const Eigen::MatrixXd a = Eigen::MatrixXd::Identity(3, 3);
  const Eigen::Vector3d b(1.0, -2.0, 3.0);
  const NnlsResult r = SolveNnls(a, b);
  EXPECT_NEAR(r.x(0), 1.0, 1e-14);
  EXPECT_EQ(r.x(1), 0.0);
  EXPECT_NEAR(r.x(2), 3.0, 1e-14);
  EXPECT_NEAR(r.residual_norm, 2.0, 1e-14);
}

TEST(Nnls, HandSolvedThreeByTwo) {
  // A = [1 2; 3 4; 5 6], b = 1: the unconstrained solution is (-1, 1); with x >= 0, x1 = 0 and
  // x2 = (a2 . b) / (a2 . a2) = 12 / 56 = 3/14, whose dual a1 . (b - a2 x2) = -6/14 < 0 (KKT).
  Eigen::MatrixXd a(3, 2);
  a << 1, 2, 3, 4, 5, 6;
  const NnlsResult r = SolveNnls(a, Eigen::Vector3d::Ones());
  EXPECT_EQ(r.x(0), 0.0);
  EXPECT_NEAR(r.x(1), 3.0 / 14.0, 1e-14);
}

TEST(Nnls, MatchesBruteForceOverPassiveSets) {
  // Second method: for each of the 2^6 passive sets solve the unconstrained problem on it and
  // keep the best feasible one. Agreement to 1e-10 (well-conditioned random 20 x 6 problems).
  std::srand(7);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::MatrixXd a = Eigen::MatrixXd::Random(20, 6);
    const Eigen::VectorXd b = Eigen::VectorXd::Random(20);
    double best = std::numeric_limits<double>::infinity();
    Eigen::VectorXd best_x;
    for (int mask = 0; mask < 64; ++mask) {
      Eigen::VectorXd x = Eigen::VectorXd::Zero(6);
      std::vector<int> cols;
      for (int j = 0; j < 6; ++j)
        if (mask & (1 << j)) cols.push_back(j);
      if (!cols.empty()) {
        Eigen::MatrixXd ap(20, static_cast<Eigen::Index>(cols.size()));
        for (size_t i = 0; i < cols.size(); ++i)
          ap.col(static_cast<Eigen::Index>(i)) = a.col(cols[i]);
        const Eigen::VectorXd xp = ap.colPivHouseholderQr().solve(b);
        if (xp.minCoeff() < 0.0) continue;
        for (size_t i = 0; i < cols.size(); ++i) x(cols[i]) = xp(static_cast<Eigen::Index>(i));
      }
      const double res = (a * x - b).norm();
      if (res < best) {
        best = res;
        best_x = x;
      }
    }
    const NnlsResult r = SolveNnls(a, b);
    EXPECT_NEAR(r.residual_norm, best, 1e-10) << trial;
    EXPECT_LT((r.x - best_x).norm(), 1e-10) << trial;
    EXPECT_GE(r.x.minCoeff(), 0.0);
  }
}

}  // namespace model_nnls_test
}  // namespace nvh
