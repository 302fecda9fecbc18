// Tests of the rail receptance model: the continuous-support closed form against the Euler
// beam on a Winkler foundation; the discrete (FE, banded) model against the continuous one
// well below the pinned-pinned frequency, its pinned-pinned peak against the Timoshenko
// closed form, its low-frequency limit, and its convergence with track length and mesh.
#include "analysis/track.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "analysis/structure_borne_noise.h"
#include "core/constants.h"
#include "core/error.h"

namespace nvh {
namespace analysis_track_test {

double Db(std::complex<double> a, std::complex<double> b) {
  return 20.0 * std::log10(std::abs(a) / std::abs(b));
}

std::vector<double> LogGrid(double f0, double f1, int n) {
  std::vector<double> f(n);
  for (int i = 0; i < n; ++i) f[i] = f0 * std::pow(f1 / f0, i / (n - 1.0));
  return f;
}

TEST(Track, ContinuousClosedFormReducesToEulerWinkler) {
  // With kappa G -> infinity and no rotary inertia the Timoshenko rail on a continuous
  // foundation is the Euler beam on a Winkler foundation: alpha = 1 / (8 E I beta^3),
  // beta^4 = (s - m w^2) / (4 E I) (complex; Thompson 2009 ch. 3).
  TrackParameters p;
  p.rail_loss_factor = 0.0;
  p.shear_modulus = 81e9 * 1e9;
  p.density = 7850.0;
  for (double f : {1.0, 60.0, 150.0}) {
    // Rotary inertia cannot be switched off through the parameters; up to 150 Hz it changes
    // the receptance by < 0.2 % (0.27 % at 250 Hz, 0.3 % at 400 Hz): tolerance 2e-3.
    const double w = 2.0 * kPi * f;
    const double ei = p.youngs_modulus * p.vertical.second_moment;
    const std::complex<double> s =
        SupportStiffness(p, RailDirection::kVertical, w) / p.sleeper_spacing;
    const std::complex<double> q = (s - p.density * p.area * w * w) / (4.0 * ei);
    // Root beta with Re > 0 of beta^4 = q whose decaying pair e^{-beta(1 -+ i)x} matches the
    // static solution; alpha = 1/(8 EI beta^3) holds for the principal fourth root.
    const std::complex<double> beta = std::pow(q, 0.25);
    const std::complex<double> euler = 1.0 / (8.0 * ei * beta * beta * beta);
    const std::complex<double> timo = ContinuousRailReceptance(p, RailDirection::kVertical, f);
    EXPECT_NEAR(std::abs(timo / euler - 1.0), 0.0, 2e-3) << f;
  }
}

// Support per-metre values of track p scaled to sleeper spacing d (same smeared foundation).
TrackParameters Smeared(TrackParameters p, double d) {
  const double s = d / p.sleeper_spacing;
  p.sleeper_spacing = d;
  p.sleeper_mass *= s;
  for (RailPlane* pl : {&p.vertical, &p.lateral}) {
    pl->pad_stiffness *= s;
    pl->ballast_stiffness *= s;
  }
  p.bays = static_cast<int>(std::lround(p.bays / s));
  p.absorbing_bays = static_cast<int>(std::lround(p.absorbing_bays / s));
  return p;
}

const char* Name(RailDirection d) {
  return d == RailDirection::kVertical ? "vertical" : "lateral";
}

TEST(Track, SupportStiffnessClosedForm) {
  // K_s(0) = series(k_p, k_b) with complex k (1 + i eta); at w^2 = k_b / m_s (real parts) the
  // sleeper-ballast branch is i eta_b k_b. Exact algebra, rounding tolerance.
  const TrackParameters p;
  const std::complex<double> i(0.0, 1.0);
  const std::complex<double> kp = 800e6 * (1.0 + 0.2 * i), kb = 100e6 * (1.0 + 1.0 * i);
  EXPECT_NEAR(
      std::abs(SupportStiffness(p, RailDirection::kVertical, 0.0) / (kp * kb / (kp + kb)) - 1.0),
      0.0, 1e-14);
  const double w = std::sqrt(100e6 / p.sleeper_mass);
  const std::complex<double> lower = i * 100e6;
  EXPECT_NEAR(
      std::abs(SupportStiffness(p, RailDirection::kVertical, w) / (kp * lower / (kp + lower)) -
               1.0),
      0.0, 1e-12);
}

TEST(Track, FreeRailMatchesInfiniteTimoshenkoBeam) {
  // With the pads made negligible (1 N/m) the discrete model is a long free damped rail: its
  // point receptance must match the infinite Timoshenko beam's (closed form, s = 0) up to the
  // FE dispersion error. Tolerance 0.1 dB, 300 Hz to 4.8 kHz, automatic mesh (>= 12 elements
  // per bending wavelength); the error shrinks ~4x per mesh halving (0.07 -> 0.02 dB at
  // 4.8 kHz), i.e. it is discretisation, not modelling. Below ~300 Hz an unsupported rail's
  // waves (10 m long at 20 Hz, eta 0.02) are not absorbed by the 30 m end zones; a supported
  // rail decays strongly there, so this does not affect the track results.
  for (auto dir : {RailDirection::kVertical, RailDirection::kLateral}) {
    TrackParameters p;
    p.vertical.pad_stiffness = p.lateral.pad_stiffness = 1.0;
    const DiscreteTrack t(p, dir, 5000.0);
    double worst = 0.0;
    for (double f : LogGrid(300.0, 4800.0, 40))
      worst =
          std::max(worst, std::abs(Db(t.PointReceptance(f), ContinuousRailReceptance(p, dir, f))));
    EXPECT_LT(worst, 0.1) << Name(dir);
    std::printf("  free %s rail, %d elements/bay: max |FE - closed form| %.3f dB (300-4800 Hz)\n",
                Name(dir), t.ElementsPerBay(), worst);
  }
}

TEST(Track, DiscreteTendsToContinuousForCloseSupports) {
  // Supports 0.15 m apart with the per-metre pad, sleeper and ballast values of the shipped
  // track: the pinned-pinned frequency (> 10 kHz) is far above the band, so the smeared
  // foundation must hold, point and transfer (2.5 m) receptance, 0.5 Hz (static limit) to
  // 5 kHz. Tolerance 0.5 dB point / 1 dB transfer (largest measured 0.34 dB point, near the
  // pad resonance where the sleeper spacing is still 1/5 of the decay length).
  for (auto dir : {RailDirection::kVertical, RailDirection::kLateral}) {
    const TrackParameters p = Smeared(TrackParameters{}, 0.15);
    const DiscreteTrack t(p, dir, 5000.0);
    const std::vector<double> at{0.0, 2.5};
    double worst_point = 0.0, worst_transfer = 0.0;
    for (double f : LogGrid(0.5, 5000.0, 60)) {
      const auto r = t.Receptances(f, at);
      worst_point = std::max(worst_point, std::abs(Db(r[0], ContinuousRailReceptance(p, dir, f))));
      worst_transfer =
          std::max(worst_transfer, std::abs(Db(r[1], ContinuousRailReceptance(p, dir, f, 2.5))));
    }
    EXPECT_LT(worst_point, 0.5) << Name(dir);
    EXPECT_LT(worst_transfer, 1.0) << Name(dir);
    std::printf("  d = 0.15 m %s: max |discrete - continuous| point %.2f dB, at 2.5 m %.2f dB\n",
                Name(dir), worst_point, worst_transfer);
  }
}

TEST(Track, PaperTrackAgreesWithContinuousAtLowFrequency) {
  // The shipped track (1 m spacing, 800/156 MN/m pads) up to 100 Hz, far under the
  // pinned-pinned frequency: both the mid-span and above-sleeper receptances lie within
  // 1.5 dB (vertical) / 2 dB (lateral) of the continuous model, which up to 50 Hz lies between
  // them. Why not closer: the
  // spacing is comparable to the decay length of the supported rail (1/beta ~ 0.7 m
  // vertically), so mid-span is softer and above-sleeper stiffer than the smeared average;
  // above ~150 Hz the pad resonance and f_pp dominate and the models part (printed).
  for (auto dir : {RailDirection::kVertical, RailDirection::kLateral}) {
    const TrackParameters p;
    const DiscreteTrack mid(p, dir, 5000.0, LoadPosition::kMidSpan);
    const DiscreteTrack above(p, dir, 5000.0, LoadPosition::kAboveSleeper);
    const double tol = dir == RailDirection::kVertical ? 1.5 : 2.0;
    for (double f : {1.0, 20.0, 50.0, 100.0}) {
      const auto c = ContinuousRailReceptance(p, dir, f);
      const double dm = Db(mid.PointReceptance(f), c), da = Db(above.PointReceptance(f), c);
      if (f <= 50.0) {
        EXPECT_GT(dm, 0.0) << f;
        EXPECT_LT(da, 0.0) << f;
      }
      EXPECT_LT(std::max(std::abs(dm), std::abs(da)), tol) << Name(dir) << " " << f;
    }
    std::printf("  %s, 1 m spacing: continuous |alpha| and discrete - continuous (dB)\n",
                Name(dir));
    for (double f : {1.0, 50.0, 100.0, 200.0, 400.0, 1000.0, 2000.0}) {
      const auto c = ContinuousRailReceptance(p, dir, f);
      std::printf("    %5.0f Hz  %.3e m/N  mid-span %+6.2f  above sleeper %+6.2f\n", f, std::abs(c),
                  Db(mid.PointReceptance(f), c), Db(above.PointReceptance(f), c));
    }
  }
}

// Frequency of the largest |alpha| in [lo, hi]: 1 Hz scan, then 0.02 Hz around the best.
double PeakFrequency(const DiscreteTrack& t, double lo, double hi) {
  double best = lo, peak = 0.0;
  for (double f = lo; f <= hi; f += 1.0)
    if (const double a = std::abs(t.PointReceptance(f)); a > peak) peak = a, best = f;
  const double c = best;
  for (double f = c - 1.0; f <= c + 1.0; f += 0.02)
    if (const double a = std::abs(t.PointReceptance(f)); a > peak) peak = a, best = f;
  return best;
}

TEST(Track, PinnedPinnedPeakMatchesClosedForm) {
  // The mid-span receptance peaks at the pinned-pinned mode (half wavelength = span). For an
  // infinite periodic rail that mode leaves the supports still, so its frequency is the
  // simply supported Timoshenko span's whatever the support stiffness; the peak of |alpha|
  // sits on it up to the tilt of the non-resonant background across the narrow peak (rail
  // eta 0.02). Tolerance 2 %. The 60E1 rail (TrackParameters' default) at two spacings and the
  // 54E1 rail of the shipped scenarios (TrackSettings' default) at 1 m.
  const TrackParameters rail_54e1 = ToTrackParameters(TrackSettings{});
  for (double d : {0.6, 1.0, -1.0})
    for (auto dir : {RailDirection::kVertical, RailDirection::kLateral}) {
      TrackParameters p = d > 0 ? TrackParameters{} : rail_54e1;
      p.sleeper_spacing = d > 0 ? d : 1.0;
      const double fpp = PinnedPinnedFrequency(p, dir);
      const DiscreteTrack mid(p, dir, 5000.0, LoadPosition::kMidSpan);
      const double peak = PeakFrequency(mid, 0.85 * fpp, 1.15 * fpp);
      EXPECT_NEAR(peak / fpp, 1.0, 0.02) << Name(dir) << " d " << p.sleeper_spacing;
      std::printf("  %s d %.1f m %s: f_pp closed form %.2f Hz, mid-span peak %.2f Hz (%+.2f %%)\n",
                  d > 0 ? "60E1" : "54E1", p.sleeper_spacing, Name(dir), fpp, peak,
                  100.0 * (peak / fpp - 1.0));
    }
}

TEST(Track, ResultsConvergeWithTrackLength) {
  // Doubling the modelled length (and its absorbing ends) must leave the receptance unchanged:
  // end reflections are negligible. Tolerance 0.05 dB on a 20-5000 Hz log grid (levels are
  // reported to 0.1 dB). Without the absorbing zone a short model is visibly worse (printed).
  for (auto dir : {RailDirection::kVertical, RailDirection::kLateral}) {
    TrackParameters p, q;
    q.bays = 2 * p.bays;
    q.absorbing_bays = 2 * p.absorbing_bays;
    TrackParameters bare;
    bare.bays = 40;
    bare.absorbing_bays = 0;
    const DiscreteTrack a(p, dir, 5000.0), b(q, dir, 5000.0), c(bare, dir, 5000.0);
    double worst = 0.0, worst_bare = 0.0;
    for (double f : LogGrid(20.0, 5000.0, 80)) {
      const auto rb = b.PointReceptance(f);
      worst = std::max(worst, std::abs(Db(a.PointReceptance(f), rb)));
      worst_bare = std::max(worst_bare, std::abs(Db(c.PointReceptance(f), rb)));
    }
    EXPECT_LT(worst, 0.05) << Name(dir);
    std::printf("  %s: %d vs %d bays max change %.3f dB; 40 bays without absorbing ends %.2f dB\n",
                Name(dir), p.bays, q.bays, worst, worst_bare);
  }
}

TEST(Track, BandAveragesConvergeWithMesh) {
  // The app band-averages |alpha|^2 over one-third octaves. Doubling the automatic mesh must
  // change those band averages by < 0.3 dB from 25 Hz to 4 kHz (narrow-band values near the
  // sharp higher pinned-pinned peaks move more, since a 0.1 % frequency shift of a peak with
  // eta 0.02 is a dB at a fixed line).
  for (auto dir : {RailDirection::kVertical, RailDirection::kLateral}) {
    TrackParameters p;
    const DiscreteTrack a(p, dir, 5000.0);
    TrackParameters q;
    q.elements_per_bay = 2 * a.ElementsPerBay();
    const DiscreteTrack b(q, dir, 5000.0);
    double worst = 0.0;
    for (int x = -16; x <= 6; ++x) {  // 25 Hz .. 4 kHz thirds
      const double fc = 1000.0 * std::pow(10.0, x / 10.0), g = std::pow(10.0, 0.05);
      double sa = 0.0, sb = 0.0;
      for (int k = 0; k < 24; ++k) {
        const double f = fc / g * std::pow(g * g, (k + 0.5) / 24.0);
        sa += std::norm(a.PointReceptance(f));
        sb += std::norm(b.PointReceptance(f));
      }
      worst = std::max(worst, std::abs(10.0 * std::log10(sa / sb)));
    }
    EXPECT_LT(worst, 0.3) << Name(dir);
    std::printf("  %s: %d vs %d elements/bay, band averages differ by <= %.3f dB\n", Name(dir),
                a.ElementsPerBay(), b.ElementsPerBay(), worst);
  }
}

TEST(Track, CrossReceptanceAndTiming) {
  // Cross receptance at offset 0 is the point receptance; offsets into the absorbing zone are
  // refused. Timing: the app's sweep, 3800 lines x 2 directions (printed; the bound is loose
  // because the machine is shared).
  const TrackParameters p;
  const DiscreteTrack v(p, RailDirection::kVertical, 1000.0);
  const std::vector<double> at{0.0, 2.5};
  const auto r = v.Receptances(300.0, at);
  EXPECT_EQ(r[0], v.PointReceptance(300.0));
  EXPECT_LT(std::abs(r[1]), std::abs(r[0]));
  const std::vector<double> far{v.MaxOffset() + 1.0};
  EXPECT_THROW(v.Receptances(300.0, far), InputError);
  TrackParameters bad;
  bad.elements_per_bay = 7;
  EXPECT_THROW(DiscreteTrack(bad, RailDirection::kVertical, 1000.0), InputError);

  const DiscreteTrack l(p, RailDirection::kLateral, 1000.0);
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < 3800; ++i) {
    const double f = 20.0 + 0.25 * i;
    (void)v.Receptances(f, at);
    (void)l.Receptances(f, at);
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("  3800 lines x 2 directions (to 1 kHz: %d + %d unknowns): %.2f s, %.3f ms/solve\n",
              v.Unknowns(), l.Unknowns(), s, 1e3 * s / 7600.0);
  EXPECT_LT(s, 120.0);
}

}  // namespace analysis_track_test
}  // namespace nvh
