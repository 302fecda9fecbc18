#include "analysis/track.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "core/constants.h"
#include "core/error.h"

namespace nvh {
namespace {

using cd = std::complex<double>;
constexpr int kHalfBand = 3;  // rail DOFs couple to at most 3 neighbours
constexpr int kBandWidth = 2 * kHalfBand + 1;

// Band LU with partial pivoting of a complex matrix with kl = ku = kHalfBand (LAPACK gbtrf
// layout: row interchanges widen the upper band to kl + ku).
class BandedLu {
 public:
  explicit BandedLu(int n) : n_(n), ab_(static_cast<std::size_t>(n) * kLd), piv_(n) {}
  cd& At(int i, int j) { return ab_[static_cast<std::size_t>(j) * kLd + kKu + i - j]; }
  cd At(int i, int j) const { return ab_[static_cast<std::size_t>(j) * kLd + kKu + i - j]; }
  void Clear() { std::fill(ab_.begin(), ab_.end(), cd(0.0)); }

  // Returns false on an exactly zero pivot.
  bool Factor() {
    for (int j = 0; j < n_; ++j) {
      const int last = std::min(n_ - 1, j + kHalfBand);
      int p = j;
      for (int i = j + 1; i <= last; ++i)
        if (std::abs(At(i, j)) > std::abs(At(p, j))) p = i;
      if (At(p, j) == cd(0.0)) return false;
      piv_[j] = p;
      const int cmax = std::min(n_ - 1, j + kKu);
      if (p != j)
        for (int c = j; c <= cmax; ++c) std::swap(At(p, c), At(j, c));
      const cd inv = 1.0 / At(j, j);
      for (int i = j + 1; i <= last; ++i) {
        const cd l = At(i, j) * inv;
        At(i, j) = l;
        if (l == cd(0.0)) continue;
        for (int c = j + 1; c <= cmax; ++c) At(i, c) -= l * At(j, c);
      }
    }
    return true;
  }

  void Solve(std::vector<cd>& b) const {
    for (int j = 0; j < n_; ++j) {
      if (piv_[j] != j) std::swap(b[j], b[piv_[j]]);
      const int last = std::min(n_ - 1, j + kHalfBand);
      for (int i = j + 1; i <= last; ++i) b[i] -= At(i, j) * b[j];
    }
    for (int j = n_ - 1; j >= 0; --j) {
      b[j] /= At(j, j);
      for (int i = std::max(0, j - kKu); i < j; ++i) b[i] -= At(i, j) * b[j];
    }
  }

 private:
  static constexpr int kKu = 2 * kHalfBand;        // upper band after pivoting
  static constexpr int kLd = kKu + kHalfBand + 1;  // rows of band storage
  int n_;
  std::vector<cd> ab_;
  std::vector<int> piv_;
};

struct Section {
  double ei, kga, rho_a, rho_i;
};

Section SectionOf(const TrackParameters& p, RailDirection d) {
  const RailPlane& pl = Plane(p, d);
  return {p.youngs_modulus * pl.second_moment, pl.shear_coefficient * p.shear_modulus * p.area,
          p.density * p.area, p.density * pl.second_moment};
}

// Timoshenko element (interdependent interpolation), DOFs (w1, psi1, w2, psi2).
using Mat4 = std::array<std::array<double, 4>, 4>;

Mat4 ElementStiffness(const Section& s, double h) {
  const double phi = 12.0 * s.ei / (s.kga * h * h);
  const double c = s.ei / ((1.0 + phi) * h * h * h);
  const double a = 12.0, b = 6.0 * h, d = (4.0 + phi) * h * h, e = (2.0 - phi) * h * h;
  Mat4 k{{{a, b, -a, b}, {b, d, -b, e}, {-a, -b, a, -b}, {b, e, -b, d}}};
  for (auto& row : k)
    for (double& v : row) v *= c;
  return k;
}

Mat4 ElementMass(const Section& s, double h) {
  const double phi = 12.0 * s.ei / (s.kga * h * h);
  const double q = (1.0 + phi) * (1.0 + phi);
  const double p2 = phi * phi;
  const double m11 = 13.0 / 35 + 7.0 * phi / 10 + p2 / 3;
  const double m12 = (11.0 / 210 + 11.0 * phi / 120 + p2 / 24) * h;
  const double m13 = 9.0 / 70 + 3.0 * phi / 10 + p2 / 6;
  const double m14 = -(13.0 / 420 + 3.0 * phi / 40 + p2 / 24) * h;
  const double m22 = (1.0 / 105 + phi / 60 + p2 / 120) * h * h;
  const double m24 = -(1.0 / 140 + phi / 60 + p2 / 120) * h * h;
  const Mat4 mt{
      {{m11, m12, m13, m14}, {m12, m22, -m14, m24}, {m13, -m14, m11, -m12}, {m14, m24, -m12, m22}}};
  const double r11 = 6.0 / 5, r12 = (1.0 / 10 - phi / 2) * h;
  const double r22 = (2.0 / 15 + phi / 6 + p2 / 3) * h * h;
  const double r24 = (-1.0 / 30 - phi / 6 + p2 / 6) * h * h;
  const Mat4 mr{{{r11, r12, -r11, r12},
                 {r12, r22, -r12, r24},
                 {-r11, -r12, r11, -r12},
                 {r12, r24, -r12, r22}}};
  Mat4 m{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) m[i][j] = s.rho_a * h / q * mt[i][j] + s.rho_i / (q * h) * mr[i][j];
  return m;
}

// Roots mu = lambda^2 of the Timoshenko beam on foundation s (see ContinuousRailReceptance).
std::array<cd, 2> WaveRoots(const Section& s, cd ei, cd kga, cd found, double w) {
  const cd q = s.rho_a * w * w - found;
  const cd a2 = -kga * ei;
  const cd a1 = -(kga * s.rho_i * w * w + q * ei);
  const cd a0 = q * (kga - s.rho_i * w * w);
  const cd disc = std::sqrt(a1 * a1 - 4.0 * a2 * a0);
  // Numerically stable quadratic roots.
  const cd t = -0.5 * (a1 + (std::real(std::conj(a1) * disc) >= 0.0 ? disc : -disc));
  return {t / a2, a0 / t};
}

}  // namespace

const RailPlane& Plane(const TrackParameters& p, RailDirection d) {
  return d == RailDirection::kVertical ? p.vertical : p.lateral;
}

void ValidateTrack(const TrackParameters& p) {
  const auto pos = [](double v) { return std::isfinite(v) && v > 0.0; };
  const auto nonneg = [](double v) { return std::isfinite(v) && v >= 0.0; };
  auto need = [](bool ok, const std::string& what) {
    if (!ok) throw InputError("track", what);
  };
  need(pos(p.youngs_modulus), "youngs_modulus must be > 0 Pa");
  need(pos(p.shear_modulus), "shear_modulus must be > 0 Pa");
  need(pos(p.density), "density must be > 0 kg/m^3");
  need(pos(p.area), "area must be > 0 m^2");
  need(nonneg(p.rail_loss_factor), "rail_loss_factor must be >= 0");
  for (const auto* pl : {&p.vertical, &p.lateral}) {
    const std::string n = pl == &p.vertical ? "vertical." : "lateral.";
    need(pos(pl->second_moment), n + "second_moment must be > 0 m^4");
    need(pos(pl->shear_coefficient), n + "shear_coefficient must be > 0");
    need(pos(pl->pad_stiffness), n + "pad_stiffness must be > 0 N/m");
    need(nonneg(pl->pad_loss_factor), n + "pad_loss_factor must be >= 0");
    need(pos(pl->ballast_stiffness), n + "ballast_stiffness must be > 0 N/m");
    need(nonneg(pl->ballast_loss_factor), n + "ballast_loss_factor must be >= 0");
  }
  need(nonneg(p.sleeper_mass), "sleeper_mass must be >= 0 kg");
  need(pos(p.sleeper_spacing), "sleeper_spacing must be > 0 m");
  need(p.absorbing_bays >= 0, "absorbing_bays must be >= 0");
  need(p.bays >= 2 * p.absorbing_bays + 4,
       "bays must be at least 2 absorbing_bays + 4 (got " + std::to_string(p.bays) + ")");
  need(p.elements_per_bay == 0 || (p.elements_per_bay >= 8 && p.elements_per_bay % 2 == 0),
       "elements_per_bay must be 0 (automatic) or an even number >= 8");
  need(nonneg(p.absorbing_loss_factor), "absorbing_loss_factor must be >= 0");
}

cd SupportStiffness(const TrackParameters& p, RailDirection d, double omega) {
  const RailPlane& pl = Plane(p, d);
  const cd i(0.0, 1.0);
  const cd kp = pl.pad_stiffness * (1.0 + i * pl.pad_loss_factor);
  const cd kb = pl.ballast_stiffness * (1.0 + i * pl.ballast_loss_factor);
  const cd lower = kb - p.sleeper_mass * omega * omega;
  return kp * lower / (kp + lower);
}

double FreeRailWavenumber(const TrackParameters& p, RailDirection d, double frequency_hz) {
  const Section s = SectionOf(p, d);
  const auto mu = WaveRoots(s, s.ei, s.kga, 0.0, kTwoPi * frequency_hz);
  // The propagating wave has mu = -k^2 < 0; take the most negative real root.
  return std::sqrt(std::max(-std::real(mu[0]), -std::real(mu[1])));
}

cd ContinuousRailReceptance(const TrackParameters& p, RailDirection d, double frequency_hz,
                            double distance) {
  ValidateTrack(p);
  NVH_CHECK(distance >= 0.0 && std::isfinite(distance), "distance must be >= 0");
  const Section s = SectionOf(p, d);
  const double w = kTwoPi * frequency_hz;
  const cd i(0.0, 1.0);
  const cd damp = 1.0 + i * p.rail_loss_factor;
  const cd ei = s.ei * damp, kga = s.kga * damp;
  const cd found = SupportStiffness(p, d, w) / p.sleeper_spacing;
  const auto mu = WaveRoots(s, ei, kga, found, w);
  // For x > 0: w = sum A_j e^{lambda_j x}, psi = sum r_j A_j e^{lambda_j x}, Re lambda < 0.
  // Symmetry psi(0) = 0; shear force kGA (w' - psi)(0+) = -F/2 with F = 1.
  std::array<cd, 2> lam{}, r{};
  for (int j = 0; j < 2; ++j) {
    lam[j] = -std::sqrt(mu[j]);
    r[j] = kga * lam[j] / (kga - s.rho_i * w * w - ei * lam[j] * lam[j]);
  }
  const cd rhs = -0.5 / kga;
  const cd det = r[0] * lam[1] - r[1] * lam[0];
  const cd a0 = -r[1] * rhs / det, a1 = r[0] * rhs / det;
  return a0 * std::exp(lam[0] * distance) + a1 * std::exp(lam[1] * distance);
}

double PinnedPinnedFrequency(const TrackParameters& p, RailDirection d) {
  ValidateTrack(p);
  const RailPlane& pl = Plane(p, d);
  const double k = std::numbers::pi / p.sleeper_spacing;
  const double kg = pl.shear_coefficient * p.shear_modulus;
  const double rho = p.density, e = p.youngs_modulus, in = pl.second_moment;
  const double a = rho * rho * in / kg;
  const double b = rho * p.area + rho * in * k * k * (1.0 + e / kg);
  const double c = e * in * k * k * k * k;
  const double w2 = (b - std::sqrt(b * b - 4.0 * a * c)) / (2.0 * a);
  return std::sqrt(w2) / kTwoPi;
}

DiscreteTrack::DiscreteTrack(const TrackParameters& p, RailDirection d, double max_frequency_hz,
                             LoadPosition load)
    : p_(p), dir_(d) {
  ValidateTrack(p);
  if (!(std::isfinite(max_frequency_hz) && max_frequency_hz > 0.0))
    throw InputError("track", "maximum frequency must be > 0 Hz");
  per_bay_ = p.elements_per_bay;
  if (per_bay_ == 0) {
    // At least 12 elements per bending wavelength at f_max, at least 8 per bay, even.
    const double lambda = kTwoPi / FreeRailWavenumber(p, d, max_frequency_hz);
    per_bay_ = std::max(8, static_cast<int>(std::ceil(12.0 * p.sleeper_spacing / lambda)));
    per_bay_ += per_bay_ % 2;
  }
  elements_ = per_bay_ * p.bays;
  h_ = p.sleeper_spacing / per_bay_;
  load_node_ = per_bay_ * (p.bays / 2) + (load == LoadPosition::kMidSpan ? per_bay_ / 2 : 0);
  for (int b = 0; b <= p.bays; ++b) sleeper_nodes_.push_back(b * per_bay_);

  const Section s = SectionOf(p, d);
  const Mat4 ke = ElementStiffness(s, h_);
  const Mat4 me = ElementMass(s, h_);
  const int n = Unknowns();
  k_.assign(static_cast<std::size_t>(n) * kBandWidth, 0.0);
  hloss_ = k_;
  m_ = k_;
  const double length = p.bays * p.sleeper_spacing;
  const double zone = p.absorbing_bays * p.sleeper_spacing;
  for (int e = 0; e < elements_; ++e) {
    const double xc = (e + 0.5) * h_;
    const double from_end = std::min(xc, length - xc);
    double eta = p.rail_loss_factor;
    if (zone > 0.0 && from_end < zone) {
      const double t = 1.0 - from_end / zone;
      eta += (p.absorbing_loss_factor - p.rail_loss_factor) * t * t;
    }
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) {
        const int i = 2 * e + a, j = 2 * e + b;
        const std::size_t at = static_cast<std::size_t>(i) * kBandWidth + (j - i + kHalfBand);
        k_[at] += ke[a][b];
        hloss_[at] += eta * ke[a][b];
        m_[at] += me[a][b];
      }
  }
}

double DiscreteTrack::MaxOffset() const {
  const int zone_start = per_bay_ * (p_.bays - p_.absorbing_bays);
  return (zone_start - load_node_) * h_;
}

std::vector<cd> DiscreteTrack::Receptances(double frequency_hz,
                                           std::span<const double> offsets) const {
  NVH_CHECK(frequency_hz > 0.0 && std::isfinite(frequency_hz), "frequency must be > 0");
  std::vector<int> nodes;
  for (double x : offsets) {
    if (!(x >= 0.0 && x <= MaxOffset()))
      throw InputError("track", "receptance offset " + std::to_string(x) + " m is outside 0.." +
                                    std::to_string(MaxOffset()) +
                                    " m (model length minus absorbing zone)");
    nodes.push_back(load_node_ + static_cast<int>(std::lround(x / h_)));
  }
  const double w = kTwoPi * frequency_hz;
  const int n = Unknowns();
  BandedLu lu(n);
  for (int i = 0; i < n; ++i)
    for (int j = std::max(0, i - kHalfBand); j <= std::min(n - 1, i + kHalfBand); ++j) {
      const std::size_t at = static_cast<std::size_t>(i) * kBandWidth + (j - i + kHalfBand);
      lu.At(i, j) = cd(k_[at] - w * w * m_[at], hloss_[at]);
    }
  const cd support = SupportStiffness(p_, dir_, w);
  for (int node : sleeper_nodes_) lu.At(2 * node, 2 * node) += support;
  if (!lu.Factor())
    throw SolveError("track (" +
                     std::string(dir_ == RailDirection::kVertical ? "vertical" : "lateral") +
                     ") at " + std::to_string(frequency_hz) +
                     " Hz: zero pivot in the banded rail matrix; check the support and rail "
                     "parameters");
  std::vector<cd> x(n, cd(0.0));
  x[2 * load_node_] = 1.0;
  lu.Solve(x);
  std::vector<cd> out;
  out.reserve(nodes.size());
  for (int node : nodes) out.push_back(x[2 * node]);
  return out;
}

cd DiscreteTrack::PointReceptance(double frequency_hz) const {
  const double zero = 0.0;
  return Receptances(frequency_hz, std::span<const double>(&zero, 1))[0];
}

}  // namespace nvh
