// The suspension element in the time domain (analysis/suspension_element_time.h): the chain of
// metal masses and fitted Maxwell springs against the frequency-domain element (exact without
// loss, within the fit error below the first internal resonance with it), and the integrated
// chain against its own frequency response.
#include "analysis/suspension_element_time.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

#include "core/error.h"

namespace nvh {
namespace analysis_suspension_element_time_test {

using Complex = std::complex<double>;

double RelErr(Complex a, Complex b) {
  return std::abs(a - b) / std::abs(b);
}

SuspensionElement Table1(ElementModel model, double loss_factor) {
  LayeredElementSpec spec = MetroSuspensionTable1();
  spec.loss_factor = loss_factor;
  return SuspensionElement(BuildChain(spec, 1.0e6, model));
}

ElementTimeSettings Band(double lo, double hi) {
  ElementTimeSettings s;
  s.where = "test";
  s.lowest_hz = lo;
  s.highest_hz = hi;
  return s;
}

TEST(SuspensionElementTime, WithoutLossTheChainIsTheElement) {
  // eta = 0: the fitted unit law is exactly 1 (k_0 = 1), so only segmentation remains. The
  // mass-spring chain is the element itself (round-off); the wave model's rods become lumped
  // chains with wavenumber error (kw l / n)^2 / 24 <= 0.25^2 / 24 = 0.26 % at the band's top:
  // 0.5 % on K12 up to 500 Hz. (Undamped, K12 has poles and zeros above that, where a relative
  // error is no measure.)
  const SuspensionElement ms = Table1(ElementModel::kMassSpring, 0.0);
  const ElementTimeModel mm = BuildElementTimeModel(ms, Band(10, 2000));
  EXPECT_EQ(mm.springs.size(), 4u);
  for (double f : {10.0, 150.0, 400.0, 900.0, 2000.0}) {
    const TwoPortStiffness a = ElementTimeTwoPort(mm, f), b = ms.At(f);
    EXPECT_LT(RelErr(a.k12, b.k12), 1e-9) << f;
    EXPECT_LT(RelErr(a.k11, b.k11), 1e-9) << f;
    EXPECT_LT(RelErr(a.k22, b.k22), 1e-9) << f;
  }
  const SuspensionElement wave = Table1(ElementModel::kWave, 0.0);
  const ElementTimeModel wm = BuildElementTimeModel(wave, Band(10, 2000));
  for (double f : {10.0, 100.0, 300.0, 500.0}) {
    const TwoPortStiffness a = ElementTimeTwoPort(wm, f), b = wave.At(f);
    EXPECT_LT(RelErr(a.k12, b.k12), 0.005) << f;
  }
}

TEST(SuspensionElementTime, WithLossTheChainIsWithinTheLayerFitTimesTheResonanceGain) {
  // eta = 0.12, fitted over 20-200 Hz. Every spring carries the same relative fit error eps(f)
  // and the masses are exact, so K(w; k (1 + eps)) = (1 + eps) K(w / sqrt(1 + eps); k): to first
  // order dK / K = eps (1 - (w / 2K) dK/dw). Below an internal resonance K ~ K0 / (1 - (w /
  // w_r)^2) and (w / 2K) dK/dw = K / K0 - 1, so |dK / K| <= |eps| (1 + |K / K0 - 1|): the fit
  // error, grown by how far the resonance has lifted K above its static value K0. Held with 20 %
  // for the second-order terms and eps varying with f.
  for (ElementModel model : {ElementModel::kMassSpring, ElementModel::kWave}) {
    const SuspensionElement e = Table1(model, 0.12);
    const ElementTimeModel m = BuildElementTimeModel(e, Band(20, 200));
    double fit = 0;
    for (const FitError& err : m.layer_error) fit = std::max(fit, err.max_relative);
    EXPECT_LT(fit, 0.06);  // a constant loss over one decade: a few per cent (Kramers-Kronig)
    const double k0 = e.StaticStiffness();
    double worst = 0;
    for (double f = 20; f <= 200; f *= 1.05) {
      const Complex k = e.At(f).k12;
      const double bound = fit * (1 + std::abs(k / k0 - 1.0));
      worst = std::max(worst, RelErr(ElementTimeTwoPort(m, f).k12, k) / bound);
    }
    std::printf("%s: layer fit %.4f, worst K12 error / bound %.3f over 20-200 Hz\n",
                ToString(model), fit, worst);
    EXPECT_LT(worst, 1.2) << ToString(model);
  }
}

TEST(SuspensionElementTime, IntegratedChainGivesItsOwnTransferStiffness) {
  // Drive end 1 with a 1 um sine at 120 Hz, hold end 2, integrate (HHT, alpha = 0, 200 steps
  // per period), and read the blocked force at end 2 over the last two periods: its amplitude
  // and phase against K12 of the fitted chain at 120 Hz. Newmark's period error (w dt)^2 / 12 =
  // 8e-5 and the transient (decayed after 30 periods at the chain's damping) bound the
  // difference: 0.5 % in amplitude, 0.01 rad in phase.
  const SuspensionElement e = Table1(ElementModel::kMassSpring, 0.12);
  const ElementTimeModel m = BuildElementTimeModel(e, Band(20, 2000));
  const double f = 120, x = 1e-6, period = 1 / f;
  const TimeDomainModel rig =
      ElementTestRig(m, std::make_shared<SineFunction>(x, f, 0.0, 0.0, "test"), "test");
  HhtSettings h;
  h.where = "test";
  h.step = period / 200;
  h.end_time = 32 * period;
  const TimeHistory th = IntegrateHht(rig, h);
  const size_t last = th.element_names.size() - 1;
  // Project the force on sin and cos over the last two periods (trapezoidal sums).
  double s = 0, c = 0;
  const double w = 2 * std::numbers::pi * f;
  for (size_t i = 1; i < th.time.size(); ++i) {
    if (th.time[i - 1] < 30 * period - 1e-12) continue;
    const double dt = th.time[i] - th.time[i - 1];
    auto add = [&](size_t j, double wgt) {
      const double t = th.time[j], F = th.element_force(static_cast<Eigen::Index>(last),
                                                        static_cast<Eigen::Index>(j));
      s += wgt * F * std::sin(w * t);
      c += wgt * F * std::cos(w * t);
    };
    add(i - 1, dt / 2);
    add(i, dt / 2);
  }
  // F(t) = -(blocked force on end 2): the last spring in tension pulls end 2 with +F, the
  // holding force is -F; K12 = holding force / u1 with the model/stiffness_law.h sign, i.e.
  // F_2 = -K12 u1, so F = K12 u1.
  const Complex measured = Complex(s, c) * (2 / (2 * period)) / x;  // F = Re(K x e^{iwt}) as sin
  const Complex expected = ElementTimeTwoPort(m, f).k12;
  EXPECT_LT(std::abs(std::abs(measured) / std::abs(expected) - 1), 0.005);
  EXPECT_LT(std::abs(std::arg(measured / expected)), 0.01);
  EXPECT_EQ(th.rejected_steps, 0);
}

TEST(SuspensionElementTime, BadBandIsAnInputError) {
  const SuspensionElement e = Table1(ElementModel::kMassSpring, 0.12);
  EXPECT_THROW(BuildElementTimeModel(e, Band(200, 20)), InputError);
}

}  // namespace analysis_suspension_element_time_test
}  // namespace nvh
