// Analysis `transient` on lumped models against numbers from outside the integrator: the
// closed-form responses of a damped SDOF to a force step and (by residues of its Laplace
// transform) to a rounded base step; a sine's steady state against the frequency-domain direct
// solve (free DOFs, enforced DOF and spring forces); the equivalent viscous stand-in at its
// reference frequency against the hysteretic frequency-domain response; the Maxwell stand-in
// within the bound its reported fit error gives; and the errors for bad settings.
#include "analysis/transient.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "core/constants.h"
#include "core/error.h"
#include "core/format.h"
#include "solve/lumped_modes.h"
#include "solve/test_lumped_models.h"

namespace nvh {
namespace analysis_transient_test {

using cd = std::complex<double>;

// base (enforced) --k, c, eta-- x (mass m); excitations "road" (base motion) and "push" (force
// on x). f_n = sqrt(k/m) / 2 pi = 10.07 Hz.
constexpr double kMass = 10.0, kStiffness = 4e4;

LumpedModel Sdof(double damping, double loss_factor) {
  LumpedModel m;
  m.where = "sdof";
  m.dofs = {{"base", DofKind::kTranslation, 0.0}, {"x", DofKind::kTranslation, kMass}};
  m.springs = {{"k", {"x", "", 0.0}, {"base", "", 0.0}, kStiffness, loss_factor, damping}};
  m.excitations = {{"road", "base", ExcitationKind::kDisplacement},
                   {"push", "x", ExcitationKind::kForce}};
  return m;
}

TransientSettings Settings(double step, double end, std::vector<TransientInput> inputs) {
  TransientSettings s;
  s.where = "test";
  s.model_where = "test:model";
  s.hysteretic_where = "test:hysteretic";
  s.output_dofs_where = "test:outputs";
  s.output_springs_where = "test:spring_forces";
  s.name = s.model = "m";
  s.step_s = step;
  s.end_time_s = end;
  s.inputs = std::move(inputs);
  return s;
}

TransientInput Input(const std::string& excitation, InputShape shape, double amplitude) {
  TransientInput in;
  in.where = in.excitation_where = "test:input." + excitation;
  in.excitation = excitation;
  in.shape = shape;
  in.amplitude = amplitude;
  return in;
}

TransientResult RunOn(const TransientSettings& s, const LumpedModel& m) {
  return RunTransient(s, {{"m", m}});
}

const TransientDof& Dof(const TransientResult& r, const std::string& name) {
  for (const TransientDof& d : r.dofs)
    if (d.dof == name) return d;
  ADD_FAILURE() << "no output " << name;
  return r.dofs.front();
}

TEST(Transient, ForceStepOnDampedSdofMatchesClosedForm) {
  // F applied at t = 0 on x at rest: x = F/k [1 - e^(-z w t) (cos wd t + z/sqrt(1 - z^2)
  // sin wd t)]. 1000 steps per period: the trapezoidal rule's period error (w dt)^2/12 = 3.3e-6
  // accumulates over the 5 periods shown to a phase error of 1e-4 rad; HHT's alpha = -0.05 adds
  // numerical damping of order alpha (w dt)^3 / 2 (1.6e-5): tolerance 2e-4 F/k.
  const double zeta = 0.05, w = std::sqrt(kStiffness / kMass),
               c = 2 * zeta * std::sqrt(kStiffness * kMass);
  const double force = 100.0, wd = w * std::sqrt(1 - zeta * zeta), period = 2 * kPi / w;
  TransientSettings s =
      Settings(period / 1000, 5 * period, {Input("push", InputShape::kStep, force)});
  const TransientResult r = RunOn(s, Sdof(c, 0.0));
  const TransientDof& x = Dof(r, "x");
  double worst = 0;
  for (size_t j = 0; j < r.time_s.size(); ++j) {
    const double t = r.time_s[j];
    const double exact =
        force / kStiffness *
        (1 - std::exp(-zeta * w * t) *
                 (std::cos(wd * t) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * t)));
    worst = std::max(worst, std::fabs(x.displacement[j] - exact));
  }
  RecordProperty("max_error_over_static", Fmt(worst / (force / kStiffness), "%.3e"));
  EXPECT_LT(worst, 2e-4 * force / kStiffness);
  EXPECT_EQ(r.rejected_steps, 0);
  // Peak overshoot 1 + exp(-z pi / sqrt(1 - z^2)) at t = pi / wd; the sample nearest it is at
  // most dt/2 away, where the curve is flat to (wd dt / 2)^2 / 2 (1e-5): tolerance 3e-4.
  EXPECT_NEAR(x.displacement_peak.value / (force / kStiffness),
              1 + std::exp(-zeta * kPi / std::sqrt(1 - zeta * zeta)), 3e-4);
  EXPECT_NEAR(x.displacement_peak.time_s, kPi / wd, period / 1000);
}

// The rounded base step y = Y [1 - (1 + a tau) e^(-a tau)], a = g w, tau = t - t0, through the
// spring and dashpot: m x'' + c x' + k x = c y' + k y, so X(s) = H(s) Y a^2 / (s (s + a)^2) with
// H = (c s + k) / (m s^2 + c s + k). The n-th derivative of x for tau >= 0 is the sum of the
// residues of s^n X(s) e^(s tau) (x, x', x'' start at 0): at 0 (n = 0 only: Y), the double pole
// -a (the derivative of (s + a)^2 s^n X e^(s tau)) and the complex pair p, conj(p).
double RoundedStepResponse(int n, double tau, double c, double y, double a) {
  if (tau <= 0) return 0.0;
  const auto h = [&](cd s) { return (c * s + kStiffness) / (kMass * s * s + c * s + kStiffness); };
  const auto dh = [&](cd s) {
    const cd d = kMass * s * s + c * s + kStiffness;
    return (c * d - (c * s + kStiffness) * (2.0 * kMass * s + c)) / (d * d);
  };
  const cd q(-a, 0.0);
  const cd sn1 = std::pow(q, n - 1), sn2 = std::pow(q, n - 2);
  const cd double_pole =
      y * a * a * std::exp(q * tau) * (double(n - 1) * sn2 * h(q) + sn1 * dh(q) + tau * sn1 * h(q));
  const cd disc = std::sqrt(cd(c * c - 4 * kMass * kStiffness));
  const cd p = (-c + disc) / (2 * kMass), pc = std::conj(p);
  const cd pair = y * a * a * std::pow(p, n - 1) * (c * p + kStiffness) * std::exp(p * tau) /
                  (kMass * (p - pc) * (p + a) * (p + a));
  return (n == 0 ? y : 0.0) + double_pole.real() + 2 * pair.real();
}

TEST(Transient, RoundedBaseStepOnSdofMatchesResidues) {
  // 1000 steps per undamped period as above; 0.5 s is 5 periods: tolerance 2e-4 Y on the
  // displacement. HHT-alpha's acceleration satisfies the alpha-weighted balance
  // M a_n+1 = f - (1 + alpha) r_n+1 + alpha r_n, i.e. it is about the equilibrium acceleration
  // |alpha| dt earlier: an error up to |alpha| dt max|x^(3)| (first order, gone at alpha = 0)
  // plus the second-order part: tolerance 1.2 |alpha| dt max|x^(3)| + 2e-4 max|x''|.
  const double zeta = 0.05, c = 2 * zeta * std::sqrt(kStiffness * kMass), y = 0.01;
  const double w_ref = 50.0, gamma = 2.0, t0 = 0.02;
  const double period = 2 * kPi / std::sqrt(kStiffness / kMass), a = gamma * w_ref;
  TransientInput in = Input("road", InputShape::kRoundedStep, y);
  in.gamma = gamma;
  in.reference_rad_per_s = w_ref;
  in.start_s = t0;
  TransientSettings s = Settings(period / 1000, 0.5, {in});
  s.output_dofs = {"x", "base"};
  s.output_springs = {"k"};
  const TransientResult r = RunOn(s, Sdof(c, 0.0));
  const TransientDof &x = Dof(r, "x"), &base = Dof(r, "base");
  EXPECT_TRUE(base.enforced);
  double worst_u = 0, worst_a = 0, worst_base = 0, jerk = 0;
  for (size_t j = 0; j < r.time_s.size(); ++j) {
    const double tau = r.time_s[j] - t0;
    worst_u =
        std::max(worst_u, std::fabs(x.displacement[j] - RoundedStepResponse(0, tau, c, y, a)));
    worst_a =
        std::max(worst_a, std::fabs(x.acceleration[j] - RoundedStepResponse(2, tau, c, y, a)));
    jerk = std::max(jerk, std::fabs(RoundedStepResponse(3, tau, c, y, a)));
    const double yb = tau > 0 ? y * (1 - (1 + a * tau) * std::exp(-a * tau)) : 0.0;
    worst_base = std::max(worst_base, std::fabs(base.displacement[j] - yb));
  }
  const double tol_a =
      1.2 * std::fabs(s.alpha) * s.step_s * jerk + 2e-4 * x.acceleration_peak.value;
  RecordProperty("max_displacement_error_over_y", Fmt(worst_u / y, "%.3e"));
  RecordProperty("max_acceleration_error", Fmt(worst_a, "%.3e"));
  RecordProperty("acceleration_tolerance", Fmt(tol_a, "%.3e"));
  EXPECT_LT(worst_u, 2e-4 * y);
  EXPECT_LT(worst_a, tol_a);
  // At alpha = 0 the first-order part goes: the acceleration is good to 2e-4 of its peak.
  TransientSettings s0 = s;
  s0.alpha = 0.0;
  const TransientResult r0 = RunOn(s0, Sdof(c, 0.0));
  double worst_a0 = 0;
  for (size_t j = 0; j < r0.time_s.size(); ++j)
    worst_a0 = std::max(worst_a0, std::fabs(Dof(r0, "x").acceleration[j] -
                                            RoundedStepResponse(2, r0.time_s[j] - t0, c, y, a)));
  RecordProperty("max_acceleration_error_alpha_0", Fmt(worst_a0, "%.3e"));
  EXPECT_LT(worst_a0, 2e-4 * x.acceleration_peak.value);
  EXPECT_LT(worst_base, 1e-15);  // the enforced DOF is the input itself
  // The spring force is k (x - y) + c (x' - y') (tension > 0 with end a = x).
  ASSERT_EQ(r.springs.size(), 1u);
  const size_t mid = r.time_s.size() / 3;
  EXPECT_NEAR(r.springs[0].force[mid],
              kStiffness * (x.displacement[mid] - base.displacement[mid]) +
                  c * (x.velocity[mid] - base.velocity[mid]),
              1e-9 * kStiffness * y);
}

// Complex amplitude U of x(t) = Re(U e^(i w t)) by least squares over the samples in
// [t_end - periods T, t_end] (uniform steps, whole periods: a constant offset drops out).
cd FitPhasor(const std::vector<double>& t, const std::vector<double>& x, double w, double periods) {
  const double from = t.back() - periods * 2 * kPi / w - 1e-12;
  double cc = 0, ss = 0, cs = 0, xc = 0, xs = 0;
  for (size_t j = 0; j < t.size(); ++j) {
    if (t[j] < from) continue;
    const double c = std::cos(w * t[j]), sn = std::sin(w * t[j]);
    cc += c * c, ss += sn * sn, cs += c * sn, xc += x[j] * c, xs += x[j] * sn;
  }
  const double det = cc * ss - cs * cs;
  return {(xc * ss - xs * cs) / det, -(xs * cc - xc * cs) / det};
}

// base --k1, c1-- x1 --k2, c2-- x2 (tests/solve/test_lumped_models.h).
LumpedModel TwoDof() {
  return test::BaseExcitedTwoDof();
}

TEST(Transient, SineSteadyStateMatchesDirectResponse) {
  // Modes at 8.9 and 18.1 Hz with damping ratios 0.042 and 0.085: after 10 s the transient is
  // down by 1e-10. 400 steps per period of the 11 Hz input: tolerance 1e-3 of each amplitude
  // (tests/solve/lumped_time_model_test.cpp measures the same integrator there).
  const double f = 11.0, w = 2 * kPi * f, y = 1e-3;
  TransientInput in = Input("road", InputShape::kSine, y);
  in.frequency_hz = f;
  TransientSettings s = Settings(1.0 / f / 400, 10.0, {in});
  s.output_dofs = {"x1", "x2", "base"};
  s.output_springs = {"k1", "k2"};
  const LumpedModel model = TwoDof();
  const TransientResult r = RunOn(s, model);
  const AssembledLumped a = AssembleLumped(model);
  ExcitationAmplitudes amps(1);
  amps[0] = cd(0.0, -y);  // y sin(w t) = Re(-i y e^(i w t))
  const Eigen::VectorXcd all = ExpandToAllDofs(a, LumpedDirectResponse(a, amps, w), amps);
  for (const TransientDof& d : r.dofs) {
    const cd u = all[a.DofIndex(d.dof)], fitted = FitPhasor(r.time_s, d.displacement, w, 10);
    RecordProperty("relative_error_" + d.dof, Fmt(std::abs(fitted - u) / std::abs(u), "%.3e"));
    EXPECT_LT(std::abs(fitted - u), 1e-3 * std::abs(u)) << d.dof;
  }
  for (const TransientSpring& sp : r.springs) {
    const AssembledSpring& k = a.springs[sp.spring == "k1" ? 0 : 1];
    const cd force = (k.stiffness + cd(0, w * k.damping)) * k.connection.cast<cd>().dot(all);
    const cd fitted = FitPhasor(r.time_s, sp.force, w, 10);
    EXPECT_LT(std::abs(fitted - force), 1e-3 * std::abs(force)) << sp.spring;
  }
}

// SDOF with k (1 + i eta), eta = 0.1, driven at f = 8 Hz below its 10.07 Hz resonance.
struct HystereticCase {
  double f = 8.0, y = 1e-3, eta = 0.1;
  cd Direct() const {
    const AssembledLumped a = AssembleLumped(Sdof(0.0, eta));
    ExcitationAmplitudes amps = ExcitationAmplitudes::Zero(2);
    amps[0] = cd(0.0, -y);
    return LumpedDirectResponse(a, amps, 2 * kPi * f)[0];
  }
  TransientSettings Settings(double end) const {
    TransientInput in = Input("road", InputShape::kSine, y);
    in.frequency_hz = f;
    TransientSettings s = analysis_transient_test::Settings(1.0 / f / 400, end, {in});
    s.output_dofs = {"x"};
    return s;
  }
};

TEST(Transient, EquivalentViscousAtTheReferenceFrequencyEqualsTheHystereticResponse) {
  // c = eta k / (2 pi f_ref) makes k + i w c = k (1 + i eta) at f = f_ref: the same dynamic
  // stiffness, so the same steady state. Damping ratio at f_n: eta f_n / (2 f_ref) = 0.063,
  // decay e^(-0.063 * 63.2 * 6) = 4e-11 after 6 s. Tolerance 1e-3 as for the sine above.
  const HystereticCase hc;
  TransientSettings s = hc.Settings(6.0);
  s.hysteretic = HystereticStandIn::kEquivalentViscous;
  s.reference_hz = hc.f;
  const TransientResult r = RunOn(s, Sdof(0.0, hc.eta));
  ASSERT_EQ(r.stand_ins.size(), 1u);
  EXPECT_NEAR(r.stand_ins[0].equivalent_damping, hc.eta * kStiffness / (2 * kPi * hc.f), 1e-9);
  const cd u = hc.Direct(),
           fitted = FitPhasor(r.time_s, Dof(r, "x").displacement, 2 * kPi * hc.f, 10);
  RecordProperty("relative_error", Fmt(std::abs(fitted - u) / std::abs(u), "%.3e"));
  EXPECT_LT(std::abs(fitted - u), 1e-3 * std::abs(u));
  // Away from f_ref the stand-in is not the hysteretic law: at f_ref = 4 Hz the dashpot is twice
  // as strong, which moves |U| at 8 Hz by well over the tolerance.
  s.reference_hz = 4.0;
  const TransientResult r4 = RunOn(s, Sdof(0.0, hc.eta));
  const cd off = FitPhasor(r4.time_s, Dof(r4, "x").displacement, 2 * kPi * hc.f, 10);
  EXPECT_GT(std::abs(off - u), 1e-2 * std::abs(u));
}

TEST(Transient, MaxwellStandInIsWithinItsReportedFitError) {
  // K_fit = K (1 + e), |e| <= E (the reported max relative error over the band). For the SDOF,
  // U = K Y / (K - w^2 m), so U_fit / U - 1 = -e w^2 m / (K (1 + e) - w^2 m), bounded by
  // E w^2 m / (|K - w^2 m| - E |K|). The integration adds up to 1e-3 (the sine above; the
  // Maxwell element's own step error at 400 steps per period is (w h)^2 / 4 = 6e-5). The slowest
  // relaxation time, 1 / (2 pi 0.5 Hz) = 0.32 s, has decayed e^(-19) after 6 s.
  const HystereticCase hc;
  TransientSettings s = hc.Settings(6.0);
  s.hysteretic = HystereticStandIn::kMaxwell;
  s.band_lo_hz = 5.0;
  s.band_hi_hz = 50.0;
  const TransientResult r = RunOn(s, Sdof(0.0, hc.eta));
  ASSERT_EQ(r.stand_ins.size(), 1u);
  const double e = r.stand_ins[0].error.max_relative;
  EXPECT_GT(e, 0.005);  // the Kramers-Kronig limit: a constant eta is not causal (a few %)
  EXPECT_LT(e, 0.05);
  const double w2m = std::pow(2 * kPi * hc.f, 2) * kMass;
  const cd k(kStiffness, kStiffness * hc.eta);
  const double bound = e * w2m / (std::abs(k - w2m) - e * std::abs(k));
  const cd u = hc.Direct(),
           fitted = FitPhasor(r.time_s, Dof(r, "x").displacement, 2 * kPi * hc.f, 10);
  const double rel = std::abs(fitted / u - 1.0);
  RecordProperty("relative_difference", Fmt(rel, "%.3e"));
  RecordProperty("bound_from_fit_error", Fmt(bound, "%.3e"));
  EXPECT_LT(rel, bound + 1e-3);
  // Sharper: the time-domain element reproduces its own series, K_fit(f) from the reported
  // branches, U = K_fit Y / (K_fit - w^2 m), to the integration tolerance 1e-3.
  const cd k_fit = r.stand_ins[0].series.At(hc.f);
  const cd u_fit = k_fit * cd(0.0, -hc.y) / (k_fit - w2m);
  RecordProperty("relative_error_against_fitted_series",
                 Fmt(std::abs(fitted / u_fit - 1.0), "%.3e"));
  EXPECT_LT(std::abs(fitted - u_fit), 1e-3 * std::abs(u_fit));
}

TEST(Transient, OutputEveryKeepsSamplesButNotPeaks) {
  TransientInput in = Input("road", InputShape::kRoundedStep, 0.01);
  in.gamma = 2.0;
  in.reference_rad_per_s = 50.0;
  TransientSettings s = Settings(1e-3, 0.2, {in});
  s.output_springs = {"k"};
  const LumpedModel m = Sdof(60.0, 0.0);
  const TransientResult all = RunOn(s, m);
  s.output_every = 7;
  const TransientResult some = RunOn(s, m);
  ASSERT_EQ(all.time_s.size(), 201u);  // t = 0 and 200 steps
  // Samples 0, 7, ..., 196 and the last (200).
  ASSERT_EQ(some.time_s.size(), 30u);
  EXPECT_EQ(some.time_s[1], all.time_s[7]);
  EXPECT_EQ(some.time_s.back(), all.time_s.back());
  EXPECT_EQ(some.dofs[0].acceleration[2], all.dofs[0].acceleration[14]);
  EXPECT_EQ(some.springs[0].force.size(), 30u);
  EXPECT_EQ(some.dofs[0].displacement_peak.value, all.dofs[0].displacement_peak.value);
  EXPECT_EQ(some.dofs[0].acceleration_peak.time_s, all.dofs[0].acceleration_peak.time_s);
  EXPECT_EQ(some.springs[0].peak.value, all.springs[0].peak.value);
}

TEST(Transient, HystereticSpringsAreRefusedByName) {
  LumpedModel m = TwoDof();
  m.springs[0].loss_factor = 0.1;
  m.springs[1].loss_factor = 0.05;
  TransientInput in = Input("road", InputShape::kStep, 1e-3);
  in.ramp_s = 0.01;
  const TransientSettings s = Settings(1e-3, 0.1, {in});
  try {
    RunOn(s, m);
    FAIL() << "hysteretic springs accepted";
  } catch (const InputError& err) {
    EXPECT_EQ(err.where(), "test:hysteretic");
    EXPECT_NE(std::string(err.what()).find("k1, k2"), std::string::npos) << err.what();
  }
}

TEST(Transient, BadSettingsNameTheirKey) {
  const auto where_of = [](const TransientSettings& s, const LumpedModel& m) -> std::string {
    try {
      RunOn(s, m);
    } catch (const InputError& e) {
      return e.where();
    }
    return "(no InputError)";
  };
  TransientInput in = Input("road", InputShape::kStep, 1e-3);
  in.ramp_s = 0.01;
  TransientSettings s = Settings(1e-3, 0.1, {in});
  s.inputs[0].excitation = "nowhere";
  s.inputs[0].excitation_where = "test:input.excitation";
  EXPECT_EQ(where_of(s, TwoDof()), "test:input.excitation");
  s = Settings(1e-3, 0.1, {in, in});  // two inputs on one excitation
  EXPECT_EQ(where_of(s, TwoDof()), "test:input.road");
  s = Settings(1e-3, 0.1, {in});
  s.output_dofs = {"x9"};
  EXPECT_EQ(where_of(s, TwoDof()), "test:outputs");
  s.output_dofs = {};
  s.output_springs = {"k9"};
  EXPECT_EQ(where_of(s, TwoDof()), "test:spring_forces");
  s = Settings(1e-3, 0.1, {Input("road", InputShape::kStep, 1e-3)});  // no ramp on a motion
  EXPECT_EQ(where_of(s, TwoDof()), "test:input.road");
  s.model = "other";
  EXPECT_EQ(where_of(s, TwoDof()), "test:model");
}

}  // namespace analysis_transient_test
}  // namespace nvh

namespace nvh {
namespace analysis_transient_test {

TEST(Transient, SpectrogramOfASteadySineSitsOnItsLineWithItsPower) {
  // A 1 mm sine at 30 Hz under the damped SDOF (f_n 10 Hz, zeta 0.15: the start transient is
  // gone after 1 s). In the spectrogram of x's acceleration (Hann, 0.2 s segments: 5 Hz bins,
  // 30 Hz on a bin), every frame after 1 s peaks on the 30 Hz bin, and the frame's PSD summed
  // over bins (x df) is the mean square a^2 / 2 of the steady acceleration amplitude a = w^2 |x|
  // (Parseval with the energy correction; 2 % for the window's leakage into bins summed and the
  // linear resampling, which is exact here: no step was halved).
  const double f = 30.0, w = 2 * kPi * f, c = 0.15 * 2 * std::sqrt(kStiffness * kMass);
  TransientInput in = Input("road", InputShape::kSine, 1e-3);
  in.frequency_hz = f;
  TransientSettings s = Settings(1e-3, 3.0, {in});
  s.output_dofs = {"x"};
  s.spectrogram_dofs = {"x"};
  s.spectrogram_where = "test:spectrogram_dofs";
  s.spectrogram_segment_s = 0.2;
  s.spectrogram_overlap = 0.5;
  const TransientResult r = RunOn(s, Sdof(c, 0.0));
  ASSERT_EQ(r.spectrograms.size(), 1u);
  const StftResult& g = r.spectrograms[0].stft;
  EXPECT_EQ(g.window, "hann");
  EXPECT_EQ(g.settings.segments.segment_length, 200u);
  const double df = g.frequency_hz[1] - g.frequency_hz[0];
  // |x / y| of the base-excited SDOF at 30 Hz: |k + i w c| / |k - w^2 m + i w c|.
  const double t = std::abs(cd(kStiffness, w * c) / cd(kStiffness - w * w * kMass, w * c));
  const double a = w * w * t * 1e-3;
  int frames = 0;
  for (size_t i = 0; i < g.times_s.size(); ++i) {
    if (g.times_s[i] < 1.0) continue;
    const std::vector<double>& p = g.values[i];
    const size_t peak = static_cast<size_t>(std::max_element(p.begin(), p.end()) - p.begin());
    EXPECT_NEAR(g.frequency_hz[peak], f, 1e-9) << g.times_s[i];
    double sum = 0;
    for (double v : p) sum += v * df;
    EXPECT_NEAR(sum, a * a / 2, 0.02 * a * a / 2) << g.times_s[i];
    ++frames;
  }
  EXPECT_GE(frames, 15);
  s.spectrogram_dofs = {"nope"};
  EXPECT_THROW(RunOn(s, Sdof(c, 0.0)), InputError);
}

}  // namespace analysis_transient_test
}  // namespace nvh
