// Frequency-response tests: closed forms, direct (UMFPACK) vs reduced model, reciprocity,
// static equilibrium of support forces, error reporting.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/constants.h"
#include "core/error.h"
#include "solve/direct_response.h"
#include "solve/frequency_response.h"
#include "solve/modes.h"
#include "solve/reduced_model.h"
#include "solve/test_systems.h"

namespace nvh {
namespace solve_response_test {

using cd = std::complex<double>;

// Ground (DOF 0, fixed) -k1- m1 (DOF 1) -k2- m2 (DOF 2), hysteretic loss factor eta.
StructuralSystem TwoDofOnGround(double eta) {
  test::SystemBuilder b(3);
  b.Mass(1, 2.0);
  b.Mass(2, 1.0);
  b.Spring(0, 1, 2e6, eta);
  b.Spring(1, 2, 1e6, eta);
  return b.Build({0});
}

TEST(SolveResponse, TwoDofDirectAndReducedMatchClosedForm) {
  const double eta = 0.02, m1 = 2, m2 = 1, k1 = 2e6, k2 = 1e6;
  const StructuralSystem s = TwoDofOnGround(eta);
  ModalOptions mo;
  mo.max_frequency_hz = 1000;
  const ModalResult modes = ComputeModes(s, mo);
  ASSERT_EQ(modes.frequencies_hz.size(), 2u);
  const DirectResponse direct(s);
  const ReducedModel reduced(s, modes, ReductionOptions{{1, 2}});
  FrfRequest req;
  req.input_dofs = {1, 2};
  req.output_dofs = {1, 2};
  req.support_dofs = {0};
  for (double f : FrequencyGrid(0, 600, 7.5)) {
    const double w2 = std::pow(2 * kPi * f, 2);
    const cd a = cd(k1 + k2, eta * (k1 + k2)) - w2 * m1, b = -cd(k2, eta * k2),
             c = cd(k2, eta * k2) - w2 * m2;
    const cd det = a * c - b * b;
    Eigen::Matrix2cd h;
    h << c / det, -b / det, -b / det, a / det;
    // Support force at the ground: the spring k1 pushes on it with k1 (1 + i eta) u1.
    const Eigen::RowVector2cd r = cd(k1, eta * k1) * h.row(0);
    for (const FrequencyResponseSolver* solver :
         {static_cast<const FrequencyResponseSolver*>(&direct),
          static_cast<const FrequencyResponseSolver*>(&reduced)}) {
      const FrfResult got = solver->Solve(f, req);
      // Both are exact for two DOFs (the reduced basis spans the whole space): rounding only.
      EXPECT_LT((got.receptance - h).norm(), 1e-9 * h.norm()) << f << " Hz";
      EXPECT_LT((got.support_force - r).norm(), 1e-9 * r.norm()) << f << " Hz";
    }
  }
  const Eigen::MatrixXcd h = direct.Solve(100, req).receptance;
  const double w = 2 * kPi * 100;
  EXPECT_LT((Mobility(h, 100) - cd(0, w) * h).norm(), 1e-15 * w * h.norm());
  EXPECT_LT((Accelerance(h, 100) + w * w * h).norm(), 1e-15 * w * w * h.norm());
}

// 24 x 24 lattice on a fixed rim, two machines on frequency-dependent mounts (one with point
// stiffnesses different from its transfer stiffness), a grounded fd spring and an fd spring to
// a rim DOF; two loss factors (non-proportional hysteretic damping).
// The shared lattice with one more frequency-dependent spring ("to_rim").
StructuralSystem LatticeWithMounts() {
  StructuralSystem s = test::LatticeWithMounts();
  s.fd_springs.push_back(
      {"to_rim", 25, 0, std::make_shared<test::StiffeningLaw>(3e5, 100, 0.05, 1.0, 1.0)});
  return s;
}

double Db(cd a, cd b) {
  return test::DbRatio(a, b);
}

TEST(SolveResponse, ReducedMatchesDirectWithFdSpringsAndHysteresis) {
  const StructuralSystem s = LatticeWithMounts();
  const std::vector<double> freqs = FrequencyGrid(5, 120, 1.0);
  ModalOptions mo;
  mo.max_frequency_hz = 1.5 * freqs.back();
  mo.reference_frequency_hz = freqs.front();
  const ModalResult modes = ComputeModes(s, mo);
  EXPECT_FALSE(modes.stats.dense);
  EXPECT_EQ(modes.rigid_body_count, 0);
  FrfRequest req;
  req.input_dofs = {200, 576, 350};
  req.output_dofs = {200, 303, 576, 577, 413, 100};
  req.support_dofs = {0, 1, 24};
  const ReducedModel reduced(s, modes, ReductionOptions{req.input_dofs});
  EXPECT_GT(reduced.residual_count(), 0);
  const DirectResponse direct(s);
  std::vector<FrfResult> rd = Sweep(direct, freqs, req), rr = Sweep(reduced, freqs, req);
  auto check = [&](auto get, int rows, const char* what) {
    int checked = 0, total = 0;
    for (int o = 0; o < rows; ++o)
      for (int i = 0; i < 3; ++i) {
        const int n = static_cast<int>(freqs.size());
        std::vector<bool> skip(n, false);
        // Away from anti-resonances: skip +-1 line (+-1 Hz) around each local minimum of |H|.
        for (int k = 1; k + 1 < n; ++k) {
          const double a = std::abs(get(rd[k])(o, i));
          if (a < std::abs(get(rd[k - 1])(o, i)) && a < std::abs(get(rd[k + 1])(o, i))) {
            for (int j = std::max(0, k - 1); j <= std::min(n - 1, k + 1); ++j) skip[j] = true;
          }
        }
        for (int k = 0; k < n; ++k) {
          ++total;
          if (skip[k]) continue;
          ++checked;
          // The acceptance limit for the reduced model.
          EXPECT_LT(std::abs(Db(get(rr[k])(o, i), get(rd[k])(o, i))), 0.5)
              << what << " row " << o << " load " << i << " at " << freqs[k] << " Hz";
        }
      }
    EXPECT_GT(checked, total / 2) << what;  // the comparison covers most of the band
  };
  check([](const FrfResult& r) -> const Eigen::MatrixXcd& { return r.receptance; }, 6,
        "receptance");
  check([](const FrfResult& r) -> const Eigen::MatrixXcd& { return r.support_force; }, 3,
        "support force");
  // Reciprocity H_ij = H_ji (complex symmetric D): both solvers, to rounding.
  for (const auto* res : {&rd, &rr}) {
    for (const FrfResult& r : *res) {
      const cd h_ab = r.receptance(0, 1), h_ba = r.receptance(2, 0);  // 200<-576, 576<-200
      EXPECT_LT(std::abs(h_ab - h_ba), 1e-9 * std::abs(h_ab)) << r.frequency_hz << " Hz";
    }
  }
}

// Second method for the per-line solves: the diagonal (eigenvector) form against the Schur form
// on the same basis, with the model's own springs and with other laws. Both solve the same
// reduced system backward-stably, so they differ by rounding (1e-16) times the eigenvector
// matrix's condition (rcond >= 1e-6 is required for the diagonal form, typically near 1 here)
// times the system's own condition near a resonance (about 1 / eta = 50): 1e-9 norm-wise bounds
// that with margin and would catch any algebra slip (those show as O(1) differences).
TEST(SolveResponse, DiagonalAndSchurFormsAgree) {
  const StructuralSystem s = LatticeWithMounts();
  ModalOptions mo;
  mo.max_frequency_hz = 180;
  mo.reference_frequency_hz = 5;
  const ModalResult modes = ComputeModes(s, mo);
  FrfRequest req;
  req.input_dofs = {200, 576};
  req.output_dofs = {200, 303, 576, 413};
  req.support_dofs = {0, 1, 24};
  ReductionOptions diag{req.input_dofs}, schur{req.input_dofs};
  schur.diagonalise = false;
  const ReducedModel a(s, modes, diag), b(s, modes, schur);
  ASSERT_TRUE(a.diagonal_form());
  ASSERT_FALSE(b.diagonal_form());
  std::vector<StiffnessLawPtr> stiffer_laws(s.fd_springs.size());
  for (auto& law : stiffer_laws) law = std::make_shared<ConstantStiffness>(3e6, 0.2);
  double worst = 0;
  for (double f : FrequencyGrid(5, 120, 0.5)) {
    for (const bool own_laws : {true, false}) {
      const FrfResult ra = own_laws ? a.Solve(f, req) : a.Solve(f, req, stiffer_laws);
      const FrfResult rb = own_laws ? b.Solve(f, req) : b.Solve(f, req, stiffer_laws);
      worst = std::max(worst, (ra.receptance - rb.receptance).norm() / rb.receptance.norm());
      worst =
          std::max(worst, (ra.support_force - rb.support_force).norm() / rb.support_force.norm());
    }
  }
  EXPECT_LT(worst, 1e-9);
  const Eigen::MatrixXcd loads = Eigen::MatrixXcd::Random(s.dof_count, 2);
  const Eigen::MatrixXcd ua = a.Displacements(47.5, loads), ub = b.Displacements(47.5, loads);
  EXPECT_LT((ua - ub).norm() / ub.norm(), 1e-9);
}

TEST(SolveResponse, StaticSupportForcesBalanceTheLoad) {
  const int nx = 12, ny = 12;
  StructuralSystem s =
      test::LatticeBuilder(nx, ny, 1e6, 2.0, 0.03, 0.03, 0).Build(test::LatticeRim(nx, ny));
  s.fd_springs.push_back(
      {"to_rim", 13, 0, std::make_shared<test::StiffeningLaw>(3e5, 100, 0.05, 1.0, 1.0)});
  FrfRequest req;
  req.input_dofs = {6 * nx + 5, 13};
  req.output_dofs = {6 * nx + 5};
  req.support_dofs = s.fixed_dofs;
  ModalOptions mo;
  mo.max_frequency_hz = 150;
  const ModalResult modes = ComputeModes(s, mo);
  const ReducedModel reduced(s, modes, ReductionOptions{req.input_dofs});
  const FrfResult d = DirectResponse(s).Solve(0.0, req);
  const FrfResult r = reduced.Solve(0.0, req);
  for (int j = 0; j < 2; ++j) {
    // Direct: equilibrium to rounding. Reduced: the residual vectors are the static responses
    // to the loads (constrained model: no shift), so the static solution lies in the basis;
    // the fd spring is taken at the modal reference frequency (0 Hz here) like the load case.
    EXPECT_NEAR(std::abs(d.support_force.col(j).sum() - 1.0), 0.0, 1e-9);
    EXPECT_NEAR(std::abs(r.support_force.col(j).sum() - 1.0), 0.0, 1e-9);
  }
  // Force transmissibility of unit loads is the support force itself.
  const Eigen::MatrixXcd t = ForceTransmissibility(d.support_force, Eigen::Vector2cd(2.0, 2.0));
  EXPECT_LT((2.0 * t - d.support_force).norm(), 1e-15 * d.support_force.norm());
}

TEST(SolveResponse, ExtraLoadsAreLinearCombinations) {
  const StructuralSystem s = TwoDofOnGround(0.05);
  FrfRequest req;
  req.input_dofs = {1, 2};
  req.extra_loads = Eigen::MatrixXcd::Zero(3, 1);
  req.extra_loads(1, 0) = 1.0;
  req.extra_loads(2, 0) = cd(0, 2.0);
  req.output_dofs = {1, 2};
  const FrfResult r = DirectResponse(s).Solve(80, req);
  const Eigen::Vector2cd combined = r.receptance.col(0) + cd(0, 2.0) * r.receptance.col(1);
  EXPECT_LT((r.receptance.col(2) - combined).norm(), 1e-12 * combined.norm());
}

TEST(SolveResponse, FreeBodyAtZeroFrequencyIsASolveError) {
  const StructuralSystem s = test::Chain(10, 1e6, 1.0);
  FrfRequest req;
  req.input_dofs = {0};
  req.output_dofs = {9};
  EXPECT_THROW(DirectResponse(s).Solve(0.0, req), SolveError);
  EXPECT_NO_THROW(DirectResponse(s).Solve(50.0, req));
}

class NanLaw final : public StiffnessLaw {
 public:
  TwoPortStiffness At(double f) const override {
    const double k = f > 100 ? std::numeric_limits<double>::quiet_NaN() : 1e5;
    return {k, k, k};
  }
};

TEST(SolveResponse, NonFiniteSpringIsASolveErrorNamingIt) {
  StructuralSystem s = TwoDofOnGround(0.02);
  s.fd_springs.push_back({"bad_mount", 1, 2, std::make_shared<NanLaw>()});
  FrfRequest req;
  req.input_dofs = {1};
  req.output_dofs = {2};
  EXPECT_NO_THROW(DirectResponse(s).Solve(50, req));
  try {
    DirectResponse(s).Solve(150, req);
    FAIL() << "expected SolveError";
  } catch (const SolveError& e) {
    EXPECT_NE(std::string(e.what()).find("bad_mount"), std::string::npos) << e.what();
  }
}

TEST(SolveResponse, BadRequestsAreInputErrors) {
  const StructuralSystem s = TwoDofOnGround(0.02);
  const DirectResponse direct(s);
  FrfRequest req;
  req.input_dofs = {7};
  EXPECT_THROW(direct.Solve(10, req), InputError);
  req.input_dofs = {1};
  req.support_dofs = {2};  // not fixed
  EXPECT_THROW(direct.Solve(10, req), InputError);
}

TEST(SolveResponse, FrequencyGrid) {
  const std::vector<double> f = FrequencyGrid(30, 1000, 0.25);
  ASSERT_EQ(f.size(), 3881u);  // (1000 - 30) / 0.25 + 1
  EXPECT_EQ(f.front(), 30.0);
  EXPECT_EQ(f.back(), 1000.0);
  EXPECT_EQ(f[4], 31.0);
  EXPECT_EQ(FrequencyGrid(0, 1, 0.3).size(), 4u);  // 0, 0.3, 0.6, 0.9
  EXPECT_EQ(FrequencyGrid(5, 5, 1).size(), 1u);
  EXPECT_THROW(FrequencyGrid(10, 5, 1), InputError);
  EXPECT_THROW(FrequencyGrid(0, 5, 0), InputError);
}

}  // namespace solve_response_test
}  // namespace nvh
