// The coach ride model ([coach-ride], analysis/coach_model.h, analysis/coach_ride.h) against
// closed forms (mass, statics, Hertz tangent, time lags), the paper's published frequencies, and
// second methods (Guyan against the full model, analytic derivatives against central
// differences, the lagged-input matrix product against a scalar phasor sum).
#include "analysis/coach_ride.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "core/constants.h"
#include "core/error.h"

namespace nvh {
namespace analysis_coach_ride_test {

// A run small enough for a unit test: fewer frequencies, a few sensitivity parameters.
CoachRideSettings Settings() {
  CoachRideSettings s;
  s.where = "test";
  s.coach = LhbCoachParameters();
  s.speed = 90 / 3.6;
  s.vertical = IndianVerticalIrregularity();
  s.lateral = IndianLateralIrregularity();
  s.frequency_points = 300;
  s.body_points = {"left_end", "bio_tank_1", "tu_bb", "bio_tank_2", "right_end"};
  s.bogie_points = {"bogie_1_centre"};
  s.modes_listed = 14;
  s.sensitivity_point = "tu_bb";
  s.sensitivity_parameters = {"h3", "h11", "kpe12", "kse13", "kse46", "m39", "m45", "cs"};
  s.sensitivity_points = 80;
  return s;
}

const CoachRideResult& Result() {
  static const CoachRideResult r = RunCoachRide(Settings());
  return r;
}

// The rigid vertical translation's mass is every mass of the model: body beam rho A L, the two
// frame beams rho A (h11 + h12), equipment, bolsters, wheelsets (closed form from the data).
TEST(CoachModel, RigidTranslationCarriesEveryMass) {
  const CoachParameters p = LhbCoachParameters();
  const CoachModel m = BuildCoachModel(p);
  double expected = p.body.density * p.body.area * p.stations.back().x +
                    p.bogie.density * p.bogie.area * 4 * 1.28 + 2 * p.bolster_mass +
                    4 * p.wheelset_mass;
  double equipment = 0;
  for (const CoachEquipment& e : p.equipment) equipment += e.mass;
  expected += equipment;
  EXPECT_NEAR(equipment, 4528, 1e-9);  // Table 2: 425 + 635 + 450 + 1000 + 1000 + 593 + 425
  Eigen::VectorXd u = Eigen::VectorXd::Zero(m.mass.rows());
  for (const CoachNode& n : m.nodes) u(n.dof[2]) = 1;
  EXPECT_NEAR(u.dot(m.mass * u), expected, 1e-9 * expected);
  // The stated body mass 30639.2 kg is the datum of the chosen density (sec. 2.3.1).
  EXPECT_NEAR(p.body.density * p.body.area * p.stations.back().x, 30639.2, 0.5);
}

// Under gravity the four contact springs carry the whole weight (statics, exact up to the
// solve's rounding), and each bogie's pair half of it up to the lengthwise mass asymmetry.
TEST(CoachModel, ContactSpringsCarryTheWeight) {
  const CoachModel m = BuildCoachModel(LhbCoachParameters());
  Eigen::VectorXd g = Eigen::VectorXd::Zero(m.mass.rows());
  for (const CoachNode& n : m.nodes) g(n.dof[2]) = -9.81;
  const Eigen::VectorXd f = m.mass * g;
  const Eigen::VectorXd u = m.stiffness.ldlt().solve(f);
  double reaction = 0;
  for (int w = 0; w < 4; ++w) reaction += m.contact_vertical[w] * u(m.wheel_vertical[w]);
  EXPECT_NEAR(reaction, f.sum(), 1e-8 * std::abs(f.sum()));
}

// Eq. 16: k_h = dF/dy of F = C_H y^1.5 at the static load (central difference at y0). The
// paper's 5.5e8 N/m comes out with the load 40600 / 8 = 5075 taken as a number (kilograms); in
// newtons the same formula gives 2.15^(1/3) = 1.29 times more (9.81^(1/3) = 2.14).
TEST(CoachModel, HertzTangentIsTheLawsSlope) {
  const double c = 1e11, load = 5075 * 9.80665;
  const double y0 = std::pow(load / c, 2.0 / 3), h = 1e-6 * y0;
  const double slope = (c * std::pow(y0 + h, 1.5) - c * std::pow(y0 - h, 1.5)) / (2 * h);
  EXPECT_NEAR(HertzTangentStiffness(c, load), slope, 1e-8 * slope);
  EXPECT_NEAR(HertzTangentStiffness(c, 5075), 5.5e8, 0.01 * 5.5e8);  // the paper's number
}

// Table 7's time lags at 90 km/h: b / v for b = 2.56, 14.9, 17.46 m, printed to 0.01 s.
TEST(CoachRide, WheelDelaysAreTable7) {
  const CoachRideResult& r = Result();
  ASSERT_EQ(r.wheel_delay_s.size(), 4u);
  EXPECT_EQ(r.wheel_delay_s[0], 0);
  // The paper truncates to 0.01 s (14.9 / 25 = 0.596 is printed 0.59, 17.46 / 25 = 0.698 0.69).
  const double printed[3] = {0.10, 0.59, 0.69};
  for (int j = 1; j < 4; ++j) {
    EXPECT_GE(r.wheel_delay_s[j], printed[j - 1]) << j;
    EXPECT_LT(r.wheel_delay_s[j], printed[j - 1] + 0.01) << j;
  }
}

// Guyan's reduction is a Rayleigh-Ritz projection: a reduced mode's frequency lies at or above
// the full mode of the same shape, to rounding. The reduced models keep no rotation, so the roll
// modes (body and bogie frames) have no partner.
TEST(CoachRide, GuyanFrequenciesBoundTheFullModel) {
  const CoachRideResult& r = Result();
  EXPECT_EQ(r.full_dofs, 17 * 5 + 4 * 2);
  EXPECT_EQ(r.reduced_dofs, 21 * 2);
  for (const CoachMode& m : r.modes) {
    if (m.label.find("roll") != std::string::npos) {
      EXPECT_EQ(m.guyan_hz, 0) << m.label;
      continue;
    }
    EXPECT_GT(m.guyan_mac, 0.9) << m.label;
    EXPECT_GE(m.guyan_hz, m.full_hz * (1 - 1e-9)) << m.label;
  }
}

// The paper's eight frequencies (sec. 2.3.1: 0.41, 0.82, 0.91, 6.18, 6.18, 8.95, 8.95, 12.48 Hz)
// are reproduced by the retained-mass shortcut of eq. 34, not by Guyan's mass: the bogie pitch
// is 8.96 Hz with M_mm and 9.46 Hz with T^T M T (and in the full model).
// The frequencies were compared after the model was built. Tolerances: body modes 3 %, the
// spread of the paper's own body data (7406 against 7794 kg/m^3 moves them by 2.1 %, the
// printed 0.41 is +-1.2 %); bogie modes 1.5 %, the printed rounding plus the coupling to the
// body and contact springs the paper's shortcut leaves out (0.5 % between the models here).
TEST(CoachRide, ShortcutMassReproducesThePapersFrequencies) {
  const CoachRideResult& r = Result();
  auto find = [&](const std::string& label) -> const CoachMode* {
    for (const CoachMode& m : r.modes)
      if (m.label == label) return &m;
    return nullptr;
  };
  // The paper's list has no yaw (0.45 Hz here) and no roll (its reduced model has none).
  const struct {
    const char* label;
    double paper_hz, tolerance;
  } rows[] = {{"body lateral", 0.41, 0.03},    {"body bounce", 0.82, 0.03},
              {"body pitch", 0.91, 0.03},      {"bogie 1 bounce", 6.18, 0.015},
              {"bogie 2 bounce", 6.18, 0.015}, {"bogie 1 pitch", 8.95, 0.015},
              {"bogie 2 pitch", 8.95, 0.015},  {"bogie 1 lateral", 12.48, 0.015}};
  for (const auto& row : rows) {
    const CoachMode* m = find(row.label);
    ASSERT_NE(m, nullptr) << row.label;
    EXPECT_NEAR(m->shortcut_hz, row.paper_hz, row.tolerance * row.paper_hz) << row.label;
  }
  // Guyan's consistent reduced mass (and the full model) put the bogie pitch 5 % higher.
  for (const char* label : {"bogie 1 pitch", "bogie 2 pitch"}) {
    EXPECT_GT(find(label)->guyan_hz, 1.04 * 8.95) << label;
    EXPECT_GT(find(label)->full_hz, 1.04 * 8.95) << label;
  }
}

// Damping. The diagonal approximation's ratio is eta / 2 plus the modal damper term; the paper's
// eq. 12 replaces eta / 2 by eta / 2 pi. Modes no damper touches (lateral, yaw) carry the
// hysteretic loss alone, whose complex root s = i w sqrt(1 + i eta) has the closed-form ratio
// sin(atan(eta) / 2) (to 1e-6: the dense eigensolver's backward error on the first-order matrix,
// whose eigenvalues span (200 Hz / 0.4 Hz)^2 ~ 2.5e5, times rounding). The bogie bounce is
// overdamped by the primary and secondary dampers on the 1878 kg frame beam (diagonal ratio above
// 1, a real root pair).
TEST(CoachRide, DampingRatiosOfTheThreeRecipes) {
  const CoachRideResult& r = Result();
  const double eta = 0.025;
  for (const CoachMode& m : r.modes) {
    EXPECT_NEAR(m.zeta_diagonal - m.zeta_paper_eq12, eta / 2 - eta / (2 * kPi), 1e-12);
    if (m.label.find("lateral") != std::string::npos || m.label.find("yaw") != std::string::npos) {
      EXPECT_NEAR(m.zeta_complex, std::sin(std::atan(eta) / 2), 1e-6) << m.label;
    }
    if (m.label.rfind("bogie", 0) == 0 && m.label.find("bounce") != std::string::npos) {
      EXPECT_GT(m.zeta_diagonal, 1) << m.label;
      EXPECT_GT(m.zeta_complex, 0.999) << m.label;
    }
    // The paper's eq. 13 matrix Phi [cr] Phi^T (no mass matrices) is almost no damping at all.
    EXPECT_LT(m.zeta_paper_eq13, 0.02) << m.label;
  }
}

// The four-wheel vertical PSD from the matrix product S_a = A S_x A^H equals the scalar phasor
// sum |sum_j A_j e^{-i w tau_j}|^2 G (one track profile met four times), recomputed here from
// the model's matrices at every tenth frequency; 1e-9 relative (rounding of two LU solves).
TEST(CoachRide, LaggedInputsAgreeWithThePhasorSum) {
  const CoachRideSettings s = Settings();
  const CoachRideResult& r = Result();
  const CoachModel& m = r.model;
  const int point = m.nodes[static_cast<size_t>(m.NodeIndex("tu_bb"))].dof[2];
  for (size_t i = 0; i < r.frequency_hz.size(); i += 10) {
    const double f = r.frequency_hz[i], w = 2 * kPi * f;
    const Eigen::MatrixXcd z =
        m.stiffness.cast<std::complex<double>>() * std::complex<double>(1, m.loss_factor) +
        m.damping.cast<std::complex<double>>() * std::complex<double>(0, w) -
        w * w * m.mass.cast<std::complex<double>>();
    std::complex<double> sum = 0;
    for (int j = 0; j < 4; ++j) {
      Eigen::VectorXcd e = Eigen::VectorXcd::Zero(z.rows());
      e(m.wheel_vertical[j]) = m.contact_vertical[j];
      const std::complex<double> a = -w * w * z.partialPivLu().solve(e)(point);
      sum += a * std::polar(1.0, -w * r.wheel_delay_s[j]);
    }
    const double expected = std::norm(sum) * TemporalPsd(s.vertical, s.speed, f);
    EXPECT_NEAR(r.body[2].vertical_psd[i], expected, 1e-9 * expected + 1e-30) << f;
  }
}

// Below the first condensed (rotational) mode the Guyan model's response equals the full
// model's: within 2 % up to 5 Hz at the body centre (the body's own first rotation-dominated
// mode is far above 40 Hz; the 2 % is the inertia the shortcut-free T^T M T still misplaces).
TEST(CoachRide, GuyanResponseMatchesTheFullModelAtLowFrequency) {
  const CoachRideResult& r = Result();
  for (size_t i = 0; i < r.frequency_hz.size() && r.frequency_hz[i] < 5; ++i) {
    const double full = r.body[2].vertical_psd[i], guyan = r.body[2].vertical_guyan_psd[i];
    EXPECT_NEAR(guyan, full, 0.02 * full) << r.frequency_hz[i];
  }
}

// The paper's Fig. 15 statements. With the leading wheel alone excited, the largest vertical PSD
// is larger at the leading (left) end than at the right end. The minimum near the centre holds
// for the four lagged wheels (bounce and pitch have their nodes there); with one wheel the far
// end is lower still (docs/coach_ride.md).
TEST(CoachRide, PeaksAlongTheBody) {
  const CoachRideResult& r = Result();
  auto peak = [](const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); };
  EXPECT_GT(peak(r.body[0].vertical_single_wheel_psd), peak(r.body[4].vertical_single_wheel_psd));
  EXPECT_GT(peak(r.body[0].vertical_single_wheel_psd), peak(r.body[2].vertical_single_wheel_psd));
  for (size_t p : {0u, 1u, 3u, 4u}) {
    EXPECT_LT(peak(r.body[2].vertical_psd), peak(r.body[p].vertical_psd)) << r.body[p].point;
    EXPECT_LT(r.body[2].vertical_rms, r.body[p].vertical_rms) << r.body[p].point;
  }
}

// dK, dM, dC of DifferentiateCoach against central differences of the assembled matrices:
// relative step 1e-6, tolerance 1e-6 of the derivative's norm (truncation ~1e-12, rounding
// ~1e-16 K / 1e-6 h).
TEST(CoachModel, DerivativesMatchCentralDifferences) {
  const CoachParameters p = LhbCoachParameters();
  const CoachModel m = BuildCoachModel(p);
  for (const char* name : {"h3", "h8", "h12", "kpe34", "kse46", "kwe2", "klbf2", "m42", "cp"}) {
    const double v = CoachParameterValue(p, name), h = 1e-6 * v;
    const CoachModel up = BuildCoachModel(WithCoachParameter(p, name, v + h));
    const CoachModel down = BuildCoachModel(WithCoachParameter(p, name, v - h));
    const CoachDerivative d = DifferentiateCoach(p, m, name);
    const Eigen::MatrixXd dk = (up.stiffness - down.stiffness) / (2 * h);
    const Eigen::MatrixXd dm = (up.mass - down.mass) / (2 * h);
    const Eigen::MatrixXd dc = (up.damping - down.damping) / (2 * h);
    EXPECT_LE((d.stiffness - dk).norm(), 1e-6 * std::max(dk.norm(), 1e-30 + d.stiffness.norm()))
        << name;
    EXPECT_LE((d.mass - dm).norm(), 1e-6 * std::max(dm.norm(), 1e-30)) << name;
    EXPECT_LE((d.damping - dc).norm(), 1e-6 * std::max(dc.norm(), 1e-30)) << name;
  }
}

// The FRF sensitivities: analytic against central differences of |alpha| (relative step 1e-4:
// truncation ~1e-8 of the curvature, rounding ~1e-16 / 1e-4 = 1e-12), the absolute error of the
// normalised sensitivity within 1e-5 at every checked frequency.
TEST(CoachRide, SensitivitiesMatchCentralDifferences) {
  const CoachRideResult& r = Result();
  ASSERT_EQ(r.sensitivities.size(), 2 * Settings().sensitivity_parameters.size());
  for (const CoachSensitivity& x : r.sensitivities) {
    EXPECT_LT(x.max_error, 1e-5) << x.parameter << " wheel " << x.wheel + 1;
    EXPECT_GT(x.peak, 0) << x.parameter;
  }
}

// The equipment study rebuilds the model for each position; put the equipment back on its own
// station and the study's Wz must be the main run's (the same model built two ways).
TEST(CoachRide, StudyAtTheHomeStationReproducesTheMainRun) {
  CoachRideSettings s = Settings();
  s.sensitivity_point.clear();
  const double home = s.coach.stations[3].x;  // tu_bb
  s.study = CoachEquipmentStudy{"tu_bb", home, home + 1.0, 2, s.frequency_points};
  const CoachRideResult r = RunCoachRide(s);
  ASSERT_EQ(r.study.size(), 2u);
  EXPECT_EQ(r.study[0].x, home);
  for (size_t p = 0; p < r.body.size(); ++p)
    EXPECT_NEAR(r.study[0].sperling_vertical[p], r.body[p].sperling_vertical, 1e-9) << p;
}

TEST(CoachModel, RejectsBadInput) {
  CoachParameters p = LhbCoachParameters();
  p.equipment[0].station = "nowhere";
  EXPECT_THROW(BuildCoachModel(p), InputError);
  p = LhbCoachParameters();
  p.stations[2].x = p.stations[1].x;
  EXPECT_THROW(BuildCoachModel(p), InputError);
  EXPECT_THROW(
      DifferentiateCoach(LhbCoachParameters(), BuildCoachModel(LhbCoachParameters()), "h99"),
      InputError);
}

}  // namespace analysis_coach_ride_test
}  // namespace nvh
