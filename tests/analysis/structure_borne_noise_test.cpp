// The structure-borne noise chain end to end on a model small enough to write down: one wheel
// (a mass on a vertical and a lateral spring to a fixed car-body point). The test forms the
// chain's closed form line by line (contact force F = r / (a_W + a_R + a_C), blocked force
// k u_W, pressure H F_b, band means times the band roughness) and holds the analysis' band
// levels to it. It checks the plumbing (DOF order, variants, band averaging, weighting,
// incoherent sums), not the rail and contact physics (track_test, contact_test and roughness_test
// hold those).
#include <gtest/gtest.h>

#include "analysis/mode_source.h"

#include <cmath>
#include <complex>
#include <functional>
#include <numbers>
#include <string>
#include <tuple>

#include "acoustics/bands.h"
#include "acoustics/levels.h"
#include "acoustics/weighting.h"
#include "analysis/contact.h"
#include "analysis/roughness.h"
#include "analysis/structure_borne_noise.h"
#include "analysis/track.h"
#include "core/error.h"
#include "core/progress.h"
#include "model/model_builder.h"

namespace nvh {
namespace analysis_structure_borne_noise_test {

using cd = std::complex<double>;
constexpr double kM = 500.0;               // kg, wheel mass
constexpr double kKv = 2.0e6, kEta = 0.1;  // N/m, vertical spring (fd law base) and loss factor
constexpr double kKl = 3.0e6;              // N/m, lateral spring (constant)

// k(f) = kKv (1 + f / 200 Hz)(1 + i eta): frequency-dependent, so the variants differ.
class RisingStiffness final : public StiffnessLaw {
 public:
  TwoPortStiffness At(double f) const override {
    const cd k = kKv * (1 + f / 200.0) * cd(1, kEta);
    return {k, k, k};
  }
};

cd Law(double f) {
  return kKv * (1 + f / 200.0) * cd(1, kEta);
}

BuiltModel OneWheel() {
  BuiltModel b;
  StructuralSystem& s = b.system;
  s.dof_count = 12;
  std::vector<Eigen::Triplet<double>> k, e, m;
  // lateral spring node0 uy (1) to node1 uy (7, fixed): only the free diagonal matters, but keep
  // the coupling so the support force comes out of the assembled rows.
  for (auto [i, j, v] : {std::tuple{1, 1, kKl}, {7, 7, kKl}, {1, 7, -kKl}, {7, 1, -kKl}}) {
    k.emplace_back(i, j, v);
    e.emplace_back(i, j, kEta * v);
  }
  m.emplace_back(1, 1, kM);
  m.emplace_back(2, 2, kM);
  s.stiffness.resize(12, 12);
  s.stiffness.setFromTriplets(k.begin(), k.end());
  s.damping_stiffness.resize(12, 12);
  s.damping_stiffness.setFromTriplets(e.begin(), e.end());
  s.mass.resize(12, 12);
  s.mass.setFromTriplets(m.begin(), m.end());
  s.fixed_dofs = {0, 3, 4, 5, 6, 7, 8, 9, 10, 11};
  s.fd_springs.push_back({"primary/uz", 2, 8, std::make_shared<RisingStiffness>()});
  s.node_positions = {Vec3{0, 0.75, -0.43}, Vec3{0, 0.75, 0.5}};
  b.point_node = {{"contact", 0}, {"body", 1}};
  return b;
}

// A transfer function p/F = (x, y, z) Pa/N at every `step` Hz from lo to hi, as read from `file`.
TransferFunctionTable Transfer(const std::string& file, int lo, int hi, int step, cd x, cd y, cd z,
                               bool synthetic) {
  TransferFunctionTable t;
  t.file = file;
  t.synthetic = synthetic;
  for (int f = lo; f <= hi; f += step) {
    t.frequency_hz.push_back(f);
    t.pressure_per_force[0].push_back(x);
    t.pressure_per_force[1].push_back(y);
    t.pressure_per_force[2].push_back(z);
  }
  return t;
}

// The synthetic test transfer function: p/F = 0.02 Pa/N for y, 0.01i Pa/N for z.
TransferFunctionTable SyntheticTransfer() {
  return Transfer("vat.csv", 10, 3000, 10, 0, 0.02, cd(0, 0.01), true);
}

StructureBorneNoiseSettings Analysis(const TransferFunctionTable& vat) {
  StructureBorneNoiseSettings a;
  a.where = "test";
  a.name = "t";
  a.band_lo_hz = 100;
  a.band_hi_hz = 400;
  a.overall_lo_hz = 100;
  a.overall_hi_hz = 400;
  a.df_hz = 0.5;
  a.max_mode_frequency_hz = 5000;
  a.ods_count = 0;
  a.track.bays = 0;  // the track model's default length
  a.wheels = {{"contact", "w"}};
  ResponseSettings response;
  response.at.point = "contact";
  response.at.direction = 2;
  response.label = "wheel z";
  a.responses.push_back(response);
  a.connections = {{"body", "spring", "left", vat, "test"}};
  return a;
}

struct Expected {
  std::vector<double> force_db, blocked_z_db, blocked_y_db, accel_db, spl_dba;
  double overall_dba = 0;
};

// The chain's closed form for the vertical spring law `k_of_f`.
Expected ClosedForm(const StructureBorneNoiseSettings& a, const std::function<cd(double)>& k_of_f) {
  const std::vector<Band> bands = BandsInRange(3, a.band_lo_hz, a.band_hi_hz);
  const ContactParameters cp = ToContactParameters(a.contact, a.speed);
  const HertzContact h = SolveHertz(cp);
  const TrackParameters tp = ToTrackParameters(a.track);
  const double f_top = bands.back().upper_hz;
  const DiscreteTrack rail(tp, RailDirection::kVertical, std::floor(f_top / a.df_hz) * a.df_hz);
  const RoughnessSpectrum rough = Iso3095Limit();
  Expected e;
  double overall = 0;
  for (const Band& b : bands) {
    double sf = 0, sbz = 0, sa = 0, sp = 0;
    int n = 0;
    for (int i = static_cast<int>(std::ceil(b.lower_hz / a.df_hz)); i * a.df_hz < b.upper_hz; ++i) {
      const double f = i * a.df_hz, w = 2 * std::numbers::pi * f;
      const cd k = k_of_f(f);
      const cd aw = 1.0 / (k - w * w * kM);
      const cd total = aw + rail.PointReceptance(f) + ContactReceptanceAt(h, cp, w).vertical;
      const double filter = ContactFilter(w / a.speed, h.semi_axis_longitudinal);
      const cd force = 1.0 / total;
      const cd blocked = k * aw * force;
      sf += std::norm(force) * filter;
      sbz += std::norm(blocked) * filter;
      sa += std::norm(w * w * aw * force) * filter;
      sp += std::norm(0.01 * blocked) * filter;
      ++n;
    }
    const double r2 = RoughnessMeanSquareInBand(rough, a.speed, b.lower_hz, b.upper_hz);
    e.force_db.push_back(PowerToDb(sf / n * r2, kForceRef));
    e.blocked_z_db.push_back(PowerToDb(sbz / n * r2, kForceRef));
    e.accel_db.push_back(PowerToDb(sa / n * r2, kAccelRef));
    const double pa = sp / n * r2 * std::pow(10.0, WeightingDb(Weighting::kA, b.midband_hz) / 10);
    e.spl_dba.push_back(PowerToDb(pa, kSplRef));
    overall += pa;
  }
  e.overall_dba = PowerToDb(overall, kSplRef);
  return e;
}

TEST(StructureBorneNoise, OneWheelMatchesTheClosedFormInBothVariants) {
  const BuiltModel model = OneWheel();
  const StructureBorneNoiseSettings a = Analysis(SyntheticTransfer());
  NullProgress progress;
  DirectModes modes;
  const StructureBorneNoiseResult r = RunStructureBorneNoise(a, model, modes, progress);
  // Tolerance 0.05 dB: the modal basis (2 free DOFs, both modes kept) is exact; what remains is
  // rounding and the band edges, which both sides take from the same grid.
  for (int v = 0; v < 2; ++v) {
    const std::string variant = v == 0 ? "dynamic" : "constant";
    const Expected e = ClosedForm(
        a, v == 0 ? std::function<cd(double)>(Law) : [](double) { return Law(10.0); });
    const VariantLevels& rv = r.variants[v];
    const std::vector<double>& force = rv.contact_force[0].vertical_db;
    const std::vector<double>& lateral = rv.contact_force[0].lateral_db;
    const std::vector<double>& accel = rv.acceleration_db[0];
    const std::vector<double>& bz = rv.blocked_force_db[0][2];
    const std::vector<double>& spl = rv.interior_spl_dba;
    ASSERT_EQ(force.size(), e.force_db.size());
    for (size_t b = 0; b < e.force_db.size(); ++b) {
      EXPECT_NEAR(force[b], e.force_db[b], 0.05) << variant << " band " << b;
      EXPECT_NEAR(accel[b], e.accel_db[b], 0.05) << variant << " band " << b;
      EXPECT_NEAR(bz[b], e.blocked_z_db[b], 0.05) << variant << " band " << b;
      EXPECT_NEAR(spl[b], e.spl_dba[b], 0.05) << variant << " band " << b;
      // No vertical-lateral coupling in this model, and lateral roughness is zero: no lateral
      // force.
      EXPECT_LT(lateral[b], e.force_db[b] - 100) << variant << " band " << b;
    }
    EXPECT_NEAR(rv.overall_dba, e.overall_dba, 0.05) << variant;
  }
  // The stiffness law rises with frequency, so the dynamic variant transmits more at the top band.
  EXPECT_GT(r.variants[0].blocked_force_db[0][2][6], r.variants[1].blocked_force_db[0][2][6] + 3);
  EXPECT_TRUE(r.transfer_functions_synthetic);
}

TEST(StructureBorneNoise, ConnectionThatIsNotFixedIsAnError) {
  BuiltModel model = OneWheel();
  model.system.fixed_dofs = {0, 3, 4, 5, 9, 10, 11};  // body translations free
  model.system.mass.coeffRef(6, 6) = 1;
  model.system.mass.coeffRef(7, 7) = 1;
  model.system.mass.coeffRef(8, 8) = 1;
  const StructureBorneNoiseSettings a = Analysis(SyntheticTransfer());
  NullProgress progress;
  DirectModes modes;
  try {
    RunStructureBorneNoise(a, model, modes, progress);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("must be a fixed point"), std::string::npos) << e.what();
  }
}

TEST(StructureBorneNoise, TransferFunctionNotCoveringTheRangeIsAnError) {
  const StructureBorneNoiseSettings a =
      Analysis(Transfer("short.csv", 100, 200, 100, 0, 0, 1, false));
  NullProgress progress;
  DirectModes modes;
  try {
    RunStructureBorneNoise(a, OneWheel(), modes, progress);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("short.csv"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("covers 100-200 Hz"), std::string::npos) << e.what();
  }
}

}  // namespace analysis_structure_borne_noise_test
}  // namespace nvh
