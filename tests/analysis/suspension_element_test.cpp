// Tests of the layered suspension element (seed 000 sections 2.1-2.6). Expected values come
// from closed forms (rod, two-layer chain), a second method (the paper's uncondensed chain
// solved with a dense LU; a rod discretised into many lumped masses), exact scaling laws, and
// the numbers the paper publishes in its text.
#include "analysis/suspension_element.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "core/constants.h"
#include "core/error.h"

namespace nvh {
namespace analysis_suspension_element_test {

using Complex = std::complex<double>;

double Omega(double f) {
  return 2.0 * kPi * f;
}

double RelErr(Complex got, Complex want) {
  return std::abs(got - want) / std::abs(want);
}

ElementLayer Rod(double e, double eta, double rho, double s, double l) {
  ElementLayer layer;
  layer.kind = LayerKind::kRod;
  layer.youngs_modulus = e;
  layer.loss_factor = eta;
  layer.density = rho;
  layer.area = s;
  layer.length = l;
  return layer;
}

ElementLayer Spring(double k, double eta, double lumped_mass = 0.0) {
  ElementLayer layer;
  layer.kind = LayerKind::kConstantStiffness;
  layer.stiffness = k;
  layer.loss_factor = eta;
  layer.lumped_mass = lumped_mass;
  return layer;
}

// Grid of the report: 10-1000 Hz at 0.5 Hz, fine enough to place peaks to +-0.25 Hz.
std::vector<double> FineGrid(double lo = 10.0, double hi = 1000.0) {
  std::vector<double> f;
  for (double x = lo; x <= hi + 1e-9; x += 0.5) f.push_back(x);
  return f;
}

// ---- Rod ---------------------------------------------------------------------------------

TEST(RodTwoPort, TendsToStaticStiffnessAtLowFrequency) {
  const double e = 2.26e6, eta = 0.12, rho = 900.0, s = 0.0336, l = 0.0258;
  const Complex k_static = e * Complex(1.0, eta) * s / l;  // E* S / l, closed form
  const TwoPortStiffness at0 = RodTwoPort(e, eta, rho, s, l, 0.0);
  EXPECT_LT(RelErr(at0.k11, k_static), 1e-15);
  EXPECT_LT(RelErr(at0.k12, k_static), 1e-15);
  // Next order: point k - w^2 m / 3, transfer k + w^2 m / 6 (expansions of x cot x and x / sin x,
  // m = rho S l); the neglected terms are O((kl)^4) ~ 1e-9 relative at 1 Hz here.
  const double w = Omega(1.0), m = rho * s * l;
  const TwoPortStiffness at1 = RodTwoPort(e, eta, rho, s, l, w);
  EXPECT_LT(RelErr(at1.k11, k_static - w * w * m / 3.0), 1e-8);
  EXPECT_LT(RelErr(at1.k12, k_static + w * w * m / 6.0), 1e-8);
}

TEST(RodTwoPort, MatchesClosedFormAtSeveralFrequencies) {
  const double e = 2.26e6, eta = 0.12, rho = 900.0, s = 0.0263, l = 0.0183;
  const Complex e_star = e * Complex(1.0, eta);
  for (double f : {10.0, 100.0, 450.0, 1000.0, 1400.0, 3000.0}) {
    const Complex kw = Omega(f) * std::sqrt(rho / e_star);
    // Closed form evaluated with trigonometric functions directly (the library uses the
    // exponential form); agreement to rounding.
    const Complex point = e_star * s * kw * std::cos(kw * l) / std::sin(kw * l);
    const Complex transfer = e_star * s * kw / std::sin(kw * l);
    const TwoPortStiffness k = RodTwoPort(e, eta, rho, s, l, Omega(f));
    EXPECT_LT(RelErr(k.k11, point), 1e-12) << f;
    EXPECT_LT(RelErr(k.k22, point), 1e-12) << f;
    EXPECT_LT(RelErr(k.k12, transfer), 1e-12) << f;
  }
}

TEST(RodTwoPort, QuarterWaveUndampedPointStiffnessVanishes) {
  // eta = 0, kl = pi/2: cot = 0 and sin = 1, so K_point = 0 and K_transfer = E S pi / (2 l).
  const double e = 2.0e6, rho = 900.0, s = 0.03, l = 0.02;
  const double f = std::sqrt(e / rho) / (4.0 * l);
  const TwoPortStiffness k = RodTwoPort(e, 0.0, rho, s, l, Omega(f));
  EXPECT_LT(std::abs(k.k11), 1e-9 * e * s / l);
  EXPECT_LT(RelErr(k.k12, e * s * kPi / (2.0 * l)), 1e-12);
}

TEST(RodTwoPort, EqualsManyLumpedMassesInTheLimit) {
  // Second method: the rod as N springs E*S N / l with masses rho S l / N at the nodes (half at
  // the ends, which belong to the rod). The error is O((kl/N)^2), amplified near the rod's
  // resonance (kl = pi at ~970 Hz here): a reference evaluation gave <= 2e-6 up to 700 Hz and
  // ~5e-5 at 1000-1300 Hz (kl up to 4.2) with N = 400, so 1e-4 is the bound.
  const double e = 2.26e6, eta = 0.12, rho = 900.0, s = 0.0336, l = 0.0258;
  const int n = 400;
  ElementChain chain;
  chain.where = "discretised_rod";
  for (int i = 0; i < n; ++i) chain.layers.push_back(Spring(e * s * n / l, eta, rho * s * l / n));
  chain.internal_masses.assign(n - 1, 0.0);  // the lumped layer masses fill the nodes
  const SuspensionElement lumped(chain);
  for (double f : {50.0, 300.0, 700.0, 1000.0, 1300.0}) {
    const TwoPortStiffness exact = RodTwoPort(e, eta, rho, s, l, Omega(f));
    const TwoPortStiffness approx = lumped.At(f);
    EXPECT_LT(RelErr(approx.k11, exact.k11), 1e-4) << f;
    EXPECT_LT(RelErr(approx.k12, exact.k12), 1e-4) << f;
  }
}

// ---- Chains -------------------------------------------------------------------------------

TEST(SuspensionElement, SingleConstantLayerIsAPlainSpring) {
  ElementChain chain;
  chain.where = "one";
  chain.layers = {Spring(2.0e6, 0.1)};
  const SuspensionElement element(chain);
  const TwoPortStiffness k = element.At(500.0);
  const Complex want(2.0e6, 2.0e5);
  EXPECT_EQ(k.k11, want);
  EXPECT_EQ(k.k22, want);
  EXPECT_EQ(k.k12, want);
  EXPECT_DOUBLE_EQ(element.StaticStiffness(), 2.0e6);
}

TEST(SuspensionElement, TwoLayersWithOneMassMatchHandDerivation) {
  // Nodes u1 - k1 - u2 (mass m) - k2 - u3. Top blocked: (k1 + k2 - w^2 m) u2 = k1 u1, so
  // K11 = k1 - k1^2 / d and the force holding u3 is -k2 u2, K12 = k1 k2 / d with
  // d = k1 + k2 - w^2 m; by symmetry K22 = k2 - k2^2 / d.
  const double m = 0.8;
  const Complex k1(3.0e6, 0.36e6), k2(2.0e6, 0.1e6);
  ElementChain chain;
  chain.where = "two";
  chain.layers = {Spring(3.0e6, 0.12), Spring(2.0e6, 0.05)};
  chain.internal_masses = {m};
  const SuspensionElement element(chain);
  for (double f : {0.0, 50.0, 370.0, 1000.0}) {
    const double w = Omega(f);
    const Complex d = k1 + k2 - w * w * m;
    const TwoPortStiffness k = element.At(f);
    EXPECT_LT(RelErr(k.k11, k1 - k1 * k1 / d), 1e-13) << f;
    EXPECT_LT(RelErr(k.k22, k2 - k2 * k2 / d), 1e-13) << f;
    EXPECT_LT(RelErr(k.k12, k1 * k2 / d), 1e-13) << f;
  }
  // Static: series springs k1 k2 / (k1 + k2) = 1.2 MN/m.
  EXPECT_NEAR(element.StaticStiffness(), 1.2e6, 1e-6);
}

TEST(SuspensionElement, LumpedRubberAndEndMassesEnterThePointStiffness) {
  // Single layer, mass m lumped half at each end: K11 = K22 = k - w^2 m/2, K12 = k. End masses
  // included on request add -w^2 m_end to their own point stiffness only.
  ElementChain chain;
  chain.where = "lumped";
  chain.layers = {Spring(1.0e6, 0.0, 0.6)};
  chain.base_mass = 2.0;
  chain.top_mass = 1.0;
  const double w = Omega(100.0);
  const TwoPortStiffness excluded = SuspensionElement(chain).At(100.0);
  EXPECT_NEAR(excluded.k11.real(), 1.0e6 - w * w * 0.3, 1e-6);
  EXPECT_NEAR(excluded.k12.real(), 1.0e6, 1e-6);
  chain.end_masses_in_two_port = true;
  const TwoPortStiffness included = SuspensionElement(chain).At(100.0);
  EXPECT_NEAR(included.k11.real(), 1.0e6 - w * w * 2.3, 1e-6);
  EXPECT_NEAR(included.k22.real(), 1.0e6 - w * w * 1.3, 1e-6);
  EXPECT_NEAR(included.k12.real(), 1.0e6, 1e-6);
}

// The paper's method (eq. 7-14, 17-19): assemble the whole chain, block one end, apply a unit
// force at the other, solve for the displacements, then K_point = F / u_driven and
// K_transfer = -(force holding the blocked end) / u_driven.
struct FullChain {
  Eigen::MatrixXcd d;
  FullChain(const ElementChain& chain, double f) {
    const int n = static_cast<int>(chain.layers.size());
    const double w = Omega(f);
    d = Eigen::MatrixXcd::Zero(n + 1, n + 1);
    for (int i = 0; i < n; ++i) {
      const TwoPortStiffness k = LayerTwoPort(chain.layers[i], w);
      d(i, i) += k.k11;
      d(i + 1, i + 1) += k.k22;
      d(i, i + 1) -= k.k12;
      d(i + 1, i) -= k.k12;
      d(i, i) -= 0.5 * w * w * chain.layers[i].lumped_mass;
      d(i + 1, i + 1) -= 0.5 * w * w * chain.layers[i].lumped_mass;
    }
    for (int j = 1; j < n; ++j) d(j, j) -= w * w * chain.internal_masses[j - 1];
  }
  // Drive `free_end` (0 or n) with the other end blocked: {point, transfer}.
  std::pair<Complex, Complex> Drive(bool at_base) const {
    const int n = static_cast<int>(d.rows()) - 1;
    const int lo = at_base ? 0 : 1;
    const Eigen::MatrixXcd a = d.block(lo, lo, n, n);
    Eigen::VectorXcd rhs = Eigen::VectorXcd::Zero(n);
    rhs(at_base ? 0 : n - 1) = 1.0;
    const Eigen::VectorXcd u = a.fullPivLu().solve(rhs);
    const Complex u_driven = u(at_base ? 0 : n - 1);
    const int blocked = at_base ? n : 0;
    const Complex holding = d.row(blocked).segment(lo, n) * u;
    return {1.0 / u_driven, -holding / u_driven};
  }
};

TEST(SuspensionElement, CondensationEqualsUncondensedChainSolve) {
  const LayeredElementSpec spec = MetroSuspensionTable1();
  for (ElementModel model : {ElementModel::kMassSpring, ElementModel::kWave}) {
    for (double kt : {1.0e6, 5.0e6}) {
      const ElementChain chain = BuildChain(spec, kt, model);
      const SuspensionElement element(chain);
      for (double f : {10.0, 211.0, 392.0, 600.0, 1000.0}) {
        const FullChain full(chain, f);
        const auto [k11, k12_base] = full.Drive(true);
        const auto [k22, k12_top] = full.Drive(false);
        const TwoPortStiffness k = element.At(f);
        // Both are direct solutions of the same equations: agreement to rounding.
        EXPECT_LT(RelErr(k.k11, k11), 1e-10) << f;
        EXPECT_LT(RelErr(k.k22, k22), 1e-10) << f;
        EXPECT_LT(RelErr(k.k12, k12_base), 1e-10) << f;
        EXPECT_LT(RelErr(k.k12, k12_top), 1e-10) << f;  // reciprocity
      }
    }
  }
}

TEST(SuspensionElement, MixedChainEqualsUncondensedChainSolve) {
  // A user's own element: rods and lumped-mass springs mixed, uneven internal masses.
  ElementChain chain;
  chain.where = "mixed";
  chain.layers = {Rod(3e6, 0.1, 1100, 0.02, 0.015), Spring(4e6, 0.05, 0.3),
                  Rod(8e6, 0.2, 900, 0.04, 0.03), Spring(2e6, 0.15)};
  chain.internal_masses = {0.5, 0.0, 2.0};
  const SuspensionElement element(chain);
  for (double f : {0.0, 5.0, 180.0, 777.0, 2500.0}) {
    const FullChain full(chain, f);
    const auto [k11, k12_base] = full.Drive(true);
    const auto [k22, k12_top] = full.Drive(false);
    const TwoPortStiffness k = element.At(f);
    EXPECT_LT(RelErr(k.k11, k11), 1e-10) << f;
    EXPECT_LT(RelErr(k.k22, k22), 1e-10) << f;
    EXPECT_LT(RelErr(k.k12, k12_base), 1e-10) << f;
    EXPECT_LT(RelErr(k.k12, k12_top), 1e-10) << f;
  }
}

// ---- The layered element of seed 000 ----------------------------------------------------------

TEST(MetroSuspension, EquivalentModulusGivesTargetStaticStiffness) {
  // E = K_T sum(l_i / S_i); hand sum of Table 1: 0.0183/0.0263 + 0.0258/0.0336 + 0.0176/0.0380
  // + 0.0124/0.0372 = 2.260166 1/m.
  const LayeredElementSpec spec = MetroSuspensionTable1();
  EXPECT_NEAR(EquivalentModulus(spec, 1.0e6), 2.260166e6, 1.0);
  for (ElementModel model : {ElementModel::kMassSpring, ElementModel::kWave}) {
    const SuspensionElement element(BuildChain(spec, 1.0e6, model));
    EXPECT_NEAR(element.StaticStiffness(), 1.0e6, 1e-6);
    // At f = 0 the transfer stiffness is exactly K_T (1 + i eta).
    EXPECT_LT(RelErr(element.At(0.0).k12, Complex(1.0e6, 0.12e6)), 1e-12);
  }
}

TEST(MetroSuspension, LowFrequencyStiffnessIsCloseToTarget) {
  // Paper: K_T "corresponding to the low frequency limit". At 10 Hz |K| = K_T |1 + i eta|
  // (+0.72 %) plus inertia terms of order (10 Hz / 211 Hz)^2 ~ 0.2 %: within 2 % of K_T.
  const std::vector<ElementSpectrum> spectra =
      ComputeElementSpectra(MetroSuspensionTable1(), {1.0e6, 5.0e6}, {10.0});
  ASSERT_EQ(spectra.size(), 4u);
  for (const ElementSpectrum& s : spectra) {
    EXPECT_NEAR(s.k12.magnitude[0] / s.target_stiffness, 1.0, 0.02) << ToString(s.model);
    EXPECT_NEAR(s.k11.magnitude[0] / s.target_stiffness, 1.0, 0.02) << ToString(s.model);
    EXPECT_NEAR(s.k22.magnitude[0] / s.target_stiffness, 1.0, 0.02) << ToString(s.model);
    EXPECT_NEAR(s.k12.phase_deg[0], std::atan(0.12) * 180.0 / kPi, 0.5);  // phase ~ atan(eta)
  }
}

class MetroSpectra : public ::testing::Test {
 protected:
  void SetUp() override {
    spectra_ = ComputeElementSpectra(MetroSuspensionTable1(), {1.0e6, 5.0e6}, FineGrid());
  }
  const ElementSpectrum& Get(Direction d, ElementModel m) const {
    return FindSpectrum(spectra_, d, m);
  }
  static std::vector<double> PeaksIn(const ElementSpectrum& s, double lo, double hi) {
    std::vector<double> out;
    for (double f : s.transfer_peaks_hz) {
      if (f >= lo && f <= hi) out.push_back(f);
    }
    return out;
  }
  std::vector<ElementSpectrum> spectra_;
};

TEST_F(MetroSpectra, WaveModelPlacesResonancesLower) {
  // Paper section 2.6: the mass-spring model "gives peaks at higher frequencies than the
  // measurement", the wave model agrees with it. Compare peak by peak, both directions.
  for (Direction d : {Direction::kVertical, Direction::kLateral}) {
    const ElementSpectrum& ms = Get(d, ElementModel::kMassSpring);
    const ElementSpectrum& wave = Get(d, ElementModel::kWave);
    ASSERT_FALSE(ms.transfer_peaks_hz.empty());
    ASSERT_GE(wave.transfer_peaks_hz.size(), ms.transfer_peaks_hz.size());
    for (size_t i = 0; i < ms.transfer_peaks_hz.size(); ++i) {
      EXPECT_LT(wave.transfer_peaks_hz[i], ms.transfer_peaks_hz[i]) << ToString(d) << " " << i;
    }
  }
}

TEST_F(MetroSpectra, VerticalPeakTransferStiffnessExceedsTenTimesLowFrequency) {
  // Paper: "the stiffness increases by more than a factor of 10" (measured, and the model
  // agrees). Checked for both models.
  for (ElementModel m : {ElementModel::kMassSpring, ElementModel::kWave}) {
    const ElementSpectrum& s = Get(Direction::kVertical, m);
    double peak = 0.0;
    for (double v : s.k12.magnitude) peak = std::max(peak, v);
    EXPECT_GT(peak / s.k12.magnitude.front(), 10.0) << ToString(m);
  }
}

TEST_F(MetroSpectra, PublishedResonanceFrequencies) {
  // Vertical, paper: internal-resonance peaks "at around 200 and 450 Hz", three peaks in the
  // valid range 60-600 Hz (Fig. 5), wave model in "very good agreement". Tolerance 10 % on the
  // first peak ("around", read from a PSD); the second published value lies between the wave
  // model's second and third peaks (see docs/suspension_element.md), so it is checked at 15 %.
  const std::vector<double> v = PeaksIn(Get(Direction::kVertical, ElementModel::kWave), 60, 600);
  ASSERT_EQ(v.size(), 3u);
  EXPECT_NEAR(v[0], 200.0, 20.0);
  EXPECT_NEAR(v[1], 450.0, 67.5);
  // Lateral, paper: "only a single peak in this frequency range [150-600 Hz], occurring between
  // 400 and 500 Hz"; the mass-spring model's peak lies above the measured one.
  const std::vector<double> lw = PeaksIn(Get(Direction::kLateral, ElementModel::kWave), 150, 600);
  ASSERT_EQ(lw.size(), 1u);
  EXPECT_GE(lw[0], 400.0);
  EXPECT_LE(lw[0], 500.0);
  const std::vector<double> lm =
      PeaksIn(Get(Direction::kLateral, ElementModel::kMassSpring), 150, 1000);
  ASSERT_FALSE(lm.empty());
  EXPECT_GT(lm[0], 500.0);
}

TEST(MetroSuspension, MassSpringPeaksNearUndampedChainModes) {
  // Second method for the mass-spring resonances: generalised eigenvalues of the three internal
  // masses on the four Table-1 springs (both ends blocked). With eta = 0.12 the transfer
  // peak of an isolated mode sits within a few % of it; the lowest mode is checked at 3 %.
  const LayeredElementSpec spec = MetroSuspensionTable1();
  const double e = EquivalentModulus(spec, 1.0e6);
  std::vector<double> k;
  for (const RubberLayerGeometry& g : spec.layers) k.push_back(e * g.area / g.length);
  Eigen::Matrix3d kk = Eigen::Matrix3d::Zero(), mm = Eigen::Matrix3d::Zero();
  for (int j = 0; j < 3; ++j) {
    kk(j, j) = k[j] + k[j + 1];
    mm(j, j) = spec.internal_masses[j];
    if (j < 2) kk(j, j + 1) = kk(j + 1, j) = -k[j + 1];
  }
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix3d> es(kk, mm);
  ASSERT_EQ(es.info(), Eigen::Success);
  const double f1 = std::sqrt(es.eigenvalues()(0)) / (2.0 * kPi);
  const std::vector<ElementSpectrum> s =
      ComputeElementSpectra(spec, {1.0e6, 5.0e6}, FineGrid(100.0, 400.0));
  ASSERT_FALSE(s[0].transfer_peaks_hz.empty());
  EXPECT_NEAR(s[0].transfer_peaks_hz[0] / f1, 1.0, 0.03);
}

TEST(MetroSuspension, StiffnessScalesWithTargetLikeAStiffnerRubber) {
  // All layer stiffnesses scale with E while masses and density stay fixed, so exactly
  // K(f; a K_T) = a K(f / sqrt(a); K_T): frequencies and magnitudes of the peaks grow with K_T
  // (paper: both "increase with increasing preload"). Agreement to rounding.
  const LayeredElementSpec spec = MetroSuspensionTable1();
  const double a = 5.0;
  for (ElementModel m : {ElementModel::kMassSpring, ElementModel::kWave}) {
    const SuspensionElement lo(BuildChain(spec, 1.0e6, m));
    const SuspensionElement hi(BuildChain(spec, a * 1.0e6, m));
    for (double f : {50.0, 211.0, 400.0}) {
      const TwoPortStiffness kl = lo.At(f), kh = hi.At(f * std::sqrt(a));
      EXPECT_LT(RelErr(kh.k12, a * kl.k12), 1e-11);
      EXPECT_LT(RelErr(kh.k11, a * kl.k11), 1e-11);
      EXPECT_LT(RelErr(kh.k22, a * kl.k22), 1e-11);
    }
  }
}

TEST(MetroSuspension, LawsPlugIntoTheStiffnessLawInterface) {
  const LayeredElementSpec spec = MetroSuspensionTable1();
  const SuspensionLaws laws = MakeSuspensionLaws(spec, {1.0e6, 5.0e6}, ElementModel::kWave);
  const StiffnessLaw& vertical = *laws.vertical;
  const TwoPortStiffness direct =
      SuspensionElement(BuildChain(spec, 1.0e6, ElementModel::kWave)).At(300.0);
  EXPECT_EQ(vertical.At(300.0).k12, direct.k12);
  EXPECT_LT(RelErr(laws.lateral->At(0.0).k12, Complex(5.0e6, 0.6e6)), 1e-12);
}

TEST(MetroSuspension, PhaseUnwrapsContinuously) {
  const std::vector<ElementSpectrum> s =
      ComputeElementSpectra(MetroSuspensionTable1(), {1.0e6, 5.0e6}, FineGrid());
  for (const ElementSpectrum& e : s) {
    for (const StiffnessCurve* c : {&e.k11, &e.k22, &e.k12}) {
      for (size_t i = 0; i < c->phase_deg.size(); ++i) {
        EXPECT_GT(c->phase_deg[i], -180.0);
        EXPECT_LE(c->phase_deg[i], 180.0);
        // Unwrapped and principal phases differ by a whole number of turns.
        const double turns = (c->phase_unwrapped_deg[i] - c->phase_deg[i]) / 360.0;
        EXPECT_NEAR(turns, std::round(turns), 1e-9);
        if (i > 0) {
          EXPECT_LT(std::abs(c->phase_unwrapped_deg[i] - c->phase_unwrapped_deg[i - 1]), 90.0);
        }
      }
    }
  }
}

// ---- Bad input ------------------------------------------------------------------------------

void ExpectInputError(const ElementChain& chain, const std::string& key) {
  try {
    const SuspensionElement element(chain);
    FAIL() << "no InputError for " << key;
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), key);
  }
}

TEST(SuspensionElementBadInput, NamesTheOffendingKey) {
  ElementChain chain;
  chain.where = "s.toml:suspension";
  chain.layers = {Spring(1.0e6, 0.1), Rod(2e6, 0.1, 900, 0.03, 0.02)};
  chain.internal_masses = {1.0};
  EXPECT_NO_THROW(SuspensionElement{chain});

  ElementChain bad = chain;
  bad.layers[0].stiffness = -1.0e6;
  ExpectInputError(bad, "s.toml:suspension.layers[0].stiffness");
  bad = chain;
  bad.layers[0].stiffness = 0.0;
  ExpectInputError(bad, "s.toml:suspension.layers[0].stiffness");
  bad = chain;
  bad.layers[1].length = 0.0;
  ExpectInputError(bad, "s.toml:suspension.layers[1].length");
  bad = chain;
  bad.layers[1].area = -0.01;
  ExpectInputError(bad, "s.toml:suspension.layers[1].area");
  bad = chain;
  bad.layers[1].loss_factor = std::nan("");
  ExpectInputError(bad, "s.toml:suspension.layers[1].loss_factor");
  bad = chain;
  bad.internal_masses = {};
  ExpectInputError(bad, "s.toml:suspension.internal_masses");
  bad = chain;
  bad.internal_masses = {-1.0};
  ExpectInputError(bad, "s.toml:suspension.internal_masses[0]");
  bad = chain;
  bad.layers.clear();
  ExpectInputError(bad, "s.toml:suspension.layers");

  const SuspensionElement element(chain);
  EXPECT_THROW(element.At(-5.0), InputError);
}

TEST(SuspensionElementBadInput, SpecAndFrequencies) {
  LayeredElementSpec spec = MetroSuspensionTable1();
  EXPECT_THROW(EquivalentModulus(spec, 0.0), InputError);
  spec.layers[2].length = -0.01;
  try {
    BuildChain(spec, 1.0e6, ElementModel::kWave);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "seed000.table1.layers[2].length");
  }
  try {
    ComputeElementSpectra(MetroSuspensionTable1(), {1e6, 5e6}, {10.0, 20.0, 20.0});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "seed000.table1.frequencies[2]");
  }
}

}  // namespace analysis_suspension_element_test
}  // namespace nvh
