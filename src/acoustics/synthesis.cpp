// Random-phase multisine records and passage lines (acoustics/synthesis.h).
#include "acoustics/synthesis.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <utility>

#include "acoustics/fft.h"
#include "core/constants.h"
#include "core/error.h"

namespace nvh {
namespace {

constexpr double kMaxSamples = 1e9;  // beyond this the vectors alone would exhaust memory

void CheckTable(const PsdSynthesisSettings& s) {
  const auto& f = s.frequency_hz;
  if (f.size() != s.psd.size()) {
    throw InputError(s.where, "the PSD table has " + std::to_string(f.size()) +
                                  " frequencies but " + std::to_string(s.psd.size()) + " values");
  }
  if (f.size() < 2) throw InputError(s.where, "the PSD table needs at least 2 points");
  for (std::size_t i = 0; i < f.size(); ++i) {
    const std::string at = " at point " + std::to_string(i);
    if (!std::isfinite(f[i]) || f[i] < 0.0)
      throw InputError(s.where, "PSD frequency" + at + " must be finite and >= 0 Hz");
    if (i > 0 && !(f[i] > f[i - 1]))
      throw InputError(s.where, "PSD frequencies must be strictly ascending (point " +
                                    std::to_string(i) + " is not above point " +
                                    std::to_string(i - 1) + ")");
    if (!std::isfinite(s.psd[i]) || s.psd[i] < 0.0)
      throw InputError(s.where, "PSD value" + at + " must be finite and >= 0 unit^2/Hz");
  }
  if (!(s.sample_rate_hz > 0.0) || !std::isfinite(s.sample_rate_hz))
    throw InputError(s.where, "sample rate must be a finite value > 0 Hz");
  if (!(s.duration_s > 0.0) || !std::isfinite(s.duration_s))
    throw InputError(s.where, "duration must be a finite value > 0 s");
}

// G(f): linear between the table's points, zero outside them.
double InterpolatePsd(const std::vector<double>& f, const std::vector<double>& g, double x) {
  if (x < f.front() || x > f.back()) return 0.0;
  const auto above = std::upper_bound(f.begin(), f.end(), x);
  if (above == f.end()) return g.back();                        // x == f.back()
  const auto hi = static_cast<std::size_t>(above - f.begin());  // >= 1, as x >= f.front()
  const double u = (x - f[hi - 1]) / (f[hi] - f[hi - 1]);
  return g[hi - 1] + u * (g[hi] - g[hi - 1]);
}

// out[n] = Re sum_k C_k exp(+2 pi i k n / N) for a spectrum C on bins 0 .. N-1 (zero where not
// given), from forward transforms only: with y = Re C and z = Im C,
//   Re DFT(y)[n] = sum_k y_k cos(2 pi k n / N),  Im DFT(z)[n] = -sum_k z_k sin(2 pi k n / N),
// whose sum is Re sum_k C_k e^{+i...}. Bins n > N/2 follow from the conjugate symmetry of a real
// sequence's DFT: Re Y[N-n] = Re Y[n], Im Z[N-n] = -Im Z[n].
class LineSummer {
 public:
  explicit LineSummer(std::size_t n) : fft_(n), y_(fft_.bins()), z_(fft_.bins()) {}
  void Sum(const std::vector<double>& re, const std::vector<double>& im, std::vector<double>& out) {
    const std::size_t n = fft_.size();
    fft_.Forward(re, y_);
    fft_.Forward(im, z_);
    out.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      out[i] = i < y_.size() ? y_[i].real() + z_[i].imag() : y_[n - i].real() - z_[n - i].imag();
    }
  }

 private:
  RealFft fft_;
  std::vector<std::complex<double>> y_, z_;  // the two half spectra, reused for each quantity
};

// cos and sin of 2 pi (f t) + phase with the whole cycles of f t removed first, so the argument
// stays within a few radians however long the record (for t up to ~1e4 s at 1 kHz the cycles
// reach 1e7, where cos of the raw argument would lose ~1e-9).
std::pair<double, double> CosSin(double cycles, double phase) {
  const double arg = kTwoPi * (cycles - std::floor(cycles)) + phase;
  return {std::cos(arg), std::sin(arg)};
}

void CheckLine(const MultisineLine& line, double nyquist, const std::string& where) {
  if (!std::isfinite(line.frequency_hz) || line.frequency_hz < 0.0 ||
      line.frequency_hz >= nyquist) {
    throw InputError(where, "line frequency " + std::to_string(line.frequency_hz) +
                                " Hz must be finite, >= 0 and below Nyquist (" +
                                std::to_string(nyquist) + " Hz)");
  }
  if (!std::isfinite(line.amplitude) || line.amplitude < 0.0)
    throw InputError(where, "line amplitude must be finite and >= 0");
  if (!std::isfinite(line.phase_rad)) throw InputError(where, "line phase must be finite");
}

}  // namespace

SynthesizedRecord SynthesizePsd(const PsdSynthesisSettings& settings) {
  CheckTable(settings);
  const double fs = settings.sample_rate_hz;
  const double samples = std::round(fs * settings.duration_s);
  if (!(samples >= 3.0) || samples > kMaxSamples) {
    throw InputError(settings.where, "fs T must round to between 3 and 1e9 samples (it is " +
                                         std::to_string(fs * settings.duration_s) + ")");
  }
  const auto n = static_cast<std::size_t>(samples);
  SynthesizedRecord rec;
  rec.sample_rate_hz = fs;
  rec.resolution_hz = fs / samples;
  rec.duration_s = samples / fs;
  rec.seed = settings.seed;

  // Spectrum C_k = A_k e^{i phi_k} on bins 1 .. K; the phase of every bin is drawn, so the
  // phases at a frequency do not depend on where the PSD is zero.
  const std::size_t lines = (n + 1) / 2 - 1;
  std::vector<double> re(n, 0.0), im(n, 0.0);
  std::mt19937_64 rng(settings.seed);
  for (std::size_t k = 1; k <= lines; ++k) {
    const double u = static_cast<double>(rng() >> 11) * 0x1p-53;  // [0, 1), 53 bits
    double phi = kTwoPi * u;
    if (phi >= kTwoPi) phi = 0.0;  // u close to 1 may round up to 2 pi
    const double f = static_cast<double>(k) * fs / samples;
    const double g = InterpolatePsd(settings.frequency_hz, settings.psd, f);
    if (!(g > 0.0)) continue;
    const double a = std::sqrt(2.0 * g * rec.resolution_hz);
    rec.lines.push_back({f, a, phi});
    re[k] = a * std::cos(phi);
    im[k] = a * std::sin(phi);
  }

  LineSummer summer(n);
  summer.Sum(re, im, rec.value);
  if (!settings.derivatives) return rec;
  // i w C: Re -> -w Im C, Im -> w Re C; -w^2 C for the acceleration. Bins above K are zero.
  std::vector<double> dre(n, 0.0), dim(n, 0.0);
  for (std::size_t k = 1; k <= lines; ++k) {
    const double w = kTwoPi * (static_cast<double>(k) * fs / samples);  // as the line's f
    dre[k] = -w * im[k];
    dim[k] = w * re[k];
  }
  summer.Sum(dre, dim, rec.rate);
  for (std::size_t k = 1; k <= lines; ++k) {
    const double w = kTwoPi * (static_cast<double>(k) * fs / samples);  // as the line's f
    dre[k] = -w * w * re[k];
    dim[k] = -w * w * im[k];
  }
  summer.Sum(dre, dim, rec.acceleration);
  return rec;
}

std::vector<MultisineLine> PassageHarmonics(double speed_m_s, double spacing_m,
                                            std::span<const double> amplitudes,
                                            std::span<const double> phases_rad,
                                            const std::string& where) {
  if (!(speed_m_s > 0.0) || !std::isfinite(speed_m_s))
    throw InputError(where, "passage speed must be a finite value > 0 m/s");
  if (!(spacing_m > 0.0) || !std::isfinite(spacing_m))
    throw InputError(where, "passage spacing must be a finite value > 0 m");
  if (!phases_rad.empty() && phases_rad.size() != amplitudes.size()) {
    throw InputError(where, "passage harmonics have " + std::to_string(amplitudes.size()) +
                                " amplitudes but " + std::to_string(phases_rad.size()) + " phases");
  }
  std::vector<MultisineLine> out;
  for (std::size_t j = 0; j < amplitudes.size(); ++j) {
    const double a = amplitudes[j], phi = phases_rad.empty() ? 0.0 : phases_rad[j];
    if (!std::isfinite(a) || a < 0.0)
      throw InputError(where, "passage harmonic " + std::to_string(j + 1) +
                                  " amplitude must be finite and >= 0");
    if (!std::isfinite(phi))
      throw InputError(where,
                       "passage harmonic " + std::to_string(j + 1) + " phase must be finite");
    out.push_back({static_cast<double>(j + 1) * speed_m_s / spacing_m, a, phi});
  }
  return out;
}

void AddLines(SynthesizedRecord& record, std::span<const MultisineLine> lines,
              const std::string& where) {
  const double fs = record.sample_rate_hz;
  for (const MultisineLine& line : lines) CheckLine(line, 0.5 * fs, where);
  const bool derivatives = !record.rate.empty();
  for (const MultisineLine& line : lines) {
    const double w = kTwoPi * line.frequency_hz, a = line.amplitude;
    for (std::size_t i = 0; i < record.value.size(); ++i) {
      const auto [c, s] = CosSin(line.frequency_hz * static_cast<double>(i) / fs, line.phase_rad);
      record.value[i] += a * c;
      if (!derivatives) continue;
      record.rate[i] -= a * w * s;
      record.acceleration[i] -= a * w * w * c;
    }
    record.lines.push_back(line);
  }
}

}  // namespace nvh
