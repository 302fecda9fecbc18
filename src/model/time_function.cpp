// Input histories with exact derivatives (model/time_function.h).
#include "model/time_function.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/constants.h"
#include "core/error.h"

namespace nvh {
namespace {

void RequireFinite(double x, const std::string& where, const std::string& what) {
  if (!std::isfinite(x)) throw InputError(where, what + " must be finite");
}
void RequirePositive(double x, const std::string& where, const std::string& what) {
  if (!(x > 0.0) || !std::isfinite(x))
    throw InputError(where, what + " must be a finite value > 0");
}

// Second derivatives of the natural cubic spline through (t, y): the tridiagonal system of
// continuity of the first derivative, zero curvature at both ends (Thomas algorithm; the matrix is
// strictly diagonally dominant, so no pivoting is needed).
std::vector<double> NaturalSplineCurvatures(const std::vector<double>& t,
                                            const std::vector<double>& y) {
  const size_t n = t.size();
  std::vector<double> y2(n, 0.0), c(n, 0.0), r(n, 0.0);
  for (size_t i = 1; i + 1 < n; ++i) {
    const double h0 = t[i] - t[i - 1], h1 = t[i + 1] - t[i];
    const double diag = 2.0 * (h0 + h1) - h0 * c[i - 1];
    c[i] = h1 / diag;
    const double rhs = 6.0 * ((y[i + 1] - y[i]) / h1 - (y[i] - y[i - 1]) / h0);
    r[i] = (rhs - h0 * r[i - 1]) / diag;
  }
  for (size_t i = n - 1; i-- > 1;) y2[i] = r[i] - c[i] * y2[i + 1];
  return y2;
}

}  // namespace

StepFunction::StepFunction(double amplitude, double start_time, double ramp_time,
                           const std::string& where)
    : amplitude_(amplitude), start_(start_time), ramp_(ramp_time) {
  RequireFinite(amplitude, where, "step amplitude");
  RequireFinite(start_time, where, "start time (s)");
  if (!(ramp_time >= 0.0) || !std::isfinite(ramp_time))
    throw InputError(where, "ramp time must be a finite value >= 0 s");
}

TimeValue StepFunction::At(double t) const {
  const double tau = t - start_;
  if (tau < 0.0) return {};
  if (ramp_ == 0.0 || tau >= ramp_) return {amplitude_, 0.0, 0.0};
  const double w = kPi / ramp_;
  return {0.5 * amplitude_ * (1.0 - std::cos(w * tau)), 0.5 * amplitude_ * w * std::sin(w * tau),
          0.5 * amplitude_ * w * w * std::cos(w * tau)};
}

RoundedStep::RoundedStep(double amplitude, double omega, double gamma, double start_time,
                         const std::string& where)
    : amplitude_(amplitude), omega_(omega), gamma_(gamma), start_(start_time) {
  RequireFinite(amplitude, where, "rounded-step amplitude");
  RequirePositive(omega, where, "rounded-step w (rad/s)");
  RequirePositive(gamma, where, "rounded-step g");
  RequireFinite(start_time, where, "start time (s)");
}

TimeValue RoundedStep::At(double t) const {
  const double tau = t - start_;
  if (tau < 0.0) return {};
  const double s = omega_ * tau, g = gamma_, e = std::exp(-g * s);
  return {amplitude_ * (1.0 - (1.0 + g * s) * e), amplitude_ * omega_ * g * g * s * e,
          amplitude_ * omega_ * omega_ * g * g * (1.0 - g * s) * e};
}

SineFunction::SineFunction(double amplitude, double frequency_hz, double phase_rad,
                           double start_time, const std::string& where)
    : amplitude_(amplitude),
      omega_(2.0 * kPi * frequency_hz),
      phase_(phase_rad),
      start_(start_time) {
  RequireFinite(amplitude, where, "sine amplitude");
  RequirePositive(frequency_hz, where, "sine frequency (Hz)");
  RequireFinite(phase_rad, where, "sine phase (rad)");
  RequireFinite(start_time, where, "start time (s)");
}

TimeValue SineFunction::At(double t) const {
  const double tau = t - start_;
  if (tau < 0.0) return {};
  const double p = omega_ * tau + phase_;
  return {amplitude_ * std::sin(p), amplitude_ * omega_ * std::cos(p),
          -amplitude_ * omega_ * omega_ * std::sin(p)};
}

SweepFunction::SweepFunction(SweepKind kind, double amplitude, double f0_hz, double f1_hz,
                             double duration, double start_time, const std::string& where)
    : kind_(kind),
      amplitude_(amplitude),
      f0_(f0_hz),
      f1_(f1_hz),
      duration_(duration),
      start_(start_time) {
  RequireFinite(amplitude, where, "sweep amplitude");
  RequirePositive(f0_hz, where, "sweep start frequency (Hz)");
  RequirePositive(f1_hz, where, "sweep end frequency (Hz)");
  RequirePositive(duration, where, "sweep duration (s)");
  RequireFinite(start_time, where, "start time (s)");
}

SweepFunction::Phase SweepFunction::PhaseAt(double tau) const {
  const double s = std::min(tau, duration_);
  Phase p{};
  if (kind_ == SweepKind::kLinear || f0_ == f1_) {
    const double slope = (f1_ - f0_) / duration_;  // Hz/s
    p = {2.0 * kPi * (f0_ * s + 0.5 * slope * s * s), 2.0 * kPi * (f0_ + slope * s),
         2.0 * kPi * slope};
  } else {
    const double rate = std::log(f1_ / f0_) / duration_;  // 1/s: f = f0 e^(rate s)
    const double f = f0_ * std::exp(rate * s);
    p = {2.0 * kPi * (f - f0_) / rate, 2.0 * kPi * f, 2.0 * kPi * f * rate};
  }
  if (tau > duration_) {
    p.phase += 2.0 * kPi * f1_ * (tau - duration_);
    p.acceleration = 0.0;
  }
  return p;
}

TimeValue SweepFunction::At(double t) const {
  const double tau = t - start_;
  if (tau < 0.0) return {};
  const Phase p = PhaseAt(tau);
  const double s = std::sin(p.phase), c = std::cos(p.phase);
  return {amplitude_ * s, amplitude_ * p.rate * c,
          amplitude_ * (p.acceleration * c - p.rate * p.rate * s)};
}

SampledFunction::SampledFunction(std::vector<double> time, std::vector<double> value,
                                 const std::string& where)
    : t_(std::move(time)), y_(std::move(value)) {
  if (t_.size() != y_.size()) throw InputError(where, "as many values as sample times expected");
  if (t_.size() < 2) throw InputError(where, "at least 2 samples (time, value) needed");
  for (size_t i = 0; i < t_.size(); ++i) {
    RequireFinite(t_[i], where, "sample time (s)");
    RequireFinite(y_[i], where, "sample value");
    if (i > 0 && !(t_[i] > t_[i - 1]))
      throw InputError(
          where, "sample times must be strictly increasing (sample " + std::to_string(i + 1) + ")");
  }
  y2_ = NaturalSplineCurvatures(t_, y_);
}

TimeValue SampledFunction::At(double t) const {
  if (t <= t_.front()) return {y_.front(), 0.0, 0.0};
  if (t >= t_.back()) return {y_.back(), 0.0, 0.0};
  const size_t i = static_cast<size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
  const double h = t_[i + 1] - t_[i];
  const double a = (t_[i + 1] - t) / h, b = 1.0 - a;
  return {a * y_[i] + b * y_[i + 1] +
              ((a * a * a - a) * y2_[i] + (b * b * b - b) * y2_[i + 1]) * h * h / 6.0,
          (y_[i + 1] - y_[i]) / h - (3.0 * a * a - 1.0) / 6.0 * h * y2_[i] +
              (3.0 * b * b - 1.0) / 6.0 * h * y2_[i + 1],
          a * y2_[i] + b * y2_[i + 1]};
}

}  // namespace nvh
