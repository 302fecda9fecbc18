#include "analysis/track_irregularity.h"

#include <cmath>
#include <numbers>

#include "core/constants.h"
#include "core/error.h"

namespace nvh {
namespace {

// The spatial frequency of a wavelength in the PSD's unit.
double SpatialFrequency(const IrregularityPsd& psd, double wavelength) {
  return (psd.unit == SpatialFrequencyUnit::kCyclesPerMetre ? 1.0 : kTwoPi) / wavelength;
}

}  // namespace

IrregularityPsd IndianVerticalIrregularity() {
  IrregularityPsd p;
  p.where = "Indian Railways vertical unevenness ([coach-ride] eq. 1)";
  p.coefficient = 0.0958e-6;  // mm^2 -> m^2
  p.exponent = 2.1382;
  return p;
}

IrregularityPsd IndianLateralIrregularity() {
  IrregularityPsd p;
  p.where = "Indian Railways lateral unevenness ([coach-ride] eq. 2)";
  p.coefficient = 0.0554e-6;
  p.exponent = 2.2686;
  return p;
}

void ValidateIrregularity(const IrregularityPsd& psd) {
  if (!(psd.coefficient > 0) || !std::isfinite(psd.coefficient))
    throw InputError(psd.where, "the PSD coefficient must be a finite number > 0");
  if (!std::isfinite(psd.exponent)) throw InputError(psd.where, "the PSD exponent must be finite");
  if (!(psd.wavelength_min > 0) || !(psd.wavelength_max > psd.wavelength_min) ||
      !std::isfinite(psd.wavelength_max))
    throw InputError(psd.where, "expected wavelengths 0 < lambda_min < lambda_max (m)");
}

double SpatialPsd(const IrregularityPsd& psd, double omega) {
  const double lo = SpatialFrequency(psd, psd.wavelength_max);
  const double hi = SpatialFrequency(psd, psd.wavelength_min);
  if (!(omega >= lo && omega <= hi)) return 0.0;
  return psd.coefficient * std::pow(omega, -psd.exponent);
}

double TemporalPsd(const IrregularityPsd& psd, double speed, double frequency_hz) {
  const double scale = psd.unit == SpatialFrequencyUnit::kCyclesPerMetre ? 1.0 : kTwoPi;
  return SpatialPsd(psd, scale * frequency_hz / speed) * scale / speed;
}

}  // namespace nvh
