// Tests of the wheel/rail contact: Hertz against the circular closed form and Timoshenko &
// Goodier's table of the elliptical coefficients m, n; Kalker's creep coefficients against his
// table and its limits; the contact filter against its limits and a second method (the 2-D
// wavenumber average over the Hertz ellipse, by quadrature); the contact receptances against hand
// formulas.
#include "analysis/contact.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/constants.h"
#include "core/error.h"

namespace nvh {
namespace analysis_contact_test {

ContactParameters Steel(double load, double wheel_radius, double rail_radius, double nu = 0.3) {
  ContactParameters p;
  p.wheel_load = load;
  p.wheel_radius = wheel_radius;
  p.rail_head_radius = rail_radius;
  p.poisson_ratio = nu;
  return p;
}

double EStar(const ContactParameters& p) {
  return p.youngs_modulus / (2.0 * (1.0 - p.poisson_ratio * p.poisson_ratio));
}

TEST(Contact, HertzCircleMatchesClosedForm) {
  // Equal radii give a circle: A = B = 1/(2R), so the equivalent radius is R' = 1/(A + B) = R,
  // a^3 = 3 F R' / (4 E*) and delta = a^2 / R' (Johnson 1985, sec. 4.2). Tolerance 1e-9
  // relative: the code takes this closed form when A = B; it pins units and K_H = 3F/(2 delta).
  const ContactParameters p = Steel(50e3, 0.3, 0.3);
  const HertzContact h = SolveHertz(p);
  const double a = std::cbrt(3.0 * p.wheel_load * 0.3 / (4.0 * EStar(p)));
  EXPECT_NEAR(h.semi_axis_longitudinal / a, 1.0, 1e-9);
  EXPECT_NEAR(h.semi_axis_lateral / a, 1.0, 1e-9);
  EXPECT_NEAR(h.approach / (a * a / 0.3), 1.0, 1e-9);
  EXPECT_NEAR(h.stiffness / (1.5 * p.wheel_load / h.approach), 1.0, 1e-12);
  // A nearly circular ellipse goes through the elliptic-integral branch and must join on.
  const HertzContact near = SolveHertz(Steel(50e3, 0.3, 0.3 * (1.0 + 1e-5)));
  EXPECT_NEAR(near.stiffness / h.stiffness, 1.0, 1e-4);
}

TEST(Contact, HertzEllipseMatchesTimoshenkoGoodierTable) {
  // Timoshenko & Goodier, Theory of Elasticity (1951) sec. 140: a = m [3 F / (4 E* (A+B))]^(1/3),
  // b = n [...]^(1/3), cos(theta) = (B - A)/(A + B). Table: theta = 60 deg m = 1.486,
  // n = 0.717; theta = 30 deg m = 2.731, n = 0.493. Tolerance 0.3 %: the table's 4 digits.
  struct Row {
    double theta_deg, m, n;
  };
  for (const Row row : {Row{60.0, 1.486, 0.717}, Row{30.0, 2.731, 0.493}}) {
    const double c = std::cos(row.theta_deg * kPi / 180.0);
    const double ratio = (1.0 + c) / (1.0 - c);  // B / A
    const double rw = 0.45, rr = rw / ratio;     // A = 1/(2 rw) < B = 1/(2 rr)
    const ContactParameters p = Steel(80e3, rw, rr);
    const HertzContact h = SolveHertz(p);
    const double sum = 0.5 / rw + 0.5 / rr;
    const double scale = std::cbrt(3.0 * p.wheel_load / (4.0 * EStar(p) * sum));
    // The major axis lies along the smaller curvature: along the track here.
    EXPECT_NEAR(h.semi_axis_longitudinal / scale / row.m, 1.0, 3e-3) << row.theta_deg;
    EXPECT_NEAR(h.semi_axis_lateral / scale / row.n, 1.0, 3e-3) << row.theta_deg;
    std::printf("  theta %2.0f deg: m = %.4f (table %.3f), n = %.4f (table %.3f)\n", row.theta_deg,
                h.semi_axis_longitudinal / scale, row.m, h.semi_axis_lateral / scale, row.n);
  }
}

TEST(Contact, HertzStiffnessScalesWithLoadToTheOneThird) {
  // delta ~ F^(2/3) so K_H = 3F/(2 delta) ~ F^(1/3): exact power law, rounding tolerance.
  const HertzContact h1 = SolveHertz(Steel(40e3, 0.42, 0.3));
  const HertzContact h2 = SolveHertz(Steel(80e3, 0.42, 0.3));
  EXPECT_NEAR(h2.stiffness / h1.stiffness, std::cbrt(2.0), 1e-9);
  // Metro wheel (R 0.42 m) on a 0.3 m crown: wheel curvature is smaller, so the ellipse is
  // longer along the track. K_H of order 1e9 N/m (Thompson 2009 ch. 5 quotes ~1.1-1.4e9 N/m
  // for main-line loads); the band below is a sanity check only.
  const HertzContact h = SolveHertz(Steel(50e3, 0.42, 0.3));
  EXPECT_GT(h.semi_axis_longitudinal, h.semi_axis_lateral);
  EXPECT_GT(h.stiffness, 0.7e9);
  EXPECT_LT(h.stiffness, 1.8e9);
  std::printf(
      "  F 50 kN, R_w 0.42 m, R_r 0.30 m: a = %.2f mm, b = %.2f mm, delta = %.1f um, "
      "K_H = %.3g N/m, p0 = %.0f MPa\n",
      h.semi_axis_longitudinal * 1e3, h.semi_axis_lateral * 1e3, h.approach * 1e6, h.stiffness,
      h.max_pressure * 1e-6);
  EXPECT_THROW(SolveHertz(Steel(-1.0, 0.42, 0.3)), InputError);
  ContactParameters concave = Steel(50e3, 0.42, 0.3);
  concave.wheel_transverse_radius = -0.25;  // more conformal than the rail crown
  EXPECT_THROW(SolveHertz(concave), InputError);
}

TEST(Contact, KalkerCoefficientsAgainstTableAndLimits) {
  // Kalker (1990) Table E.3 at a/b = 1, nu = 0.25: C11 = 4.12, C22 = 3.67 (table values,
  // exact). nu = 0: C11 = C22 by symmetry of the theory. a/b -> 0: C22 -> pi^2/4 and
  // C11 -> pi^2/(4 (1 - nu)) (Kalker's asymptotes); at a/b = 0.1 the table is 2.1 % (C22 2.52
  // vs 2.47) above its limit, hence 3 %.
  EXPECT_NEAR(KalkerC22(1.0, 0.25), 3.67, 1e-12);
  EXPECT_NEAR(KalkerC11(1.0, 0.25), 4.12, 1e-12);
  EXPECT_NEAR(KalkerC22(2.0, 0.5), 5.56, 1e-12);  // b/a = 0.5 row
  for (double g : {0.3, 0.77, 1.0, 1.6, 4.0})
    EXPECT_NEAR(KalkerC11(g, 0.0), KalkerC22(g, 0.0), 1e-12);
  EXPECT_NEAR(KalkerC22(0.1, 0.25) / (kPi * kPi / 4.0), 1.0, 0.03);
  EXPECT_NEAR(KalkerC11(0.1, 0.25) / (kPi * kPi / 3.0), 1.0, 0.03);
  EXPECT_THROW(KalkerC22(0.05, 0.3), InputError);
  EXPECT_THROW(KalkerC22(1.0, 0.6), InputError);
}

// Second method for the contact filter: the 2-D wavenumber average of the model itself,
//     |H(kx)|^2 = int S2(kx, ky) |W(kx, ky)|^2 dky / int S2(kx, ky) dky,
// S2 ~ (kx^2 + ky^2)^-2 (isotropic, 1-D spectrum ~ k^-3; the constant cancels), W = 2 J1(q)/q with
// q^2 = (kx a)^2 + (ky b)^2 (uniform weighting over the ellipse a x b). ky = kx tan(theta) maps
// both integrals to [0, pi/2) with weight cos^2(theta); composite Simpson, 600 panels.
double FilterByWavenumberQuadrature(double k, double a, double b) {
  const int n = 600;
  const double h = 0.5 * kPi / n;
  double num = 0.0, den = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double th = i * h, c = std::cos(th);
    const double wgt = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    if (i == n) continue;  // cos^2 -> 0 and W -> 0 at pi/2
    const double ky = k * std::tan(th);
    const double q = std::hypot(k * a, ky * b);
    const double w = q < 1e-8 ? 1.0 : 2.0 * std::cyl_bessel_j(1.0, q) / q;
    num += wgt * c * c * w * w;
    den += wgt * c * c;
  }
  return num / den;
}

double Db(double x) {
  return 10.0 * std::log10(x);
}

// Mean of f(k) over a base-10 one-third-octave band in frequency at speed v: midpoint rule in
// ln f, 8 points (the same rule for both methods).
template <class Fn>
double BandMean(double fc, double v, Fn f) {
  const int m = 8;
  const double lo = std::log(fc * std::pow(10.0, -0.05)), hi = std::log(fc * std::pow(10.0, 0.05));
  double s = 0.0;
  for (int i = 0; i < m; ++i) s += f(2.0 * kPi * std::exp(lo + (i + 0.5) * (hi - lo) / m) / v);
  return s / m;
}

TEST(Contact, ContactFilterClosedFormMatchesCircleQuadrature) {
  // b = a: the closed form and the wavenumber quadrature describe the same circle, so they must
  // agree pointwise. alpha <= 20 (series): 0.005 dB, the long-double series keeps ~4 digits at
  // alpha = 20 (terms ~4e11, sum ~1e-4) and Simpson's error is far smaller. alpha > 20
  // (asymptote with the edge ripple): 0.1 dB, the dropped terms are O(1/alpha) relative, ~1 %
  // at the join.
  const double a = 5e-3;
  for (double alpha : {0.05, 0.3, 1.0, 2.0, 3.8317, 5.0, 8.0, 12.0, 16.0, 19.9}) {
    EXPECT_NEAR(Db(ContactFilter(alpha / a, a)), Db(FilterByWavenumberQuadrature(alpha / a, a, a)),
                0.005)
        << alpha;
  }
  for (double alpha : {20.1, 25.0, 30.0, 45.0, 60.0}) {
    EXPECT_NEAR(Db(ContactFilter(alpha / a, a)), Db(FilterByWavenumberQuadrature(alpha / a, a, a)),
                0.1)
        << alpha;
  }
}

TEST(Contact, ContactFilterLimits) {
  const double a = 6e-3;
  // ka -> 0: no filtering; the series 1 - alpha^2/2 + d0 alpha^3, d0 = 1920*64/(70875 pi^2),
  // next term O(alpha^5): 1e-12 at alpha = 1e-2.
  EXPECT_NEAR(ContactFilter(1e-3, a), 1.0, 1e-6);
  EXPECT_NEAR(ContactFilter(1e-3, a, ContactFilterModel::kCorrelatedCircle), 1.0, 1e-6);
  const double al = 1e-2, d0 = 1920.0 * 64.0 / (70875.0 * kPi * kPi);
  EXPECT_NEAR(ContactFilter(al / a, a), 1.0 - 0.5 * al * al + d0 * al * al * al, 1e-12);
  // ka >> 1: band means of the quadrature (independent of the closed form) approach
  // 128/(15 pi^2 alpha^3); the edge ripple (15/16) sqrt(pi/alpha) sin(2 alpha + pi/4) averages
  // out over a one-third-octave band (~7 periods at alpha = 100), leaving < 1 %; tolerance 2 %.
  const double v = 1.0;  // k = 2 pi f: band of alpha centred on 100
  const double fc = 100.0 / (2.0 * kPi * a);
  const double quad =
      BandMean(fc, v, [&](double k) { return FilterByWavenumberQuadrature(k, a, a); });
  const double asym = BandMean(fc, v, [&](double k) {
    const double x = k * a;
    return 128.0 / (15.0 * kPi * kPi * x * x * x);
  });
  EXPECT_NEAR(quad / asym, 1.0, 0.02);
  // Correlated circle: first zero of J1 at ka = 3.8317.
  EXPECT_NEAR(ContactFilter(3.831706 / a, a, ContactFilterModel::kCorrelatedCircle), 0.0, 1e-12);
  std::printf(
      "  isotropic |H|^2 at ka = 1, 2, 5: %.2f, %.2f, %.2f dB; band mean at ka 100 / "
      "asymptote = %.4f\n",
      Db(ContactFilter(1.0 / a, a)), Db(ContactFilter(2.0 / a, a)), Db(ContactFilter(5.0 / a, a)),
      quad / asym);
}

TEST(Contact, ContactFilterClosedFormAgainstEllipseAverageInBands) {
  // The shipped contact (50 kN, wheel 0.43 m, rail crown 0.30 m): the product's closed form
  // (circle of radius a) against the 2-D wavenumber average over the true Hertz ellipse (a, b),
  // band means 100 Hz - 5 kHz at 50 and 100 km/h. Tolerance 1 dB per band: the closed form
  // neglects b; with b = 0.8 a the ellipse filters less, by the small-ka coefficient
  // (a^2 + b^2)/4 against a^2/2 and by 0.37 dB in the large-ka asymptote (int (1-s^2)^2
  // (1 - (1 - b^2/a^2) s^2)^-1.5 ds against 8/15).
  const HertzContact h = SolveHertz(Steel(50e3, 0.43, 0.30));
  const double a = h.semi_axis_longitudinal, b = h.semi_axis_lateral;
  std::printf("  a = %.3f mm, b = %.3f mm; band: closed form / ellipse quadrature (dB)\n", a * 1e3,
              b * 1e3);
  for (double kmh : {50.0, 100.0}) {
    const double v = kmh / 3.6;
    double worst = 0.0, worst_fc = 0.0;
    for (int n = 20; n <= 37; ++n) {
      const double fc = std::pow(10.0, n / 10.0);
      const double closed = BandMean(fc, v, [&](double k) { return ContactFilter(k, a); });
      const double numeric =
          BandMean(fc, v, [&](double k) { return FilterByWavenumberQuadrature(k, a, b); });
      const double diff = Db(closed) - Db(numeric);
      EXPECT_NEAR(diff, 0.0, 1.0) << kmh << " km/h, " << fc << " Hz";
      if (std::fabs(diff) > std::fabs(worst)) worst = diff, worst_fc = fc;
      if (n % 3 == 2)
        std::printf("    %3.0f km/h %6.0f Hz: %7.2f / %7.2f\n", kmh, fc, Db(closed), Db(numeric));
    }
    std::printf("  %3.0f km/h: worst band difference %+.2f dB at %.0f Hz\n", kmh, worst, worst_fc);
  }
}

TEST(Contact, ContactReceptancesMatchHandFormulas) {
  // Circular contact, nu = 0.25, so C22 = 3.67 straight from Kalker's table; c = G a^2 C22 / V,
  // K_t = 4 G a / (2 - nu); alpha_lat = 1/K_t + 1/(i w c). Tolerance 1e-12 relative.
  ContactParameters p = Steel(50e3, 0.3, 0.3, 0.25);
  p.speed = 15.0;
  const HertzContact h = SolveHertz(p);
  const double g = p.youngs_modulus / 2.5, a = h.semi_axis_longitudinal;
  const double c = g * a * a * 3.67 / p.speed, kt = 4.0 * g * a / 1.75;
  EXPECT_NEAR(LateralCreepDamping(h, p) / c, 1.0, 1e-12);
  EXPECT_NEAR(TangentialContactStiffness(h, p) / kt, 1.0, 1e-12);
  const double w = 2.0 * kPi * 300.0;
  const ContactReceptance r = ContactReceptanceAt(h, p, w);
  EXPECT_NEAR(std::abs(r.vertical * h.stiffness - 1.0), 0.0, 1e-12);
  const std::complex<double> expected = 1.0 / kt + 1.0 / (std::complex<double>(0.0, w) * c);
  EXPECT_NEAR(std::abs(r.lateral / expected - 1.0), 0.0, 1e-12);
  // The creep term dominates at low frequency and fades at high frequency.
  const double w_equal = kt / c;  // |1/(i w c)| = 1/K_t
  std::printf("  creep damper c = %.3g N s/m, K_t = %.3g N/m: creep = contact spring at %.0f Hz\n",
              c, kt, w_equal / (2.0 * kPi));
  p.speed = 0.0;
  EXPECT_THROW(LateralCreepDamping(h, p), InputError);
}

}  // namespace analysis_contact_test
}  // namespace nvh
