// Issue 3 validation on the shipped bogie geometry: the reduced (modal + residual) model against
// the direct UMFPACK solve, reciprocity, and equilibrium of the blocked forces in the static
// limit. The model is the bogie frame on four primary springs with frequency-dependent two-port
// laws, the axleboxes fixed: once on the committed coarse mesh (tests/data/solve/README.md, 60
// lines) and once on the shipped mesh (25 lines, about 3 min).
//
// Band: 30-1000 Hz analysis, modes to 1.5 x 1000 Hz (the default limit).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "core/constants.h"
#include "mesh/load.h"
#include "model/model_builder.h"
#include "solve/direct_response.h"
#include "solve/frequency_response.h"
#include "solve/modes.h"
#include "solve/reduced_model.h"

namespace nvh {
namespace solve_bogie_frf_test {

using cd = std::complex<double>;

constexpr double kTopHz = 1000;
constexpr double kLowHz = 30;
constexpr double kModeFactor = 1.5;  // modes to 1.5 x the top frequency: the default
constexpr double kStaticHz = 0.1;

// Rubber-metal primary spring with an intermediate plate: stiffness ka from end 1 (seat) to an
// internal mass m, kb from the mass to end 2 (axlebox); ka = 3 k(f), kb = 1.5 k(f) so that the
// static series stiffness is k(f) = k0 (1 + (f/f0)^2)(1 + i eta). Eliminating the mass,
//   k11 = ka - ka^2/Dm, k22 = kb - kb^2/Dm, k12 = ka kb/Dm, Dm = ka + kb - w^2 m,
// so k11, k22 and k12 all differ above the static limit (grounded parts -w^2 m ka/Dm etc.).
class PrimarySpringLaw final : public StiffnessLaw {
 public:
  PrimarySpringLaw(double k0, double f0, double eta, double mass)
      : k0_(k0), f0_(f0), eta_(eta), mass_(mass) {}
  TwoPortStiffness At(double f) const override {
    const cd k = k0_ * (1.0 + (f / f0_) * (f / f0_)) * cd(1.0, eta_);
    const cd ka = 3.0 * k, kb = 1.5 * k;
    const double w = 2 * kPi * f;
    const cd dm = ka + kb - w * w * mass_;
    return {ka - ka * ka / dm, kb - kb * kb / dm, ka * kb / dm};
  }

 private:
  double k0_, f0_, eta_, mass_;
};

// Named points of meshes/bogie_frame.points.toml (embedded in the generator, so mesh nodes of
// the coarse mesh too; the axleboxes are off the mesh, 0.26 m below the seats).
struct NamedPosition {
  const char* name;
  Vec3 position;
};
const std::vector<NamedPosition>& BogiePoints() {
  static const std::vector<NamedPosition> points = {
      {"primary_seat_front_left", {1.15, 1.0, 0.26}},
      {"primary_seat_front_right", {1.15, -1.0, 0.26}},
      {"primary_seat_rear_left", {-1.15, 1.0, 0.26}},
      {"primary_seat_rear_right", {-1.15, -1.0, 0.26}},
      {"air_spring_left", {0.0, 1.0, 0.282}},
      {"side_frame_middle_left", {0.0, 1.119, 0.141}},
      {"side_frame_middle_right", {0.0, -1.119, 0.141}},
      {"transom_middle_front", {0.35, 0.0, 0.258}},
      {"transom_middle_rear", {-0.35, 0.0, 0.258}}};
  return points;
}
const char* const kCorners[4] = {"front_left", "front_right", "rear_left", "rear_right"};

ModelDescription BogieDescription() {
  ModelDescription d;
  const Material steel{2.1e11, 0.3, 7850, 0.08};
  const std::pair<const char*, double> parts[] = {{"side_frame_flange", 0.018},
                                                  {"side_frame_web", 0.012},
                                                  {"transom_flange", 0.016},
                                                  {"transom_web", 0.010},
                                                  {"seat", 0.025},
                                                  {"air_spring_seat", 0.020},
                                                  {"damper_bracket", 0.016},
                                                  {"traction_bracket", 0.020}};
  for (const auto& [name, t] : parts) d.parts[name] = ShellProperty{steel, t};
  // Embedded points snap at 0 mm; 5 mm (the shipped scenario's limit) only guards typos.
  for (const NamedPosition& p : BogiePoints())
    d.points.push_back({p.name, p.position, false, 0.005});
  for (int i = 0; i < 4; ++i) {
    const std::string c = kCorners[i];
    const std::string seat = "primary_seat_" + c, axle = "axlebox_" + c;
    const Vec3 s = BogiePoints()[static_cast<size_t>(i)].position;  // the seats come first
    d.points.push_back({axle, Vec3{s.x, s.y, 0.0}, true, 0});
    SpringSpec spring;
    spring.name = "primary_" + c;
    spring.point1 = seat;
    spring.point2 = axle;
    // Metro primary suspension: soft vertically (1.2 MN/m), stiffer in shear; internal plate 15 kg.
    spring.laws[0] = std::make_shared<PrimarySpringLaw>(6e6, 150, 0.12, 15);
    spring.laws[1] = std::make_shared<PrimarySpringLaw>(4e6, 150, 0.12, 15);
    spring.laws[2] = std::make_shared<PrimarySpringLaw>(1.2e6, 120, 0.12, 15);
    d.springs.push_back(spring);
    d.fixed.push_back(FixSpec{axle});  // all six DOFs: the reactions are the blocked forces
  }
  return d;
}

// Built once for the suite: model, modes, both solvers and the sweeps they share.
struct BogieCase {
  BuiltModel model;
  ModalResult modes;
  std::unique_ptr<DirectResponse> direct;
  std::unique_ptr<ReducedModel> reduced;      // residual vectors at the loads and responses
  std::unique_ptr<ReducedModel> reduced_min;  // residual vectors at the loads only (reported)
  FrfRequest request;
  std::vector<double> freqs;
  std::vector<FrfResult> rd, rr, rr_min;
  int skip_half_width = 1;  // lines skipped either side of a sampled local minimum of |H|

  int Dof(const std::string& point, int direction) const {
    return 6 * model.point_node.at(point) + direction;
  }
};

std::unique_ptr<BogieCase> BuildCase(const std::string& obj, int lines, int skip_half_width) {
  auto c = std::make_unique<BogieCase>();
  c->skip_half_width = skip_half_width;
  const LoadedMesh mesh = LoadMesh(obj, {});
  c->model = BuildModel(mesh.mesh, BogieDescription());
  ModalOptions mo;
  mo.max_frequency_hz = kModeFactor * kTopHz;
  mo.reference_frequency_hz = kLowHz;
  c->modes = ComputeModes(c->model.system, mo);
  FrfRequest& r = c->request;
  r.input_dofs = {c->Dof("primary_seat_front_left", 2), c->Dof("side_frame_middle_left", 1),
                  c->Dof("transom_middle_front", 2)};
  r.output_dofs = {c->Dof("primary_seat_front_left", 2), c->Dof("side_frame_middle_left", 1),
                   c->Dof("transom_middle_front", 2),    c->Dof("side_frame_middle_right", 1),
                   c->Dof("side_frame_middle_left", 2),  c->Dof("transom_middle_rear", 2),
                   c->Dof("air_spring_left", 2),         c->Dof("primary_seat_rear_right", 2)};
  for (const char* k : kCorners)
    for (int d = 0; d < 3; ++d) r.support_dofs.push_back(c->Dof(std::string("axlebox_") + k, d));
  c->direct = std::make_unique<DirectResponse>(c->model.system);
  // Residual vectors (static and second order, ReductionOptions) at the response DOFs too: with
  // residuals at the loads and springs only, the truncated modes' part still reaches 0.29 dB
  // near 930 Hz at transom_middle_rear z on the coarse mesh (printed below; with static
  // residuals only it was 1.6 dB there, and 0.41 dB with the response DOFs added).
  std::vector<int> residual_dofs = r.input_dofs;
  residual_dofs.insert(residual_dofs.end(), r.output_dofs.begin(), r.output_dofs.end());
  c->reduced =
      std::make_unique<ReducedModel>(c->model.system, c->modes, ReductionOptions{residual_dofs});
  c->reduced_min =
      std::make_unique<ReducedModel>(c->model.system, c->modes, ReductionOptions{r.input_dofs});
  c->freqs = FrequencyGrid(kLowHz, kTopHz, (kTopHz - kLowHz) / (lines - 1));
  c->rd = Sweep(*c->direct, c->freqs, r);
  c->rr = Sweep(*c->reduced, c->freqs, r);
  c->rr_min = Sweep(*c->reduced_min, c->freqs, r);
  return c;
}

// The committed coarse mesh (9,552 DOF): 60 lines, fast.
class BogieFrf : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    case_ = BuildCase(std::string(NVH_TEST_DATA_DIR) + "/solve/bogie_frame_coarse.obj", 60, 1);
  }
  static void TearDownTestSuite() { case_.reset(); }
  static std::unique_ptr<BogieCase> case_;
};
std::unique_ptr<BogieCase> BogieFrf::case_;

void ExpectModelIsTheExpectedOne(const BogieCase& c) {
  for (const NamedPosition& p : BogiePoints())
    EXPECT_LT(c.model.point_snap_distance.at(p.name), 1e-6) << p.name;
  EXPECT_EQ(c.model.system.fd_springs.size(), 12u);  // 4 springs x 3 directions
  EXPECT_EQ(c.modes.rigid_body_count, 0);            // held by the springs on fixed axleboxes
  EXPECT_GT(c.reduced->residual_count(), 0);
  ::testing::Test::RecordProperty("dofs", c.model.system.dof_count);
  ::testing::Test::RecordProperty("modes", static_cast<int>(c.modes.frequencies_hz.size()));
}

double Db(cd a, cd b) {
  return 20 * std::log10(std::abs(a) / std::abs(b));
}

// Largest |dB difference| of `rr` from the direct sweep over receptances and support forces,
// skipping the lines within skip_half_width of each local minimum of the direct |H|
// (anti-resonances, as in the solve-layer tests); with `limit` > 0 each value is also checked
// against it.
double MaxDbError(const BogieCase& c, const std::vector<FrfResult>& rr, double limit, int* checked,
                  int* total, std::string* where) {
  const int n = static_cast<int>(c.freqs.size());
  double worst = 0;
  auto check = [&](auto get, Eigen::Index rows, const char* what) {
    for (Eigen::Index o = 0; o < rows; ++o)
      for (Eigen::Index i = 0; i < 3; ++i) {
        std::vector<bool> skip(n, false);
        for (int k = 1; k + 1 < n; ++k) {
          const double a = std::abs(get(c.rd[k])(o, i));
          if (a < std::abs(get(c.rd[k - 1])(o, i)) && a < std::abs(get(c.rd[k + 1])(o, i)))
            for (int j = std::max(0, k - c.skip_half_width);
                 j <= std::min(n - 1, k + c.skip_half_width); ++j)
              skip[j] = true;
        }
        for (int k = 0; k < n; ++k) {
          ++*total;
          if (skip[k]) continue;
          ++*checked;
          const double e = std::abs(Db(get(rr[k])(o, i), get(c.rd[k])(o, i)));
          const std::string at = std::string(what) + " row " + std::to_string(o) + " load " +
                                 std::to_string(i) + " at " + std::to_string(c.freqs[k]) + " Hz";
          if (e > worst) *where = at;
          worst = std::max(worst, e);
          if (limit > 0) {
            EXPECT_LT(e, limit) << at;
          }
        }
      }
  };
  check([](const FrfResult& r) -> const Eigen::MatrixXcd& { return r.receptance; },
        static_cast<Eigen::Index>(c.request.output_dofs.size()), "receptance");
  check([](const FrfResult& r) -> const Eigen::MatrixXcd& { return r.support_force; },
        static_cast<Eigen::Index>(c.request.support_dofs.size()), "support force");
  return worst;
}

void ExpectReducedMatchesDirect(const BogieCase& c) {
  int checked = 0, total = 0, checked_min = 0, total_min = 0;
  // 0.5 dB: the acceptance limit for the reduced model.
  std::string where, where_min;
  const double worst = MaxDbError(c, c.rr, 0.5, &checked, &total, &where);
  EXPECT_GT(checked, total / 2);  // the comparison covers most of the band
  const double worst_min = MaxDbError(c, c.rr_min, 0, &checked_min, &total_min, &where_min);
  std::printf(
      "[bogie] %d DOF, %zu modes to %.0f Hz (first %.2f Hz), %d lines %.0f-%.0f Hz\n"
      "[bogie] residuals at loads+responses (%d): max |dB error| %.4g over %d/%d values (%s)\n"
      "[bogie] residuals at loads only (%d): max |dB error| %.4g (%s; reported, not checked)\n",
      c.model.system.dof_count, c.modes.frequencies_hz.size(), kModeFactor * kTopHz,
      c.modes.frequencies_hz.front(), static_cast<int>(c.freqs.size()), kLowHz, kTopHz,
      c.reduced->residual_count(), worst, checked, total, where.c_str(),
      c.reduced_min->residual_count(), worst_min, where_min.c_str());
}

void ExpectReciprocity(const BogieCase& c) {
  // (output row, load column) pairs that are each other's transpose: seat z <-> transom z,
  // side frame y <-> transom z, seat z <-> side frame y.
  const int pairs[3][4] = {{2, 0, 0, 2}, {1, 2, 2, 1}, {0, 1, 1, 0}};
  double worst = 0;
  for (const auto* sweep : {&c.rd, &c.rr})
    for (const FrfResult& r : *sweep)
      for (const auto& p : pairs) {
        const cd a = r.receptance(p[0], p[1]), b = r.receptance(p[2], p[3]);
        const double e = std::abs(a - b) / std::abs(a);
        worst = std::max(worst, e);
        // D(w) is complex symmetric and the reduced one is V^T D V: equal to rounding (1e-6
        // leaves ~6 digits for UMFPACK pivoting and the dense LU on ill-conditioned D near peaks).
        EXPECT_LT(e, 1e-6) << r.frequency_hz << " Hz pair " << p[0] << p[1];
      }
  std::printf("[bogie] max reciprocity error %.3g\n", worst);
}

// Expected sum of the support forces in direction d from equilibrium of the whole model: with
// T_d the rigid translation, T_d^T (K + i K_eta) = 0 and the transfer parts of the springs cancel,
// so  sum_c R_c = F_d + w^2 T_d^T M u - sum_springs (k11 - k12) u_seat,d.
cd ExpectedSupportSum(const BogieCase& c, const Eigen::VectorXcd& u, int d, double f, cd applied) {
  const StructuralSystem& s = c.model.system;
  const double w = 2 * kPi * f;
  const Eigen::VectorXcd mu = s.mass.cast<cd>() * u;
  cd sum = applied;
  for (int i = d; i < s.dof_count; i += 6) sum += w * w * mu[i];
  for (const FrequencyDependentSpring& sp : s.fd_springs) {
    if (sp.dof1 % 6 != d) continue;
    const TwoPortStiffness k = sp.law->At(f);
    sum -= (k.k11 - k.k12) * u[sp.dof1];  // dof2 is the fixed axlebox: u = 0 there
  }
  return sum;
}

void ExpectSupportForcesBalance(const BogieCase& c) {
  const StructuralSystem& s = c.model.system;
  FrfRequest req;
  req.input_dofs = {c.Dof("primary_seat_front_left", 2), c.Dof("side_frame_middle_left", 1)};
  for (int i = 0; i < s.dof_count; ++i) req.output_dofs.push_back(i);  // the whole field u
  req.support_dofs = c.request.support_dofs;
  double worst = 0, inertial = 0;
  for (const FrequencyResponseSolver* solver :
       {static_cast<const FrequencyResponseSolver*>(c.direct.get()),
        static_cast<const FrequencyResponseSolver*>(c.reduced.get())}) {
    const FrfResult r = solver->Solve(kStaticHz, req);
    for (int load = 0; load < 2; ++load) {
      const int load_dir = req.input_dofs[load] % 6;
      for (int d = 0; d < 3; ++d) {
        cd sum = 0;
        for (int k = 0; k < 4; ++k) sum += r.support_force(3 * k + d, load);
        const cd expected =
            ExpectedSupportSum(c, r.receptance.col(load), d, kStaticHz, d == load_dir ? 1.0 : 0.0);
        const double e = std::abs(sum - expected);  // relative to the 1 N load
        worst = std::max(worst, e);
        inertial = std::max(inertial, std::abs(expected - (d == load_dir ? 1.0 : 0.0)));
        // At 0.1 Hz the inertial and internal-mass terms are ~1e-4 of the load (bounce mode
        // ~10 Hz: (0.1/10)^2), so they are included exactly; what is left is rounding for the
        // direct solve and, for the reduced model, the basis error, small because the residual
        // vectors are the exact static responses to the loads and spring attachments (sigma = 0
        // on this constrained model). 1e-6 of the load is the brief's limit.
        EXPECT_LT(e, 1e-6) << "load " << load << " direction " << d;
      }
    }
  }
  EXPECT_LT(inertial, 1e-3);  // 0.1 Hz is the static limit: inertia is a small correction
  std::printf(
      "[bogie] static limit %.1f Hz: max |sum R - expected| %.3g N per N, inertial part %.3g\n",
      kStaticHz, worst, inertial);
}

TEST_F(BogieFrf, ModelIsTheExpectedOne) {
  ExpectModelIsTheExpectedOne(*case_);
}
TEST_F(BogieFrf, ReducedMatchesDirectAwayFromAntiResonances) {
  ExpectReducedMatchesDirect(*case_);
}
TEST_F(BogieFrf, ReciprocityDirectAndReduced) {
  ExpectReciprocity(*case_);
}
TEST_F(BogieFrf, SupportForcesBalanceTheLoadInTheStaticLimit) {
  ExpectSupportForcesBalance(*case_);
}

// The second-order residual vectors earn their place: against first-order (static) ones alone,
// same modes and attachment DOFs, the worst error falls by far more than a factor of 5
// (measured 0.41 -> 0.0068 dB), so a regression to static vectors only fails here.
TEST_F(BogieFrf, SecondOrderResidualsBeatStaticOnes) {
  const BogieCase& c = *case_;
  std::vector<int> residual_dofs = c.request.input_dofs;
  residual_dofs.insert(residual_dofs.end(), c.request.output_dofs.begin(),
                       c.request.output_dofs.end());
  ReductionOptions first{residual_dofs};
  first.residual_order = 1;
  const ReducedModel reduced1(c.model.system, c.modes, first);
  EXPECT_EQ(2 * reduced1.residual_count(), c.reduced->residual_count());
  const std::vector<FrfResult> rr1 = Sweep(reduced1, c.freqs, c.request);
  int checked = 0, total = 0;
  std::string where1, where2;
  const double e1 = MaxDbError(c, rr1, 0, &checked, &total, &where1);
  const double e2 = MaxDbError(c, c.rr, 0, &checked, &total, &where2);
  std::printf("[bogie] worst |dB error|: static residuals %.4g (%s), static + second order %.4g\n",
              e1, where1.c_str(), e2);
  EXPECT_LT(e2, 0.2 * e1);
}

// The shipped mesh itself (meshes/bogie_frame.obj, 84k DOF), as the issue asks: 25 lines
// (40.4 Hz apart), since each direct line is a complex LU of the full model. At that spacing
// the neighbours of a sampled minimum are 40 Hz from it, so only the minimum itself is skipped.
// One test (ctest runs each test in its own process, and the case costs a few minutes).
TEST(BogieFrfShippedMesh, ReducedDirectReciprocityAndStaticLimit) {
  const std::unique_ptr<BogieCase> c =
      BuildCase(std::string(NVH_SOURCE_DIR) + "/meshes/bogie_frame.obj", 25, 0);
  ExpectModelIsTheExpectedOne(*c);
  ExpectReducedMatchesDirect(*c);
  ExpectReciprocity(*c);
  ExpectSupportForcesBalance(*c);
}

}  // namespace solve_bogie_frf_test
}  // namespace nvh
