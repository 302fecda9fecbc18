// The metro suspension element of [metro-suspension] Table 1 (K_T = 1 MN/m vertical, the shipped
// scenario's 20 kN preload) as a Maxwell series: where a passive relaxation model represents it
// and where it cannot. The lower bounds are from outside the fit: a series with k_j >= 0 has
// Re K_fit >= 0 at every frequency, so wherever the element's Re K < 0 (beyond an internal
// resonance, or the inertia-dominated grounded parts k11 - k12) its relative error is at least
// -Re K / |K| there.
#include <gtest/gtest.h>

#include <algorithm>
#include <complex>
#include <cstdio>
#include <string>

#include "analysis/suspension_element.h"
#include "model/maxwell_fit.h"

namespace nvh {
namespace analysis_suspension_maxwell_fit_test {

using Complex = std::complex<double>;

MaxwellFitSettings Band(double lo, double hi) {
  MaxwellFitSettings s;
  s.where = "metro_suspension_element.toml:primary";
  s.lowest_hz = lo;
  s.highest_hz = hi;
  return s;
}

// max over the band of -Re K / |K| (0 if Re K >= 0 throughout): the least relative error any
// passive Maxwell series can have.
double PassiveLowerBound(const ComplexStiffnessFn& k, double lo, double hi) {
  double bound = 0.0;
  for (double f : LogFrequencyGrid(lo, hi, 500.0))
    bound = std::max(bound, -k(f).real() / std::abs(k(f)));
  return bound;
}

void Print(const char* what, const MaxwellFit& fit) {
  std::printf(
      "[ fit ] %s: %zu branches; relative max %.3e rms %.3e; |K| max %.2f dB; phase max "
      "%.1f deg\n",
      what, fit.series.branches.size(), fit.error.max_relative, fit.error.rms_relative,
      fit.error.max_magnitude_db, fit.error.max_phase_deg);
}

TEST(SuspensionMaxwellFit, TransferStiffnessBelowTheFirstResonanceFits) {
  // 20-40 Hz, an octave, well below the first internal resonance (~200 Hz, wave model): the
  // rubber's own behaviour dominates and the fit is within 1 % (measured 0.34-0.36 %).
  const LayeredElementSpec spec = MetroSuspensionTable1();
  for (ElementModel m : {ElementModel::kMassSpring, ElementModel::kWave}) {
    const SuspensionElement element(BuildChain(spec, 1.0e6, m));
    const ComplexStiffnessFn k12 = [&](double f) { return element.At(f).k12; };
    const MaxwellFit fit = FitMaxwellSeries(k12, Band(20.0, 40.0));
    Print((std::string("k12 ") + ToString(m) + ", 20-40 Hz").c_str(), fit);
    EXPECT_LT(fit.error.max_relative, 0.01) << ToString(m);
    // Spot checks at frequencies off the fit's grids, within the reported error.
    for (double f : {21.3, 27.7, 33.1, 39.9})
      EXPECT_LE(std::abs(fit.series.At(f) - k12(f)) / std::abs(k12(f)),
                fit.error.max_relative * 1.005)
          << f;
  }
}

TEST(SuspensionMaxwellFit, InternalResonancesAreBeyondAPassiveRelaxationModel) {
  // 20-2000 Hz, as the issue asks: the transfer stiffness goes through internal resonances
  // (|K12| > 10x static, Re K12 < 0 above them) and the grounded parts k11 - k12 are inertial
  // (Re < 0 from the lowest frequencies). The fits report errors of order 1, and never below the
  // passive lower bound, which is itself large: the time-domain form of this element is its chain
  // of internal masses with Maxwell-fitted rubber layers (docs/time_domain_laws.md), not a
  // two-terminal series.
  const LayeredElementSpec spec = MetroSuspensionTable1();
  for (ElementModel m : {ElementModel::kMassSpring, ElementModel::kWave}) {
    const SuspensionElement element(BuildChain(spec, 1.0e6, m));
    const TwoPortMaxwellFit fit = FitTwoPort(element, Band(20.0, 2000.0));
    const ComplexStiffnessFn k12 = [&](double f) { return element.At(f).k12; };
    const ComplexStiffnessFn g1 = [&](double f) { return element.At(f).k11 - element.At(f).k12; };
    const double bound12 = PassiveLowerBound(k12, 20.0, 2000.0);
    const double bound1 = PassiveLowerBound(g1, 20.0, 2000.0);
    Print((std::string("k12 ") + ToString(m) + ", 20-2000 Hz").c_str(), fit.transfer);
    Print((std::string("k11-k12 ") + ToString(m) + ", 20-2000 Hz").c_str(), fit.grounded_1);
    std::printf("[ bound ] %s: passive lower bound k12 %.3f, k11-k12 %.3f\n", ToString(m), bound12,
                bound1);
    EXPECT_GT(bound12, 0.5) << ToString(m);  // Re K12 < 0 over part of the band
    EXPECT_GE(fit.transfer.error.max_relative, bound12 - 1e-9) << ToString(m);
    EXPECT_GE(fit.grounded_1.error.max_relative, bound1 - 1e-9) << ToString(m);
    EXPECT_GT(fit.transfer.error.max_relative, 0.5) << ToString(m);
    EXPECT_FALSE(fit.grounded_1.absent);
  }
}

}  // namespace analysis_suspension_maxwell_fit_test
}  // namespace nvh
