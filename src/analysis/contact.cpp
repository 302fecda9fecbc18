#include "analysis/contact.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "core/constants.h"
#include "core/error.h"

namespace nvh {
namespace {

// Kalker (1990) Table E.3: C11 and C22 for nu = 0, 0.25, 0.5. Rows g = 0.1, 0.2, ..., 1.0;
// table 0 is a/b = g (a < b), table 1 is b/a = g (a > b).
constexpr std::array<std::array<std::array<double, 3>, 10>, 2> kC11{{
    {{{2.51, 3.31, 4.85},
      {2.59, 3.37, 4.81},
      {2.68, 3.44, 4.80},
      {2.78, 3.53, 4.82},
      {2.88, 3.62, 4.83},
      {2.98, 3.72, 4.91},
      {3.09, 3.81, 4.97},
      {3.19, 3.91, 5.05},
      {3.29, 4.01, 5.12},
      {3.40, 4.12, 5.20}}},
    {{{10.7, 11.7, 12.9},
      {6.96, 7.78, 8.82},
      {5.57, 6.34, 7.34},
      {4.84, 5.57, 6.57},
      {4.37, 5.10, 6.11},
      {4.06, 4.78, 5.80},
      {3.82, 4.54, 5.58},
      {3.65, 4.36, 5.42},
      {3.51, 4.22, 5.30},
      {3.40, 4.12, 5.20}}},
}};
constexpr std::array<std::array<std::array<double, 3>, 10>, 2> kC22{{
    {{{2.51, 2.52, 2.53},
      {2.59, 2.63, 2.66},
      {2.68, 2.75, 2.81},
      {2.78, 2.88, 2.98},
      {2.88, 3.01, 3.14},
      {2.98, 3.14, 3.31},
      {3.09, 3.28, 3.48},
      {3.19, 3.41, 3.65},
      {3.29, 3.54, 3.82},
      {3.40, 3.67, 3.98}}},
    {{{10.7, 12.8, 16.0},
      {6.96, 8.14, 9.79},
      {5.57, 6.40, 7.51},
      {4.84, 5.48, 6.31},
      {4.37, 4.90, 5.56},
      {4.06, 4.50, 5.04},
      {3.82, 4.21, 4.67},
      {3.65, 3.99, 4.39},
      {3.51, 3.81, 4.16},
      {3.40, 3.67, 3.98}}},
}};

double KalkerTable(const std::array<std::array<std::array<double, 3>, 10>, 2>& table,
                   double a_over_b, double nu) {
  if (!(a_over_b >= 0.1 - 1e-12 && a_over_b <= 10.0 + 1e-9))
    throw InputError("contact", "contact ellipse ratio a/b = " + std::to_string(a_over_b) +
                                    " is outside Kalker's table (0.1..10)");
  if (!(nu >= 0.0 && nu <= 0.5))
    throw InputError("contact", "Poisson ratio must lie in [0, 0.5] for Kalker's table");
  const int which = a_over_b <= 1.0 ? 0 : 1;
  const double g = std::min(1.0, which == 0 ? a_over_b : 1.0 / a_over_b);
  const double pos = std::clamp(10.0 * g - 1.0, 0.0, 9.0);  // row coordinate
  const int row = std::min(8, static_cast<int>(pos));
  const double t = pos - row;
  std::array<double, 3> c{};
  for (int k = 0; k < 3; ++k)
    c[k] = (1.0 - t) * table[which][row][k] + t * table[which][row + 1][k];
  // Quadratic Lagrange interpolation through nu = 0, 0.25, 0.5.
  const double l0 = (nu - 0.25) * (nu - 0.5) / 0.125;
  const double l1 = nu * (nu - 0.5) / -0.0625;
  const double l2 = nu * (nu - 0.25) / 0.125;
  return l0 * c[0] + l1 * c[1] + l2 * c[2];
}

// Solves [E(e)/g^2 - K(e)] / [K(e) - E(e)] = ratio (> 1) for g = sqrt(1 - e^2) by bisection.
double AxisRatio(double ratio) {
  auto f = [](double g) {
    const double e = std::sqrt(1.0 - g * g);
    const double k = std::comp_ellint_1(e), ee = std::comp_ellint_2(e);
    return (ee / (g * g) - k) / (k - ee);
  };
  double lo = 1e-6, hi = 1.0 - 1e-12;  // f decreases from very large to 1
  for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) > ratio ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// |H|^2 of the isotropic-roughness model for a circular patch of radius a, alpha = k a (see
// contact.h). Small alpha: the exact series 1 - alpha^2/2 + sum_j d_j alpha^(3+2j) (Mellin-Barnes
// residues of the Abel transform of (2 J1(u)/u)^2), summed in long double: its terms grow to
// ~4e11 at alpha = 20 while the sum is ~1e-4, so about 4 of the 19 digits survive there. Large
// alpha: the leading asymptote with the patch-edge ripple from the stationary point at k_y = 0,
// (128 / (15 pi^2 alpha^3)) [1 - (15/16) sqrt(pi/alpha) sin(2 alpha + pi/4)], relative error
// O(alpha^-1), 0.8 % at the join.
double IsotropicCircleFilter(double alpha) {
  constexpr double kJoin = 20.0;
  if (alpha > kJoin) {
    const double ripple = 15.0 / 16.0 * std::sqrt(kPi / alpha) * std::sin(2.0 * alpha + 0.25 * kPi);
    return 128.0 / (15.0 * kPi * kPi * alpha * alpha * alpha) * (1.0 - ripple);
  }
  const long double x = alpha, x2 = x * x;
  // d_0 = 16 Gamma(1/2) Gamma(6) / (sqrt(pi) Gamma(5/2) 2^6 Gamma(7/2)^2 Gamma(9/2))
  //     = 1920 * 64 / (70875 pi^2); d_{j+1}/d_j from the Gamma ratios.
  long double d = 1920.0L * 64.0L / (70875.0L * static_cast<long double>(kPi) * kPi);
  long double term = d * x2 * x, sum = 1.0L - 0.5L * x2;
  for (int j = 0; j < 400; ++j) {
    sum += term;
    const long double jj = j;
    const long double ratio =
        (jj + 0.5L) * (6.0L + 2.0L * jj) * (7.0L + 2.0L * jj) /
        ((jj + 1.0L) * (2.5L + jj) * 4.0L * (3.5L + jj) * (3.5L + jj) * (4.5L + jj));
    term *= -ratio * x2;
    if (jj > x && std::fabs(term) < 1e-21L * std::fabs(sum)) break;
  }
  return static_cast<double>(sum);
}

}  // namespace

double KalkerC11(double a_over_b, double nu) {
  return KalkerTable(kC11, a_over_b, nu);
}
double KalkerC22(double a_over_b, double nu) {
  return KalkerTable(kC22, a_over_b, nu);
}

HertzContact SolveHertz(const ContactParameters& p) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(p.wheel_load)) throw InputError("contact", "wheel load must be > 0 N");
  if (!positive(p.wheel_radius) || !positive(p.rail_head_radius))
    throw InputError("contact", "wheel rolling radius and rail head radius must be > 0 m");
  if (!positive(p.youngs_modulus)) throw InputError("contact", "Young's modulus must be > 0");
  if (!(p.poisson_ratio >= 0.0 && p.poisson_ratio < 0.5))
    throw InputError("contact", "Poisson ratio must lie in [0, 0.5)");
  if (p.wheel_transverse_radius == 0.0 || std::isnan(p.wheel_transverse_radius))
    throw InputError("contact", "wheel transverse radius must be non-zero (inf = flat)");
  const double curv_long = 0.5 / p.wheel_radius;
  const double curv_lat = 0.5 / p.rail_head_radius + 0.5 / p.wheel_transverse_radius;
  if (!(curv_lat > 0.0))
    throw InputError("contact",
                     "the concave wheel tread is more conformal than the rail head "
                     "(lateral relative curvature <= 0): not a Hertz contact");
  const double e_star = p.youngs_modulus / (2.0 * (1.0 - p.poisson_ratio * p.poisson_ratio));
  const double curv_min = std::min(curv_long, curv_lat);
  const double curv_max = std::max(curv_long, curv_lat);
  const double ratio = curv_max / curv_min;
  double major = 0.0, minor = 0.0, approach = 0.0;
  const double f = p.wheel_load;
  if (ratio - 1.0 < 1e-9) {  // circle: a^3 = 3 F R / (4 E*), delta = a^2 / R, R = 1/(2A)
    const double r = 0.5 / curv_min;
    major = minor = std::cbrt(3.0 * f * r / (4.0 * e_star));
    approach = major * major / r;
  } else {
    const double g = AxisRatio(ratio);
    const double e2 = 1.0 - g * g, e = std::sqrt(e2);
    const double k = std::comp_ellint_1(e), ee = std::comp_ellint_2(e);
    major = std::cbrt(3.0 * f * (k - ee) / (2.0 * kPi * e2 * e_star * curv_min));
    minor = g * major;
    approach = 3.0 * f * k / (2.0 * kPi * major * e_star);
  }
  HertzContact h;
  // The major axis lies along the direction of smaller relative curvature.
  const bool long_is_major = curv_long <= curv_lat;
  h.semi_axis_longitudinal = long_is_major ? major : minor;
  h.semi_axis_lateral = long_is_major ? minor : major;
  h.approach = approach;
  h.stiffness = 1.5 * f / approach;
  h.max_pressure = 3.0 * f / (2.0 * kPi * major * minor);
  return h;
}

double ContactFilter(double wavenumber, double semi_axis, ContactFilterModel model) {
  NVH_CHECK(wavenumber >= 0.0 && semi_axis > 0.0, "contact filter needs k >= 0 and a > 0");
  const double ka = wavenumber * semi_axis;
  if (model == ContactFilterModel::kCorrelatedCircle) {
    if (ka < 1e-4) return 1.0 - ka * ka / 4.0;
    const double h = 2.0 * std::cyl_bessel_j(1.0, ka) / ka;
    return h * h;
  }
  return IsotropicCircleFilter(ka);
}

double TangentialContactStiffness(const HertzContact& h, const ContactParameters& p) {
  const double shear = p.youngs_modulus / (2.0 * (1.0 + p.poisson_ratio));
  const double c = std::sqrt(h.semi_axis_longitudinal * h.semi_axis_lateral);
  return 4.0 * shear * c / (2.0 - p.poisson_ratio);
}

double LateralCreepDamping(const HertzContact& h, const ContactParameters& p) {
  if (!(std::isfinite(p.speed) && p.speed > 0.0))
    throw InputError("contact", "rolling speed must be > 0 m/s for the creep damper");
  const double shear = p.youngs_modulus / (2.0 * (1.0 + p.poisson_ratio));
  const double a = h.semi_axis_longitudinal, b = h.semi_axis_lateral;
  return shear * a * b * KalkerC22(a / b, p.poisson_ratio) / p.speed;
}

ContactReceptance ContactReceptanceAt(const HertzContact& h, const ContactParameters& p,
                                      double omega) {
  NVH_CHECK(omega > 0.0, "contact receptance needs omega > 0");
  const std::complex<double> i(0.0, 1.0);
  ContactReceptance r;
  r.vertical = 1.0 / h.stiffness;
  r.lateral =
      1.0 / TangentialContactStiffness(h, p) + 1.0 / (i * omega * LateralCreepDamping(h, p));
  return r;
}

}  // namespace nvh
