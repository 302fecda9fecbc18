// The modal-plus-attachment time-domain model (solve/modal_time_model.h) against second methods:
// the full FE model integrated with the same element and steps (a clamped rod with a cubic tip
// spring; a free-free chain), the same with modes only (worse), the linear steady state against
// the frequency-domain ReducedModel at the trapezoidal rule's warped frequency, the damping
// terms against their closed forms, and bad input.
#include "solve/modal_time_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

#include "core/constants.h"
#include "core/error.h"
#include "model/force_law.h"
#include "solve/reduced_model.h"
#include "test_systems.h"

namespace nvh {
namespace solve_modal_time_model_test {

// Steel rod, 1 m, 1 cm^2, 40 elements, clamped at node 0: f_n = (2n - 1) c / 4L, c = 5172 m/s
// (1293, 3879, 6466, 9052, 11638, 14224 Hz; the mesh adds < 0.1 % at mode 6).
constexpr double kE = 2.1e11, kArea = 1e-4, kRho = 7850.0, kLength = 1.0;
constexpr int kElements = 40;
constexpr int kTip = 6 * kElements, kMid = 6 * (kElements / 2);
StructuralSystem SteelRod() {
  return test::Rod(kElements, kLength, kE, kArea, kRho);
}

ModalResult Modes(const StructuralSystem& s, double max_hz) {
  ModalOptions o;
  o.max_frequency_hz = max_hz;
  return ComputeModes(s, o);
}

SparseMatrixR Diagonal(int n, int dof, double value) {
  SparseMatrixR a(n, n);
  a.insert(dof, dof) = value;
  a.makeCompressed();
  return a;
}

// The second method: the full model over the unfixed DOFs (no constraints in these systems),
// dense, with the system's viscous damping, the element and forces on physical DOFs.
struct FullModel {
  TimeDomainModel model;
  std::vector<int> row;  // physical DOF -> model DOF, -1 when fixed
};
FullModel BuildFull(const StructuralSystem& s, const std::vector<PhysicalConnection>& elements,
                    const std::vector<DofHistory>& forces) {
  FullModel f;
  std::vector<int> keep;
  f.row.assign(s.dof_count, -1);
  for (int d = 0, fi = 0; d < s.dof_count; ++d) {
    if (std::find(s.fixed_dofs.begin(), s.fixed_dofs.end(), d) != s.fixed_dofs.end()) continue;
    f.row[d] = static_cast<int>(keep.size());
    keep.push_back(d);
    f.model.dof_names.push_back("u" + std::to_string(d));
    f.model.free.push_back(fi++);
  }
  const Eigen::MatrixXd k(s.stiffness), m(s.mass);
  f.model.where = "full model";
  f.model.stiffness = k(keep, keep);
  f.model.mass = m(keep, keep);
  const Eigen::Index n = static_cast<Eigen::Index>(keep.size());
  f.model.damping = Eigen::MatrixXd::Zero(n, n);
  if (s.viscous_damping.size()) f.model.damping = Eigen::MatrixXd(s.viscous_damping)(keep, keep);
  for (const PhysicalConnection& c : elements) {
    Eigen::VectorXd v = Eigen::VectorXd::Zero(n);
    v[f.row[c.dof_a]] += 1.0;
    if (c.dof_b >= 0) v[f.row[c.dof_b]] -= 1.0;
    f.model.elements.push_back({c.name, v, c.prototype});
  }
  for (const DofHistory& h : forces) f.model.forces.push_back({f.row[h.dof], h.history});
  return f;
}

HhtSettings Steps(double dt, double end) {
  HhtSettings s;
  s.where = "steps";
  s.step = dt;
  s.end_time = end;
  return s;
}

double RelativeError(const Eigen::RowVectorXd& test, const Eigen::RowVectorXd& ref) {
  return (test - ref).cwiseAbs().maxCoeff() / ref.cwiseAbs().maxCoeff();
}

// Clamped rod, cubic spring (k = EA/L, alpha = 1e8 / m^2, i.e. 2x stiffer at 0.58e-4 m) from the
// tip to ground, a rounded step of 10 kN (rise ~ 1/(g w) = 0.16 ms, so modes 1-2 ring) at the
// middle node; Rayleigh damping with zeta = 2 % at modes 1 and 3 (zeta 0.29 at the mesh's top
// mode, so the full model's unresolved modes die out). 10 us steps (~75 per period of mode 1 with
// the spring, ~15 per period of mode 3), 8 ms.
struct RodCase {
  StructuralSystem system = SteelRod();
  std::vector<PhysicalConnection> elements;
  std::vector<DofHistory> forces;
  RodCase() {
    const double w1 = 2 * kPi * 1293.0, w3 = 5 * w1, zeta = 0.02;
    const double a = 2 * zeta * w1 * w3 / (w1 + w3), b = 2 * zeta / (w1 + w3);
    system.viscous_damping = a * system.mass + b * system.stiffness;
    auto law = std::make_shared<CubicLaw>(kE * kArea / kLength, 1e8, "tip spring");
    elements.push_back(
        {"tip", kTip, -1, std::make_shared<ElasticDashpotElement>(law, 0.0, "tip spring")});
    forces.push_back({kMid, std::make_shared<RoundedStep>(1e4, 2 * kPi * 500, 2.0, 0.0, "step")});
  }
};

struct Errors {
  double tip = 0, force = 0;
  double peak_tip = 0;  // m, of the full model
};

Errors CompareRod(bool attachments, int* basis_size = nullptr) {
  static const RodCase rc;
  static const TimeHistory full = [] {
    const FullModel f = BuildFull(rc.system, rc.elements, rc.forces);
    return IntegrateHht(f.model, Steps(1e-5, 8e-3));
  }();
  const FullModel f = BuildFull(rc.system, rc.elements, rc.forces);
  ModalTimeInput in;
  in.where = "rod";
  in.connections = rc.elements;
  in.forces = rc.forces;
  in.output_dofs = {kTip};
  in.attachment_vectors = attachments;
  const ModalResult modes = Modes(rc.system, 13000);  // 5 modes: up to 11.6 kHz
  EXPECT_EQ(modes.shapes.cols(), 5);
  const ModalTimeModel red = BuildModalTimeModel(rc.system, modes, in);
  if (basis_size) *basis_size = static_cast<int>(red.model.dof_names.size());
  const TimeHistory h = IntegrateHht(red.model, Steps(1e-5, 8e-3));
  EXPECT_EQ(h.time.size(), full.time.size());
  EXPECT_EQ(h.rejected_steps, 0);
  const Eigen::RowVectorXd tip = RecoverOutputs(red, h).row(0);
  return {RelativeError(tip, full.displacement.row(f.row[kTip])),
          RelativeError(h.element_force.row(0), full.element_force.row(0)),
          full.displacement.row(f.row[kTip]).cwiseAbs().maxCoeff()};
}

// Expected error with the attachment vectors: the modes above 5 respond quasi-statically, which
// the attachment vectors carry exactly, so what is left is their dynamic amplification
// 1/(1 - (f/f_n)^2) - 1 ~ (f/f_6)^2 times their static share of the tip flexibility,
// sum_{n>5} 1/(2n-1)^2 / (pi^2/8) = 4.0 % (the rod's point flexibility at the tip). With a
// response dominated by f ~ 2 kHz (mode 1 stiffened by the spring, 1.8-2.3 kHz over the cubic's
// range) and f_6 = 14.2 kHz: 4 % x 2 % ~ 1e-3. The tolerance 5e-3 allows for mode 2-3 content.
TEST(ModalTimeModel, CubicTipSpringOnRodMatchesFullModel) {
  int size = 0;
  const Errors e = CompareRod(true, &size);
  std::printf(
      "[modal-time] rod, 5 modes + attachments (%d coordinates): tip error %.3e, spring "
      "force error %.3e (of peak); peak tip %.3e m, alpha x^2 = %.2f there\n",
      size, e.tip, e.force, e.peak_tip, 1e8 * e.peak_tip * e.peak_tip);
  EXPECT_GT(1e8 * e.peak_tip * e.peak_tip, 0.5);  // the cubic term matters
  EXPECT_EQ(size, 7);  // 5 modes, attachments at the tip and the loaded node
  EXPECT_LT(e.tip, 5e-3);
  EXPECT_LT(e.force, 5e-3);
}

// Without them the dropped modes' static flexibility at the tip and the load is missing: the
// spring sees a structure that is too stiff, and the error is of the order of that share (or
// more, here ~0.15-0.25: the hardening spring and the ringing amplify the shifted operating
// point), not of its (f/f_6)^2 fraction, so at least 10x larger than with attachments.
TEST(ModalTimeModel, ModesOnlyDoNoticeablyWorse) {
  const Errors with = CompareRod(true), without = CompareRod(false);
  std::printf(
      "[modal-time] rod, 5 modes only: tip error %.3e, spring force error %.3e; ratio to "
      "modes + attachments %.1f, %.1f\n",
      without.tip, without.force, without.tip / with.tip, without.force / with.force);
  EXPECT_GT(without.tip, 10 * with.tip);
  EXPECT_GT(without.force, 10 * with.force);
}

// Linear: the element k x + c v at the tip (k = EA/L; c = 400 N s/m decays every rod mode at the
// same rate c phi_tip^2 / 2 = c / (rho A L) = 510 /s, zeta_1 ~ 4 %), a 1 kN sine at 800 Hz at the
// middle node, 200 steps per period, 48 periods; the response is fitted over the last 10, where
// the start transient is down to e^-24. Second method: ReducedModel on the rod with k and c
// stamped at the tip, same modes, attachment vectors at the same DOFs (the same span, so the
// same Galerkin model). At alpha = 0 the scheme is the trapezoidal rule on the state-space form,
// whose steady state to samples of e^(i w t) is exactly H(w') with w' = (2/dt) tan(w dt / 2).
TEST(ModalTimeModel, LinearSteadyStateMatchesReducedFrf) {
  const StructuralSystem rod = SteelRod();
  const double k = kE * kArea / kLength, c = 400, f = 800, amp = 1e3, dt = 1 / (200 * f);
  const int periods = 48;
  const ModalResult modes = Modes(rod, 13000);
  ModalTimeInput in;
  in.where = "linear rod";
  auto law = std::make_shared<CubicLaw>(k, 0.0, "linear");
  in.connections = {{"tip", kTip, -1, std::make_shared<ElasticDashpotElement>(law, c, "tip")}};
  in.forces = {{kMid, std::make_shared<SineFunction>(amp, f, 0.0, 0.0, "sine")}};
  in.output_dofs = {kTip};
  const ModalTimeModel red = BuildModalTimeModel(rod, modes, in);
  const TimeHistory h = IntegrateHht(red.model, Steps(dt, periods / f));
  const Eigen::RowVectorXd u = RecoverOutputs(red, h).row(0);
  // u_n = A cos(w t_n) + B sin(w t_n): the phasor A - i B (Re(X e^(i w t))).
  const Eigen::Index n0 = u.size() - 2000, count = 2000;
  Eigen::MatrixXd basis(count, 2);
  for (Eigen::Index i = 0; i < count; ++i) {
    const double ph = 2 * kPi * f * h.time[static_cast<size_t>(n0 + i)];
    basis.row(i) << std::cos(ph), std::sin(ph);
  }
  const Eigen::Vector2d ab = basis.colPivHouseholderQr().solve(u.segment(n0, count).transpose());
  const std::complex<double> x(ab[0], -ab[1]), load(0, -amp);  // amp sin(w t) = Re(-i amp e^iwt)

  StructuralSystem frf_system = rod;
  frf_system.stiffness = frf_system.stiffness + Diagonal(rod.dof_count, kTip, k);
  frf_system.viscous_damping = Diagonal(rod.dof_count, kTip, c);
  ReductionOptions ro;
  ro.load_dofs = {kMid, kTip};
  ro.residual_order = 1;
  const ReducedModel frf(frf_system, modes, ro);
  FrfRequest req;
  req.input_dofs = {kMid};
  req.output_dofs = {kTip};
  const double warped = std::tan(kPi * f * dt) / (kPi * dt);
  const std::complex<double> hw = frf.Solve(warped, req).receptance(0, 0) * load;
  const std::complex<double> hf = frf.Solve(f, req).receptance(0, 0) * load;
  const double err_warped = std::abs(x - hw) / std::abs(hw),
               err_f = std::abs(x - hf) / std::abs(hf);
  std::printf(
      "[modal-time] linear steady state vs reduced FRF: %.3e at the warped %.4f Hz, "
      "%.3e at %.0f Hz; |u| = %.4e m\n",
      err_warped, warped, err_f, f, std::abs(x));
  // Rounding and the transient left (e^-24 of a start of the same size): 1e-7 is ample.
  EXPECT_LT(err_warped, 1e-7);
  // The frequency error 1 - f/f' = (w dt)^2 / 12 = 8.2e-5 times |d ln H / d ln f| (about 1 at
  // 0.6 f_1, below 3 up to the FRF's next feature): < 3e-4.
  EXPECT_LT(err_f, 3e-4);
  EXPECT_GT(err_f, 10 * err_warped);  // the warp is what is left
}

// C_r's terms against their closed forms on mass-normalised columns (t^T M t = 1, t^T K t = w^2):
// a modal ratio gives 2 zeta w; a uniform loss factor eta (K_eta = eta K) gives eta w for modes and
// attachment pseudo-modes alike; Rayleigh C = a M + b K projects to a + b w^2, uncoupled.
TEST(ModalTimeModel, DampingTermsMatchClosedForms) {
  StructuralSystem s = SteelRod();
  const ModalResult modes = Modes(s, 13000);
  const ModalResult all = Modes(s, 1e6);
  ModalTimeInput in;
  in.forces = {{kTip, std::make_shared<SineFunction>(1.0, 100.0, 0.0, 0.0, "sine")}};
  in.output_dofs = {kTip};
  in.damping.modal_ratio = {0.01, 0.02, 0.03, 0.04, 0.05};
  in.damping.attachment_ratio = 0.07;
  const ModalTimeModel m1 = BuildModalTimeModel(s, modes, in);
  ASSERT_EQ(m1.mode_count, 5);
  ASSERT_EQ(m1.attachment_count, 1);
  for (int j = 0; j < 6; ++j) {
    const double w = 2 * kPi * m1.frequencies_hz[j], zeta = j < 5 ? 0.01 * (j + 1) : 0.07;
    EXPECT_NEAR(m1.model.damping(j, j), 2 * zeta * w, 1e-12 * w) << j;
    if (j < 5) {
      EXPECT_NEAR(m1.frequencies_hz[j], modes.frequencies_hz[j], 1e-9 * 14224);
    }
  }
  // Min-max: the attachment pseudo-mode lives in the complement of the kept modes, so its
  // Rayleigh quotient is at or above the first dropped mode (and below the mesh's top mode).
  EXPECT_GE(m1.frequencies_hz[5], all.frequencies_hz[5] * (1 - 1e-12));
  EXPECT_LE(m1.frequencies_hz[5], all.frequencies_hz.back());

  const double eta = 0.04, a = 30.0, b = 2e-7;
  s.damping_stiffness = eta * s.stiffness;
  s.viscous_damping = a * s.mass + b * s.stiffness;
  in.damping = {};
  in.damping.project_viscous = false;
  const ModalTimeModel m2 = BuildModalTimeModel(s, modes, in);
  in.damping.hysteretic_equivalent = false;
  in.damping.project_viscous = true;
  const ModalTimeModel m3 = BuildModalTimeModel(s, modes, in);
  double coupling = 0;
  for (int j = 0; j < 6; ++j) {
    const double w = 2 * kPi * m2.frequencies_hz[j];
    EXPECT_NEAR(m2.model.damping(j, j), eta * w, 1e-9 * eta * w) << j;
    EXPECT_NEAR(m3.model.damping(j, j), a + b * w * w, 1e-9 * (a + b * w * w)) << j;
    for (int i = 0; i < 6; ++i)
      if (i != j) coupling = std::max(coupling, std::abs(m3.model.damping(i, j)));
  }
  const double top = a + b * std::pow(2 * kPi * m3.frequencies_hz[5], 2);
  EXPECT_LT(coupling, 1e-9 * top);
}

// A free-free chain (a rigid-body mode among the kept ones): attachment vectors from the modal
// solver's negative shift (-48 (rad/s)^2 here, negligible against the dropped modes' 5.9e5),
// M-orthogonal to the rigid mode. 20 masses of 1 kg on 1e6 N/m springs (w_n = 2000 sin(n pi / 40)
// rad/s: 0, 25, 50, 74, 98, 122 Hz ...), modes to 110 Hz (5), a cubic spring with a dashpot
// between the ends (1e5 N/m, alpha = 4e4 /m^2, 20 N s/m), a 1 kN rounded step at mass 5 rising
// at g w = 2 pi f_rise: the chain accelerates and rings. Errors: the worse of stretch and spring
// force, of their peaks.
struct ChainErrors {
  double with = 0, without = 0;
};
ChainErrors CompareChain(double rise_hz) {
  const StructuralSystem s = test::Chain(20, 1e6, 1.0);
  auto law = std::make_shared<CubicLaw>(1e5, 4e4, "ends");
  const std::vector<PhysicalConnection> el = {
      {"ends", 0, 19, std::make_shared<ElasticDashpotElement>(law, 20.0, "ends")}};
  const std::vector<DofHistory> forces = {
      {5, std::make_shared<RoundedStep>(1e3, 2 * kPi * rise_hz / 2, 2.0, 0.0, "step")}};
  const FullModel full = BuildFull(s, el, forces);
  const TimeHistory hf = IntegrateHht(full.model, Steps(2e-4, 0.2));
  const Eigen::RowVectorXd stretch_full = hf.displacement.row(0) - hf.displacement.row(19);
  const ModalResult modes = Modes(s, 110);
  EXPECT_EQ(modes.rigid_body_count, 1);
  EXPECT_EQ(modes.shapes.cols(), 5);
  ModalTimeInput in;
  in.connections = el;
  in.forces = forces;
  in.output_dofs = {0, 19};
  ChainErrors e;
  for (bool att : {true, false}) {
    in.attachment_vectors = att;
    const ModalTimeModel red = BuildModalTimeModel(s, modes, in);
    EXPECT_EQ(red.attachment_count, att ? 3 : 0);  // both ends and the loaded mass
    const TimeHistory h = IntegrateHht(red.model, Steps(2e-4, 0.2));
    const Eigen::MatrixXd u = RecoverOutputs(red, h);
    (att ? e.with : e.without) =
        std::max(RelativeError(h.element_force.row(0), hf.element_force.row(0)),
                 RelativeError(u.row(0) - u.row(1), stretch_full));
  }
  return e;
}

// The error left with attachment vectors is the dropped modes' dynamic part, ~ (f/f_n)^2 of their
// static share, f the excitation's content: halving the rise frequency should divide it by about
// 4 (not exactly: the kept modes at 25-98 Hz are excited too, by less as the rise slows). With
// modes only the error falls far more slowly (the missing static share does not depend on f). Rise
// 20 Hz: measured ~5e-3, so 1e-2 for the tolerance; the 10 Hz run checks the quadratic law within
// (2.5, 5.5).
TEST(ModalTimeModel, FreeFreeChainMatchesFullModel) {
  const ChainErrors e20 = CompareChain(20), e10 = CompareChain(10);
  std::printf(
      "[modal-time] free-free chain, 5 modes (1 rigid): rise 20 Hz error %.3e with "
      "attachments, %.3e without (ratio %.1f); rise 10 Hz %.3e, %.3e; "
      "error(20 Hz)/error(10 Hz) with attachments %.2f\n",
      e20.with, e20.without, e20.without / e20.with, e10.with, e10.without, e20.with / e10.with);
  EXPECT_LT(e20.with, 1e-2);
  EXPECT_GT(e20.without, 10 * e20.with);
  EXPECT_GT(e20.with / e10.with, 2.5);
  EXPECT_LT(e20.with / e10.with, 5.5);
}

// Bad input names the connection or load and the DOF.
TEST(ModalTimeModel, BadInputNamesTheDof) {
  const StructuralSystem s = SteelRod();
  const ModalResult modes = Modes(s, 5000);
  auto element = std::make_shared<ElasticDashpotElement>(
      std::make_shared<CubicLaw>(1e6, 0.0, "law"), 0.0, "element");
  auto sine = std::make_shared<SineFunction>(1.0, 100.0, 0.0, 0.0, "sine");
  auto message = [&](const ModalTimeInput& in) -> std::string {
    try {
      BuildModalTimeModel(s, modes, in);
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  };
  ModalTimeInput in;
  in.where = "rod";
  in.connections = {{"tip", 9999, -1, element}};
  EXPECT_NE(message(in).find("connection 'tip' end a: DOF 9999 is not a DOF"), std::string::npos)
      << message(in);
  in.connections = {{"tip", kTip, 0, element}};  // node 0 ux: clamped
  EXPECT_NE(message(in).find("connection 'tip' end b: DOF 0 (node 0 ux) is fixed"),
            std::string::npos)
      << message(in);
  in.connections = {{"tip", kTip, -1, element}};
  in.forces = {{7, sine}};  // node 1 uy: fixed
  EXPECT_NE(message(in).find("force 1: DOF 7 (node 1 uy) is fixed"), std::string::npos)
      << message(in);
  in.forces = {{kMid, sine}};
  in.output_dofs = {-1};
  EXPECT_NE(message(in).find("output: DOF -1 is not a DOF"), std::string::npos) << message(in);
  in.output_dofs = {kTip};
  in.damping.modal_ratio = {0.01, 0.02, 0.03};
  EXPECT_NE(message(in).find("one ratio per kept mode (2) or a single ratio"), std::string::npos)
      << message(in);
}

}  // namespace solve_modal_time_model_test
}  // namespace nvh
