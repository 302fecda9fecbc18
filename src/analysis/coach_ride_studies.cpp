// The sensitivities and the equipment-position study of analysis `coach_ride`.
#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "acoustics/ride_comfort.h"
#include "analysis/coach_ride_internal.h"
#include "core/constants.h"
#include "core/error.h"

namespace nvh {
namespace {

using cd = std::complex<double>;

Eigen::MatrixXcd Dynamic(const CoachModel& m, double w) {
  return m.stiffness.cast<cd>() * cd(1, m.loss_factor) + m.damping.cast<cd>() * cd(0, w) -
         (w * w) * m.mass.cast<cd>();
}

// |alpha(point, wheel)| of model m at each frequency, for each wheel.
std::vector<std::vector<double>> Receptance(const CoachModel& m, int point,
                                            const std::vector<int>& wheels,
                                            const std::vector<double>& f) {
  std::vector<std::vector<double>> out(wheels.size(), std::vector<double>(f.size()));
  for (size_t i = 0; i < f.size(); ++i) {
    const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(Dynamic(m, 2 * kPi * f[i]));
    for (size_t j = 0; j < wheels.size(); ++j) {
      Eigen::VectorXcd e = Eigen::VectorXcd::Zero(m.stiffness.rows());
      e(m.wheel_vertical[static_cast<size_t>(wheels[j])]) = 1;
      out[j][i] = std::abs(lu.solve(e)(point));
    }
  }
  return out;
}

// Central differences of |alpha| at every stride-th frequency against each row's analytic
// curve (max_error), and each row's peaks.
void CheckByDifferences(const CoachRideSettings& s, const CoachModel& m, int point,
                        const std::vector<std::string>& names, const std::vector<double>& f,
                        size_t stride, std::vector<std::vector<CoachSensitivity>>& rows) {
  std::vector<double> fd_f;
  for (size_t i = 0; i < f.size(); i += stride) fd_f.push_back(f[i]);
  const auto a0 = Receptance(m, point, s.sensitivity_wheels, fd_f);
  for (size_t k = 0; k < names.size(); ++k) {
    const double p0 = rows[0][k].value, h = s.difference_step * p0;
    const CoachModel up = BuildCoachModel(WithCoachParameter(s.coach, names[k], p0 + h));
    const CoachModel down = BuildCoachModel(WithCoachParameter(s.coach, names[k], p0 - h));
    const auto a_up = Receptance(up, point, s.sensitivity_wheels, fd_f);
    const auto a_down = Receptance(down, point, s.sensitivity_wheels, fd_f);
    for (size_t j = 0; j < s.sensitivity_wheels.size(); ++j) {
      CoachSensitivity& r = rows[j][k];
      for (size_t q = 0; q < fd_f.size(); ++q) {
        const double fd = p0 * (a_up[j][q] - a_down[j][q]) / (2 * h) / a0[j][q];
        r.difference.push_back(fd);
        r.max_error = std::max(r.max_error, std::abs(fd - r.analytic[q * stride]));
      }
      const auto by_magnitude = [](double a, double b) { return std::abs(a) < std::abs(b); };
      const auto peak = std::max_element(r.scaled.begin(), r.scaled.end(), by_magnitude);
      r.peak = std::abs(*peak);
      r.peak_hz = f[static_cast<size_t>(peak - r.scaled.begin())];
      r.peak_normalised =
          std::abs(*std::max_element(r.analytic.begin(), r.analytic.end(), by_magnitude));
    }
  }
}

}  // namespace

void CoachSensitivities(const CoachRideSettings& s, const CoachModel& m, CoachRideResult* out) {
  if (s.sensitivity_point.empty()) return;
  const int node = m.NodeIndex(s.sensitivity_point);
  if (node < 0)
    throw InputError(s.where, "sensitivity point '" + s.sensitivity_point + "' is no coach node");
  const int point = m.nodes[static_cast<size_t>(node)].dof[2];
  for (int w : s.sensitivity_wheels)
    if (w < 0 || w > 3) throw InputError(s.where, "sensitivity wheels are numbered 1 to 4");
  const std::vector<std::string> names =
      s.sensitivity_parameters.empty() ? CoachParameterNames(s.coach) : s.sensitivity_parameters;
  std::vector<double>& f = out->sensitivity_frequency_hz;
  f.clear();
  for (int i = 0; i < s.sensitivity_points; ++i)
    f.push_back(s.sensitivity_f_lo_hz *
                std::pow(s.sensitivity_f_hi_hz / s.sensitivity_f_lo_hz,
                         double(i) / std::max(s.sensitivity_points - 1, 1)));
  // Central differences on every `stride`-th frequency (about 40): a check, not the result.
  const size_t stride = std::max<size_t>(1, f.size() / 40);
  std::vector<CoachDerivative> derivatives;
  for (const std::string& p : names) derivatives.push_back(DifferentiateCoach(s.coach, m, p));
  std::vector<std::vector<CoachSensitivity>> rows(s.sensitivity_wheels.size());
  for (size_t j = 0; j < s.sensitivity_wheels.size(); ++j) {
    for (const std::string& p : names) {
      CoachSensitivity r;
      r.parameter = p;
      r.value = CoachParameterValue(s.coach, p);
      r.wheel = s.sensitivity_wheels[j];
      r.analytic.assign(f.size(), 0.0);
      r.scaled.assign(f.size(), 0.0);
      rows[j].push_back(std::move(r));
    }
  }
  const Eigen::Index n = m.stiffness.rows();
  for (size_t i = 0; i < f.size(); ++i) {
    const double w = 2 * kPi * f[i];
    const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(Dynamic(m, w));
    Eigen::VectorXcd e = Eigen::VectorXcd::Zero(n);
    e(point) = 1;
    const Eigen::VectorXcd u_point = lu.solve(e);  // Z symmetric: row `point` of Z^-1
    for (size_t j = 0; j < s.sensitivity_wheels.size(); ++j) {
      Eigen::VectorXcd ew = Eigen::VectorXcd::Zero(n);
      ew(m.wheel_vertical[static_cast<size_t>(s.sensitivity_wheels[j])]) = 1;
      const Eigen::VectorXcd u_wheel = lu.solve(ew);
      const cd alpha = u_wheel(point);
      for (size_t k = 0; k < names.size(); ++k) {
        const CoachDerivative& d = derivatives[k];
        const Eigen::VectorXcd dz_u = d.stiffness.cast<cd>() * u_wheel * cd(1, m.loss_factor) +
                                      d.damping.cast<cd>() * u_wheel * cd(0, w) -
                                      d.mass.cast<cd>() * u_wheel * (w * w);
        const cd dalpha = -u_point.transpose() * dz_u;
        const double dmag = (std::conj(alpha) * dalpha).real() / std::abs(alpha);
        rows[j][k].scaled[i] = rows[j][k].value * dmag;
        rows[j][k].analytic[i] = rows[j][k].value * dmag / std::abs(alpha);
      }
    }
  }
  CheckByDifferences(s, m, point, names, f, stride, rows);
  for (auto& list : rows) {
    std::stable_sort(
        list.begin(), list.end(),
        [](const CoachSensitivity& a, const CoachSensitivity& b) { return a.peak > b.peak; });
    for (auto& r : list) out->sensitivities.push_back(std::move(r));
  }
}

void CoachEquipmentPositions(const CoachRideSettings& s, CoachRideResult* out) {
  if (!s.study) return;
  const CoachEquipmentStudy& st = *s.study;
  const auto home = std::find_if(s.coach.equipment.begin(), s.coach.equipment.end(),
                                 [&](const CoachEquipment& e) { return e.name == st.equipment; });
  if (home == s.coach.equipment.end())
    throw InputError(s.where, "study equipment '" + st.equipment + "' is not on the coach");
  const double length = s.coach.stations.back().x;
  if (!(st.x_lo >= 0 && st.x_hi > st.x_lo && st.x_hi <= length) || st.positions < 2)
    throw InputError(s.where, "study range must lie on the body (0 to " + std::to_string(length) +
                                  " m) with lo < hi and >= 2 positions");
  out->study_equipment = st.equipment;
  std::vector<double> f;
  for (int i = 0; i < st.frequency_points; ++i)
    f.push_back(s.f_lo_hz *
                std::pow(s.f_hi_hz / s.f_lo_hz, double(i) / std::max(st.frequency_points - 1, 1)));
  const size_t e = static_cast<size_t>(home - s.coach.equipment.begin());
  for (int q = 0; q < st.positions; ++q) {
    const double x = st.x_lo + (st.x_hi - st.x_lo) * q / (st.positions - 1);
    CoachParameters p = s.coach;
    auto near = std::find_if(p.stations.begin(), p.stations.end(),
                             [&](const CoachStation& c) { return std::abs(c.x - x) < 1e-3; });
    if (near == p.stations.end()) {
      CoachStation added{"study_" + st.equipment, x, ""};
      near = p.stations.insert(
          std::upper_bound(p.stations.begin(), p.stations.end(), added,
                           [](const CoachStation& a, const CoachStation& b) { return a.x < b.x; }),
          added);
    }
    p.equipment[e].station = near->name;
    const CoachModel m = BuildCoachModel(p);
    const auto psd = CoachVerticalPsds(s, m, s.body_points, f);
    CoachStudyPosition row;
    row.x = x;
    for (const auto& v : psd) {
      row.sperling_vertical.push_back(SperlingIndexFromPsd(SperlingDirection::kVertical, f, v));
      row.worst = std::max(row.worst, row.sperling_vertical.back());
    }
    out->study.push_back(std::move(row));
  }
  out->study_best = 0;
  for (size_t q = 1; q < out->study.size(); ++q)
    if (out->study[q].worst < out->study[static_cast<size_t>(out->study_best)].worst)
      out->study_best = static_cast<int>(q);
}

}  // namespace nvh
