// Enforced-motion (base-excitation) solvers: closed form of a base-excited two-mass chain, rigid
// motion of a free body driven at its prescribed DOFs, Craig-Bampton reduction vs the direct
// partitioned solve, error reporting.
#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.h"
#include "core/error.h"
#include "solve/enforced_motion.h"
#include "solve/frequency_response.h"
#include "solve/test_systems.h"

namespace nvh {
namespace solve_enforced_motion_test {

using cd = std::complex<double>;

// Base (DOF 0, prescribed) -k1- m1 (DOF 1) -k2- m2 (DOF 2), hysteretic loss factors.
StructuralSystem BaseExcitedChain(double m1, double m2, double k1, double k2, double eta1,
                                  double eta2) {
  test::SystemBuilder b(3);
  b.Mass(0, 5.0);  // the base's own mass enters only the drive force
  b.Mass(1, m1);
  b.Mass(2, m2);
  b.Spring(0, 1, k1, eta1);
  b.Spring(1, 2, k2, eta2);
  return b.Build({});
}

TEST(EnforcedMotion, BaseExcitedTwoMassChainMatchesClosedForm) {
  const double m0 = 5, m1 = 2, m2 = 1, k1 = 2e6, k2 = 1e6, eta1 = 0.1, eta2 = 0.001;
  const StructuralSystem s = BaseExcitedChain(m1, m2, k1, k2, eta1, eta2);
  EnforcedMotionOptions o;
  o.modes.max_frequency_hz = 2000;  // both fixed-base modes: the reduced basis spans everything
  const ReducedEnforcedMotion reduced(s, {0}, o);
  ASSERT_EQ(reduced.fixed_interface_modes().frequencies_hz.size(), 2u);
  EXPECT_FALSE(reduced.shifted_constraint_modes());
  EnforcedMotionOptions o1;
  o1.modes.max_frequency_hz = 150;  // first mode only (about 113 Hz)
  const ReducedEnforcedMotion truncated(s, {0}, o1);
  ASSERT_EQ(truncated.fixed_interface_modes().frequencies_hz.size(), 1u);
  EXPECT_EQ(truncated.correction_count(), 1);  // the second direction, from the inertia correction
  EnforcedMotionOptions plain = o1;
  plain.krylov_levels = 0;  // plain Craig-Bampton: one mode + one constraint mode
  const ReducedEnforcedMotion cb(s, {0}, plain);
  EXPECT_EQ(cb.basis_size(), 2);
  // Plain Craig-Bampton is exact at 0 Hz (the constraint mode) and close well below the first mode.
  for (double f : {0.0, 20.0}) {
    const double w2 = std::pow(2 * kPi * f, 2);
    const cd a = cd(k1, eta1 * k1) + cd(k2, eta2 * k2) - w2 * m1, c = cd(k2, eta2 * k2) - w2 * m2;
    const cd t1 = cd(k1, eta1 * k1) * c / (a * c - cd(k2, eta2 * k2) * cd(k2, eta2 * k2));
    EXPECT_LT(std::abs(cb.Solve(f, Eigen::MatrixXcd::Ones(1, 1), {1}).response(0, 0) - t1),
              (f == 0 ? 1e-12 : 1e-2) * std::abs(t1));
  }
  const DirectEnforcedMotion direct(s, {0});
  const cd k1c(k1, eta1 * k1), k2c(k2, eta2 * k2);
  Eigen::MatrixXcd u0(1, 2);
  u0 << 1.0, cd(0, 1e-3);  // two cases: 1 m and i mm
  for (double f : FrequencyGrid(0, 800, 12.5)) {
    const double w2 = std::pow(2 * kPi * f, 2);
    // Closed form: (k1 + k2 - w^2 m1) u1 - k2 u2 = k1 u0; -k2 u1 + (k2 - w^2 m2) u2 = 0.
    const cd a = k1c + k2c - w2 * m1, c = k2c - w2 * m2;
    const cd t1 = k1c * c / (a * c - k2c * k2c),
             t2 = k2c * t1 / c;                   // transmissibilities u1/u0, u2/u0
    const cd t_force = k1c - w2 * m0 - k1c * t1;  // drive force per unit u0
    for (const EnforcedMotionSolver* solver :
         {static_cast<const EnforcedMotionSolver*>(&direct),
          static_cast<const EnforcedMotionSolver*>(&reduced)}) {
      const EnforcedMotionResult r = solver->Solve(f, u0, {0, 1, 2});
      for (int j = 0; j < 2; ++j) {
        EXPECT_LT(std::abs(r.response(0, j) - u0(0, j)), 1e-15 * std::abs(u0(0, j)));
        EXPECT_LT(std::abs(r.response(1, j) - t1 * u0(0, j)), 1e-9 * std::abs(t1 * u0(0, j)))
            << f << " Hz";
        EXPECT_LT(std::abs(r.response(2, j) - t2 * u0(0, j)), 1e-9 * std::abs(t2 * u0(0, j)))
            << f << " Hz";
        // Relative to the larger of the force and k1 |u0| (the force vanishes at 0 Hz).
        EXPECT_LT(std::abs(r.prescribed_force(0, j) - t_force * u0(0, j)),
                  1e-8 * std::max(std::abs(t_force), k1) * std::abs(u0(0, j)))
            << f << " Hz";
      }
    }
    // One mode + the constraint mode + the inertia correction: together they span both DOFs, so
    // the truncated basis is exact as well.
    const EnforcedMotionResult r1 = truncated.Solve(f, u0, {1, 2});
    EXPECT_LT(std::abs(r1.response(1, 0) - t2), 1e-8 * std::abs(t2)) << f << " Hz";
  }
}

TEST(EnforcedMotion, FreeBodyFollowsPrescribedRigidMotion) {
  // Free-free truss (no fixed translations): three non-collinear nodes prescribed in x, y, z.
  const StructuralSystem s = test::Truss(4, 3, 2, 0.1, 1e6, 0.5);
  const int nodes = 4 * 3 * 2;
  const std::vector<int> at_nodes{0, 3, 20};
  std::vector<int> p;
  for (int n : at_nodes)
    for (int c = 0; c < 3; ++c) p.push_back(6 * n + c);
  // Case 0: unit translation along z; case 1: (1, -2, 0.5) m; case 2: small rotation 1e-3 rad
  // about z through the origin, u = theta x r.
  Eigen::MatrixXcd u(static_cast<Eigen::Index>(p.size()), 3);
  auto rigid = [&](int node, int c, int kase) -> double {
    const Vec3& x = s.node_positions[static_cast<size_t>(node)];
    if (kase == 0) return c == 2 ? 1.0 : 0.0;
    if (kase == 1) return c == 0 ? 1.0 : c == 1 ? -2.0 : 0.5;
    const double th = 1e-3;
    return c == 0 ? -th * x.y : c == 1 ? th * x.x : 0.0;
  };
  for (size_t k = 0; k < p.size(); ++k)
    for (int j = 0; j < 3; ++j) u(static_cast<Eigen::Index>(k), j) = rigid(p[k] / 6, p[k] % 6, j);
  EnforcedMotionOptions o;
  o.modes.max_frequency_hz = 200;
  const ReducedEnforcedMotion reduced(s, p, o);
  const DirectEnforcedMotion direct(s, p);
  for (const EnforcedMotionSolver* solver : {static_cast<const EnforcedMotionSolver*>(&direct),
                                             static_cast<const EnforcedMotionSolver*>(&reduced)}) {
    const Eigen::MatrixXcd full = solver->FullResponse(0.0, u);
    for (int n = 0; n < nodes; ++n)
      for (int c = 0; c < 3; ++c)
        for (int j = 0; j < 3; ++j)
          EXPECT_LT(std::abs(full(6 * n + c, j) - rigid(n, c, j)), 1e-9)
              << "node " << n << " dir " << c << " case " << j;
    // A rigid motion needs no static drive force.
    const EnforcedMotionResult r = solver->Solve(0.0, u, {});
    EXPECT_LT(r.prescribed_force.cwiseAbs().maxCoeff(), 1e-6 * 1e6 * 0.1);
  }
}

// 24 x 24 lattice on a fixed rim with two machines on frequency-dependent mounts and two loss
// factors (as in the FRF tests), driven at two interior DOFs.
// The shared lattice with one more frequency-dependent spring ("drive_c").
StructuralSystem LatticeWithMounts() {
  StructuralSystem s = test::LatticeWithMounts();
  s.fd_springs.push_back(
      {"drive_c", 150, 413, std::make_shared<test::StiffeningLaw>(3e4, 70, 0.1, 1.0, 1.0)});
  return s;
}

double Db(cd a, cd b) {
  return test::DbRatio(a, b);
}

TEST(EnforcedMotion, ReducedMatchesDirectOnLatticeWithFdSprings) {
  const StructuralSystem s = LatticeWithMounts();
  const std::vector<int> p{150, 170};  // 150 also carries an fd spring
  const std::vector<double> freqs = FrequencyGrid(5, 120, 1.0);
  EnforcedMotionOptions o;
  o.modes.max_frequency_hz = 1.5 * freqs.back();
  o.modes.reference_frequency_hz = freqs.front();
  const ReducedEnforcedMotion reduced(s, p, o);
  const DirectEnforcedMotion direct(s, p);
  Eigen::MatrixXcd u(2, 2);
  u << 1.0, 1.0, 1.0, -1.0;  // in phase, out of phase
  const std::vector<int> out{200, 303, 576, 577, 413, 100, 331};
  std::vector<EnforcedMotionResult> rd, rr;
  for (double f : freqs) {
    rd.push_back(direct.Solve(f, u, out));
    rr.push_back(reduced.Solve(f, u, out));
  }
  const int n = static_cast<int>(freqs.size());
  int checked = 0, total = 0;
  double worst = 0;
  for (size_t o2 = 0; o2 < out.size(); ++o2)
    for (int j = 0; j < 2; ++j) {
      auto at = [&](const std::vector<EnforcedMotionResult>& r, int k) {
        return r[static_cast<size_t>(k)].response(static_cast<Eigen::Index>(o2), j);
      };
      std::vector<bool> skip(static_cast<size_t>(n), false);
      // Away from anti-resonances: skip +-1 line around each local minimum of |u|.
      for (int k = 1; k + 1 < n; ++k) {
        const double a = std::abs(at(rd, k));
        if (a < std::abs(at(rd, k - 1)) && a < std::abs(at(rd, k + 1)))
          for (int i = k - 1; i <= k + 1; ++i) skip[static_cast<size_t>(i)] = true;
      }
      for (int k = 0; k < n; ++k) {
        ++total;
        if (skip[static_cast<size_t>(k)]) continue;
        ++checked;
        const double e = std::abs(Db(at(rr, k), at(rd, k)));
        worst = std::max(worst, e);
        EXPECT_LT(e, 0.1) << "output " << out[o2] << " case " << j << " at "
                          << freqs[static_cast<size_t>(k)] << " Hz";
      }
    }
  EXPECT_GT(checked, total / 2);
  // Drive forces (the constraint modes carry the static part exactly): same tolerance.
  for (int k = 0; k < n; ++k)
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j)
        EXPECT_LT(std::abs(Db(rr[static_cast<size_t>(k)].prescribed_force(i, j),
                              rd[static_cast<size_t>(k)].prescribed_force(i, j))),
                  0.1)
            << freqs[static_cast<size_t>(k)] << " Hz";
  RecordProperty("worst_db", std::to_string(worst));
}

TEST(EnforcedMotion, BadInputsAreInputErrors) {
  const StructuralSystem s = BaseExcitedChain(2, 1, 2e6, 1e6, 0.1, 0.1);
  EXPECT_THROW(DirectEnforcedMotion(s, {}), InputError);
  EXPECT_THROW(DirectEnforcedMotion(s, {3}), InputError);
  EXPECT_THROW(DirectEnforcedMotion(s, {0, 0}), InputError);
  StructuralSystem fixed = s;
  fixed.fixed_dofs = {0};
  EXPECT_THROW(DirectEnforcedMotion(fixed, {0}), InputError);
  const DirectEnforcedMotion d(s, {0});
  EXPECT_THROW(d.Solve(10, Eigen::MatrixXcd::Ones(2, 1), {1}), InputError);
  EXPECT_THROW(d.Solve(-1, Eigen::MatrixXcd::Ones(1, 1), {1}), InputError);
  EXPECT_THROW(d.Solve(10, Eigen::MatrixXcd::Ones(1, 1), {7}), InputError);
}

}  // namespace solve_enforced_motion_test
}  // namespace nvh
