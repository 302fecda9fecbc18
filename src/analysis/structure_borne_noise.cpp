#include "analysis/structure_borne_noise.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <complex>
#include <map>
#include <memory>
#include <numbers>

#include "acoustics/bands.h"
#include "acoustics/levels.h"
#include "acoustics/weighting.h"
#include "analysis/mode_source.h"
#include "analysis/moving_roughness.h"
#include "core/constants.h"
#include "core/error.h"
#include "core/format.h"
#include "core/parallel.h"
#include "model/dof.h"
#include "model/model_builder.h"
#include "solve/frequency_response.h"
#include "solve/modes.h"
#include "solve/reduced_model.h"

namespace nvh {
namespace {

using cd = std::complex<double>;

// A stiffness law frozen at one frequency: the "constant stiffness" variant of a spring.
class FrozenStiffness final : public StiffnessLaw {
 public:
  FrozenStiffness(const StiffnessLaw& law, double frequency_hz) : k_(law.At(frequency_hz)) {}
  TwoPortStiffness At(double) const override { return k_; }

 private:
  TwoPortStiffness k_;
};

// Narrowband values per unit roughness amplitude squared, one vector per quantity, on the grid.
// Layout: contact force vertical/lateral per wheel (2 nw), responses (nr, acceleration), blocked
// forces (3 nc), pressure per connection (nc), total pressure (1).
struct Quantities {
  int force = 0, resp = 0, block = 0, press = 0, total = 0, count = 0;
  Quantities(int nw, int nr, int nc)
      : resp(2 * nw),
        block(resp + nr),
        press(block + 3 * nc),
        total(press + nc),
        count(total + 1) {}
};

struct Narrow {
  std::vector<std::vector<double>> v;  // quantity x frequency line
  void Resize(size_t quantities, size_t lines) {
    v.assign(quantities, std::vector<double>(lines, 0.0));
  }
};

// Everything the chain computes on the way, shared by its steps.
struct Chain {
  const StructureBorneNoiseSettings& s;
  const BuiltModel& model;
  const StructuralSystem& sys;
  int nw, nr, nc;
  Quantities q;
  std::vector<Band> bands;
  std::vector<double> f;
  FrfRequest req;
  std::vector<StiffnessLawPtr> frozen;  // the constant variant's laws
  RoughnessSpectrum roughness;
  ContactParameters cp;
  HertzContact hertz;
  std::vector<cd> contact_v, contact_l;
  TrackParameters tp;
  std::vector<ContactPoint> contact_points;
  std::vector<double> offsets;  // distances between contact points on one rail (0 first)
  std::vector<std::vector<cd>> rail_rv, rail_rl;
  std::vector<double> filter2, roughness_ms;
  std::vector<std::array<std::vector<cd>, 3>> vat;
  std::array<Narrow, 2> narrow;
  std::vector<int> ods_wheel;  // per line, the wheel whose roughness contributes most inside
  std::array<std::vector<std::vector<double>>, 2> bp;  // band mean squares per variant
  std::vector<double> aw_db;                           // A-weighting per band

  Chain(const StructureBorneNoiseSettings& settings, const BuiltModel& m)
      : s(settings),
        model(m),
        sys(m.system),
        nw(static_cast<int>(settings.wheels.size())),
        nr(static_cast<int>(settings.responses.size())),
        nc(static_cast<int>(settings.connections.size())),
        q(nw, nr, nc) {}
  size_t nf() const { return f.size(); }
};

// Bands and the narrowband grid covering them fully.
std::vector<Band> ChainBands(const StructureBorneNoiseSettings& s) {
  std::vector<Band> bands = BandsInRange(3, s.band_lo_hz, s.band_hi_hz);
  if (bands.empty()) throw InputError(s.where + ".bands_hz", "selects no one-third-octave band");
  return bands;
}

// The first narrowband line: the lowest band's lower edge rounded up to the resolution.
double FirstLine(const StructureBorneNoiseSettings& s, const std::vector<Band>& bands) {
  return std::ceil(bands.front().lower_hz / s.df_hz) * s.df_hz;
}

// The narrowband lines: from FirstLine to the top band's upper edge at the resolution.
std::vector<double> ChainLines(const StructureBorneNoiseSettings& s,
                               const std::vector<Band>& bands) {
  return FrequencyGrid(FirstLine(s, bands), bands.back().upper_hz - 1e-9, s.df_hz);
}

void BuildGrid(Chain& c) {
  c.bands = ChainBands(c.s);
  c.f = ChainLines(c.s, c.bands);
}

// DOFs: contact (vertical, lateral) per wheel, responses, connection supports (x, y, z).
void ChooseDofs(Chain& c) {
  for (const WheelSettings& w : c.s.wheels) {
    const int n = PointNode(c.model, w.point, c.s.where + ".wheel");
    c.req.input_dofs.push_back(DofIndex(n, 2));
    c.req.input_dofs.push_back(DofIndex(n, 1));
  }
  c.req.output_dofs = c.req.input_dofs;
  for (const ResponseSettings& r : c.s.responses)
    c.req.output_dofs.push_back(
        DofIndex(PointNode(c.model, r.at.point, c.s.where + ".response"), r.at.direction));
  std::vector<bool> fixed(c.sys.dof_count, false);
  for (int d : c.sys.fixed_dofs) fixed[d] = true;
  for (const ConnectionSettings& con : c.s.connections) {
    const int n = PointNode(c.model, con.point, con.where + ".point");
    for (int d = 0; d < 3; ++d) {
      if (!fixed[DofIndex(n, d)])
        throw InputError(con.where + ".point",
                         "connection point '" + con.point +
                             "' must be a fixed point of the mesh ([[mesh.fix]]): its support "
                             "forces are the blocked forces");
      c.req.support_dofs.push_back(DofIndex(n, d));
    }
  }
}

// Stiffness variants: the constant one freezes the chosen fd springs. Returns how many.
int FreezeSprings(Chain& c) {
  const std::vector<FrequencyDependentSpring>& springs = c.sys.fd_springs;
  const std::vector<std::string>& chosen_names = c.s.constant_springs;
  c.frozen.assign(springs.size(), nullptr);
  int frozen_count = 0;
  for (size_t i = 0; i < springs.size(); ++i) {
    const std::string& name = springs[i].name;
    const std::string element = name.substr(0, name.find('/'));
    const bool chosen = chosen_names.empty() || std::find(chosen_names.begin(), chosen_names.end(),
                                                          element) != chosen_names.end();
    if (!chosen) continue;
    c.frozen[i] =
        std::make_shared<FrozenStiffness>(*springs[i].law, c.s.constant_stiffness_frequency_hz);
    ++frozen_count;
  }
  for (const std::string& name : chosen_names) {
    const bool found =
        std::any_of(springs.begin(), springs.end(), [&](const FrequencyDependentSpring& fd) {
          return fd.name.substr(0, fd.name.find('/')) == name;
        });
    if (!found)
      throw InputError(
          c.s.where + ".constant_springs",
          "'" + name + "' is not a frequency-dependent spring of mesh '" + c.s.mesh + "'");
  }
  return frozen_count;
}

// The combined roughness spectrum and how the report names it.
std::string ChooseRoughness(Chain& c) {
  const RoughnessSettings& r = c.s.roughness;
  switch (r.source) {
    case RoughnessSource::kIso3095:
      c.roughness = Iso3095Limit();
      return "ISO 3095:2013 limit curve";
    case RoughnessSource::kCombined:
      c.roughness = r.combined;
      return r.label;
    case RoughnessSource::kWheelAndRail:
      c.roughness = CombineIncoherent(r.wheel, r.rail);
      return r.label;
  }
  NVH_CHECK(false, "every roughness source is handled");
  return "";
}

void ContactReceptances(Chain& c) {
  c.cp = ToContactParameters(c.s.contact, c.s.speed);
  c.hertz = SolveHertz(c.cp);
  c.contact_v.resize(c.nf());
  c.contact_l.resize(c.nf());
  for (size_t k = 0; k < c.nf(); ++k) {
    const ContactReceptance r = ContactReceptanceAt(c.hertz, c.cp, kTwoPi * c.f[k]);
    c.contact_v[k] = r.vertical;
    c.contact_l[k] = r.lateral;
  }
}

// Rail receptances (one rail model per direction) at the contact points and between contact
// points on the same rail (the two rails are not coupled, as in the paper).
void RailReceptances(Chain& c, ProgressSink& progress) {
  c.tp = ToTrackParameters(c.s.track);
  ValidateTrack(c.tp);
  for (const WheelSettings& w : c.s.wheels) {
    const Vec3 p = c.sys.node_positions.empty()
                       ? Vec3{}
                       : c.sys.node_positions[PointNode(c.model, w.point, c.s.where)];
    c.contact_points.push_back({p.y >= 0 ? 0 : 1, p.x});
  }
  const std::vector<ContactPoint>& cps = c.contact_points;
  c.offsets = {0.0};
  for (size_t i = 0; i < cps.size(); ++i)
    for (size_t j = i + 1; j < cps.size(); ++j)
      if (cps[i].rail == cps[j].rail) {
        const double d = std::abs(cps[i].position - cps[j].position);
        if (std::none_of(c.offsets.begin(), c.offsets.end(),
                         [&](double o) { return std::abs(o - d) < 1e-6; }))
          c.offsets.push_back(d);
      }
  progress.Stage("structure_borne_noise '" + c.s.name + "': rail receptance at " +
                 std::to_string(c.nf()) + " frequencies");
  const LoadPosition load_at =
      c.s.track.above_sleeper ? LoadPosition::kAboveSleeper : LoadPosition::kMidSpan;
  const DiscreteTrack rail_v(c.tp, RailDirection::kVertical, c.f.back(), load_at);
  const DiscreteTrack rail_l(c.tp, RailDirection::kLateral, c.f.back(), load_at);
  c.rail_rv.resize(c.nf());
  c.rail_rl.resize(c.nf());
  for (size_t k = 0; k < c.nf(); ++k) {
    c.rail_rv[k] = rail_v.Receptances(c.f[k], c.offsets);
    c.rail_rl[k] = rail_l.Receptances(c.f[k], c.offsets);
  }
}

Eigen::MatrixXcd RailMatrix(const Chain& c, size_t k) {
  auto pick = [&](const std::vector<cd>& values) {
    return [&values, &offsets = c.offsets](double d) {
      for (size_t i = 0; i < offsets.size(); ++i)
        if (std::abs(offsets[i] - d) < 1e-6) return values[i];
      return cd(0);
    };
  };
  return RailReceptanceMatrix(c.contact_points, pick(c.rail_rv[k]), pick(c.rail_rl[k]), true);
}

void RoughnessInBands(Chain& c) {
  c.filter2.resize(c.nf());
  for (size_t k = 0; k < c.nf(); ++k)
    c.filter2[k] = ContactFilter(kTwoPi * c.f[k] / c.s.speed, c.hertz.semi_axis_longitudinal);
  c.roughness_ms.resize(c.bands.size());
  for (size_t b = 0; b < c.bands.size(); ++b)
    c.roughness_ms[b] =
        RoughnessMeanSquareInBand(c.roughness, c.s.speed, c.bands[b].lower_hz, c.bands[b].upper_hz);
}

// Linear interpolation of complex values onto the grid (within the file's range, else InputError).
std::array<std::vector<cd>, 3> Resample(const TransferFunctionTable& t,
                                        const std::vector<double>& grid) {
  const std::vector<double>& tf = t.frequency_hz;
  if (grid.front() < tf.front() - 1e-9 || grid.back() > tf.back() + 1e-9) {
    throw InputError(t.file, "covers " + Fmt(tf.front(), "%g") + "-" + Fmt(tf.back(), "%g") +
                                 " Hz; the analysis needs " + Fmt(grid.front(), "%g") + "-" +
                                 Fmt(grid.back(), "%g") + " Hz");
  }
  std::array<std::vector<cd>, 3> out;
  size_t j = 0;
  for (double f : grid) {
    while (j + 2 < tf.size() && tf[j + 1] < f) ++j;
    const double s = std::clamp((f - tf[j]) / (tf[j + 1] - tf[j]), 0.0, 1.0);
    for (int d = 0; d < 3; ++d)
      out[d].push_back((1 - s) * t.pressure_per_force[d][j] + s * t.pressure_per_force[d][j + 1]);
  }
  return out;
}

// The contact forces per unit roughness at line k (2 nw x nw) from the wheel receptances `aw`.
Eigen::MatrixXcd ContactForcesAt(const Chain& c, size_t k, const Eigen::MatrixXcd& aw) {
  const std::vector<cd> cv(c.nw, c.contact_v[k]), cl(c.nw, c.contact_l[k]);
  return ContactForcesPerUnitRoughness(aw, RailMatrix(c, k), ContactReceptanceMatrix(cv, cl));
}

// One narrowband line of one variant: its quantities summed over the excited wheels.
void SolveLine(Chain& c, const ReducedModel& reduced, int v, size_t k,
               const std::vector<StiffnessLawPtr>& laws, ChainReceptances& rec,
               std::vector<double>& press_by_wheel) {
  const Eigen::Index n2 = 2 * c.nw;
  const FrfResult r = reduced.Solve(c.f[k], c.req, laws);
  const Eigen::MatrixXcd aw = r.receptance.topRows(n2);
  if (v == 0) {
    rec.wheel_vertical[k] = aw(0, 0);
    rec.wheel_lateral[k] = aw(1, 1);
    rec.wheel_vertical_lateral[k] = aw(0, 1);
    rec.wheel_to_next_wheel[k] = c.nw > 1 ? aw(0, 2) : cd(0);
  }
  const Eigen::MatrixXcd forces = ContactForcesAt(c, k, aw);  // 2nw x nw
  const double w2 = std::pow(kTwoPi * c.f[k], 2);
  const Eigen::MatrixXcd resp = -w2 * (r.receptance.bottomRows(c.nr) * forces);  // m/s^2 per m
  const Eigen::MatrixXcd block = r.support_force * forces;                       // N per m
  const Quantities& q = c.q;
  Narrow& n = c.narrow[v];
  for (int j = 0; j < c.nw; ++j) {
    for (int i = 0; i < n2; ++i) n.v[q.force + i][k] += std::norm(forces(i, j));
    for (int i = 0; i < c.nr; ++i) n.v[q.resp + i][k] += std::norm(resp(i, j));
    for (int i = 0; i < 3 * c.nc; ++i) n.v[q.block + i][k] += std::norm(block(i, j));
    double p2 = 0;
    for (int con = 0; con < c.nc; ++con) {
      cd p = 0;
      for (int d = 0; d < 3; ++d) p += c.vat[con][d][k] * block(3 * con + d, j);
      n.v[q.press + con][k] += std::norm(p);
      p2 += std::norm(p);
    }
    n.v[q.total][k] += p2;
    if (v == 0) press_by_wheel[j] = p2;
  }
}

// Narrowband quantities per unit roughness (squared amplitude, summed over excited wheels) for
// both variants, and the receptances the report draws.
ChainReceptances SolveNarrowband(Chain& c, const ReducedModel& reduced) {
  const size_t nf = c.nf();
  for (auto& n : c.narrow) n.Resize(c.q.count, nf);
  ChainReceptances rec;
  for (auto* v : {&rec.wheel_vertical, &rec.wheel_lateral, &rec.wheel_vertical_lateral,
                  &rec.wheel_to_next_wheel})
    v->resize(nf);
  c.ods_wheel.assign(nf, 0);
  std::vector<std::vector<double>> press_by_wheel(nf, std::vector<double>(c.nw, 0.0));
  for (int v = 0; v < 2; ++v) {
    const std::vector<StiffnessLawPtr> laws = v == 0 ? std::vector<StiffnessLawPtr>{} : c.frozen;
    // Lines are independent and write only their own slots: split over the cores.
    ParallelFor(nf, SweepThreads(),
                [&](size_t k) { SolveLine(c, reduced, v, k, laws, rec, press_by_wheel[k]); });
  }
  for (size_t k = 0; k < nf; ++k)
    c.ods_wheel[k] =
        static_cast<int>(std::max_element(press_by_wheel[k].begin(), press_by_wheel[k].end()) -
                         press_by_wheel[k].begin());
  for (size_t k = 0; k < nf; ++k) {
    rec.rail_vertical.push_back(c.rail_rv[k][0]);
    rec.rail_lateral.push_back(c.rail_rl[k][0]);
  }
  rec.contact_vertical = c.contact_v;
  rec.contact_lateral = c.contact_l;
  return rec;
}

// Band mean-square values: mean over the lines of each band of narrow x |contact filter|^2, times
// the band's roughness mean square (m^2). The mean weights each line by its bin width
// (NarrowbandBinWidths), so it stays the band average on a non-uniform grid; on the chain's uniform
// grid every weight is df and it is the plain mean over the band's lines.
std::vector<std::vector<double>> BandPowers(const Narrow& n, const std::vector<Band>& bands,
                                            const std::vector<double>& f,
                                            const std::vector<double>& filter2,
                                            const std::vector<double>& roughness_ms) {
  std::vector<std::vector<double>> out(n.v.size(), std::vector<double>(bands.size(), 0.0));
  const std::vector<double> width = NarrowbandBinWidths(f);
  for (size_t b = 0; b < bands.size(); ++b) {
    double weight = 0;
    std::vector<double> sum(n.v.size(), 0.0);
    for (size_t k = 0; k < f.size(); ++k) {
      if (f[k] < bands[b].lower_hz || f[k] >= bands[b].upper_hz) continue;
      weight += width[k];
      for (size_t q = 0; q < n.v.size(); ++q) sum[q] += n.v[q][k] * filter2[k] * width[k];
    }
    NVH_CHECK(weight > 0, "the frequency grid covers every band");
    for (size_t q = 0; q < n.v.size(); ++q) out[q][b] = sum[q] / weight * roughness_ms[b];
  }
  return out;
}

std::vector<double> ToDb(const std::vector<double>& power, double ref) {
  std::vector<double> out;
  for (double p : power) out.push_back(PowerToDb(p, ref));
  return out;
}

std::vector<double> AWeighted(const Chain& c, const std::vector<double>& p) {
  std::vector<double> o(p.size());
  for (size_t b = 0; b < p.size(); ++b) o[b] = p[b] * std::pow(10.0, c.aw_db[b] / 10);
  return o;
}

double OverallDb(const std::vector<double>& band_power, const std::vector<Band>& bands, double lo,
                 double hi, double ref) {
  double sum = 0;
  for (size_t b = 0; b < bands.size(); ++b)
    if (bands[b].nominal_hz >= lo - 1e-9 && bands[b].nominal_hz <= hi + 1e-9) sum += band_power[b];
  return PowerToDb(sum, ref);
}

// The band levels of variant v.
VariantLevels Levels(const Chain& c, int v) {
  const std::vector<std::vector<double>>& bp = c.bp[v];
  const Quantities& q = c.q;
  VariantLevels l;
  for (int w = 0; w < c.nw; ++w)
    l.contact_force.push_back(
        {ToDb(bp[q.force + 2 * w], kForceRef), ToDb(bp[q.force + 2 * w + 1], kForceRef)});
  for (int i = 0; i < c.nr; ++i) l.acceleration_db.push_back(ToDb(bp[q.resp + i], kAccelRef));
  for (int con = 0; con < c.nc; ++con) {
    std::array<std::vector<double>, 3> xyz;
    for (int d = 0; d < 3; ++d) xyz[d] = ToDb(bp[q.block + 3 * con + d], kForceRef);
    l.blocked_force_db.push_back(std::move(xyz));
  }
  l.interior_spl_dba = ToDb(AWeighted(c, bp[q.total]), kSplRef);
  std::map<std::string, std::vector<double>> paths;
  for (int con = 0; con < c.nc; ++con) {
    auto& acc_p = paths[c.s.connections[con].path];
    acc_p.resize(c.bands.size(), 0.0);
    for (size_t b = 0; b < c.bands.size(); ++b) acc_p[b] += bp[q.press + con][b];
    l.connection_spl_dba.push_back(ToDb(AWeighted(c, bp[q.press + con]), kSplRef));
  }
  l.overall_dba =
      OverallDb(AWeighted(c, bp[q.total]), c.bands, c.s.overall_lo_hz, c.s.overall_hi_hz, kSplRef);
  for (const auto& [path, p] : paths) {
    l.paths.push_back(
        {path, ToDb(AWeighted(c, p), kSplRef),
         OverallDb(AWeighted(c, p), c.bands, c.s.overall_lo_hz, c.s.overall_hi_hz, kSplRef)});
  }
  return l;
}

// Roughness per band before and after the contact filter (dB re 1 um).
void RoughnessLevels(const Chain& c, StructureBorneNoiseResult& r) {
  r.roughness_db = ToDb(c.roughness_ms, kDisplacementRef);
  for (size_t b = 0; b < c.bands.size(); ++b) {
    double sum = 0;
    int cnt = 0;
    for (size_t k = 0; k < c.nf(); ++k)
      if (c.f[k] >= c.bands[b].lower_hz && c.f[k] < c.bands[b].upper_hz) sum += c.filter2[k], ++cnt;
    r.filtered_roughness_db.push_back(
        PowerToDb(c.roughness_ms[b] * sum / std::max(cnt, 1), kDisplacementRef));
  }
}

// The ODS at band b (rank o): the line with the largest interior contribution, the roughness at
// the wheel contributing most there, as loads on the dynamic-stiffness model.
OdsShape OdsAt(const Chain& c, const ReducedModel& reduced, size_t b,
               const std::vector<double>& aw_total) {
  const Band& band = c.bands[b];
  size_t best = 0;
  double best_p = -1;
  for (size_t k = 0; k < c.nf(); ++k)
    if (c.f[k] >= band.lower_hz && c.f[k] < band.upper_hz &&
        c.narrow[0].v[c.q.total][k] * c.filter2[k] > best_p)
      best = k, best_p = c.narrow[0].v[c.q.total][k] * c.filter2[k];
  const int j = c.ods_wheel[best];
  // Contact forces for the roughness at wheel j (rms band roughness), as loads.
  const FrfResult r = reduced.Solve(c.f[best], c.req);
  const Eigen::MatrixXcd forces = ContactForcesAt(c, best, r.receptance.topRows(2 * c.nw));
  const double r_rms = std::sqrt(c.roughness_ms[b] * c.filter2[best]);
  Eigen::MatrixXcd load = Eigen::MatrixXcd::Zero(c.sys.dof_count, 1);
  for (int i = 0; i < 2 * c.nw; ++i) load(c.req.input_dofs[i], 0) = forces(i, j) * r_rms;
  const Eigen::MatrixXcd u = reduced.Displacements(c.f[best], load);
  OdsShape s;
  s.band_hz = band.nominal_hz;
  s.frequency_hz = c.f[best];
  s.excited_wheel = j;
  s.interior_spl_dba = PowerToDb(aw_total[b], kSplRef);
  const int nodes = c.sys.dof_count / kDofsPerNode;
  s.displacement.resize(3 * static_cast<size_t>(nodes));
  for (int i = 0; i < nodes; ++i)
    for (int d = 0; d < 3; ++d) s.displacement[3 * i + d] = u(DofIndex(i, d), 0);
  return s;
}

// ODS at the bands contributing most to the interior level (dynamic stiffness).
std::vector<OdsShape> OdsShapes(const Chain& c, const ReducedModel& reduced) {
  std::vector<size_t> order(c.bands.size());
  for (size_t b = 0; b < c.bands.size(); ++b) order[b] = b;
  const std::vector<double> aw_total = AWeighted(c, c.bp[0][c.q.total]);
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t x, size_t y) { return aw_total[x] > aw_total[y]; });
  std::vector<OdsShape> out;
  for (int o = 0; o < std::min<int>(c.s.ods_count, static_cast<int>(c.bands.size())); ++o)
    out.push_back(OdsAt(c, reduced, order[o], aw_total));
  return out;
}

// The excitation: roughness, contact, rail, and the report's facts about them.
void Excitation(Chain& c, StructureBorneNoiseResult& r, ProgressSink& progress) {
  r.roughness_source = ChooseRoughness(c);
  r.roughness_min_wavelength_m = c.roughness.MinWavelength();
  r.roughness_max_wavelength_m = c.roughness.MaxWavelength();
  r.roughness_covers_bands = !(c.s.speed / c.f.front() > c.roughness.MaxWavelength() ||
                               c.s.speed / c.f.back() < c.roughness.MinWavelength());
  ContactReceptances(c);
  RailReceptances(c, progress);
  RoughnessInBands(c);
  r.hertz = c.hertz;
  r.lateral_creep_damping = LateralCreepDamping(c.hertz, c.cp);
  r.pinned_pinned_vertical_hz = PinnedPinnedFrequency(c.tp, RailDirection::kVertical);
  r.pinned_pinned_lateral_hz = PinnedPinnedFrequency(c.tp, RailDirection::kLateral);
}

}  // namespace

TrackParameters ToTrackParameters(const TrackSettings& t) {
  TrackParameters tp;
  tp.youngs_modulus = t.rail_youngs_modulus;
  tp.shear_modulus = t.rail_shear_modulus;
  tp.density = t.rail_density;
  tp.area = t.rail_area;
  tp.rail_loss_factor = t.rail_loss_factor;
  tp.vertical = {t.rail_i_vertical, t.rail_shear_coefficient_vertical, t.pad_stiffness_vertical,
                 t.pad_loss_factor, t.ballast_stiffness_vertical,      t.ballast_loss_factor};
  tp.lateral = {t.rail_i_lateral,  t.rail_shear_coefficient_lateral, t.pad_stiffness_lateral,
                t.pad_loss_factor, t.ballast_stiffness_lateral,      t.ballast_loss_factor};
  tp.sleeper_mass = t.sleeper_mass;
  tp.sleeper_spacing = t.sleeper_spacing;
  if (t.bays > 0) tp.bays = t.bays;
  return tp;
}

ContactParameters ToContactParameters(const ContactSettings& c, double speed) {
  ContactParameters cp;
  cp.wheel_load = c.wheel_load;
  cp.wheel_radius = c.wheel_radius;
  cp.rail_head_radius = c.rail_head_radius;
  if (c.wheel_transverse_radius > 0) cp.wheel_transverse_radius = c.wheel_transverse_radius;
  cp.youngs_modulus = c.youngs_modulus;
  cp.poisson_ratio = c.poisson_ratio;
  cp.speed = speed;
  return cp;
}

ModalOptions StructureBorneNoiseModalOptions(const StructureBorneNoiseSettings& s) {
  const std::vector<Band> bands = ChainBands(s);
  ModalOptions mo;
  const std::vector<double> f = ChainLines(s, bands);
  mo.max_frequency_hz = s.max_mode_frequency_hz > 0 ? s.max_mode_frequency_hz : 1.5 * f.back();
  mo.reference_frequency_hz = f.front();
  return mo;
}

StructureBorneNoiseResult RunStructureBorneNoise(const StructureBorneNoiseSettings& s,
                                                 const BuiltModel& model, ModeSource& source,
                                                 ProgressSink& progress) {
  Chain c(s, model);
  StructureBorneNoiseResult r;
  BuildGrid(c);
  ChooseDofs(c);
  r.constant_equals_dynamic = FreezeSprings(c) == 0;
  Excitation(c, r, progress);

  // One modal reduction for all wheels and both variants.
  const ModalOptions mo = StructureBorneNoiseModalOptions(s);
  progress.Stage("structure_borne_noise '" + s.name + "': modes to " +
                 Fmt(mo.max_frequency_hz, "%g") + " Hz");
  const std::shared_ptr<const ModalResult> shared = source.Modes(c.sys, mo);
  const ModalResult& modes = *shared;
  ReductionOptions ro;
  ro.load_dofs = c.req.output_dofs;
  const ReducedModel reduced(c.sys, modes, ro, source.store());
  progress.Stage("structure_borne_noise '" + s.name +
                 "': " + std::to_string(modes.frequencies_hz.size()) + " modes + " +
                 std::to_string(reduced.residual_count()) + " residual vectors; " +
                 std::to_string(c.nf()) + " frequencies x 2 variants");
  r.modes = static_cast<int>(modes.frequencies_hz.size());
  r.basis_size = reduced.basis_size();
  r.residual_count = reduced.residual_count();
  r.max_mode_frequency_hz = mo.max_frequency_hz;

  for (const ConnectionSettings& con : s.connections) {
    r.transfer_functions_synthetic = r.transfer_functions_synthetic || con.transfer.synthetic;
    c.vat.push_back(Resample(con.transfer, c.f));
  }
  r.receptances = SolveNarrowband(c, reduced);
  for (int v = 0; v < 2; ++v)
    c.bp[v] = BandPowers(c.narrow[v], c.bands, c.f, c.filter2, c.roughness_ms);
  for (const Band& b : c.bands) c.aw_db.push_back(WeightingDb(Weighting::kA, b.midband_hz));
  for (int v = 0; v < 2; ++v) r.variants[v] = Levels(c, v);
  RoughnessLevels(c, r);
  r.ods = OdsShapes(c, reduced);
  r.frequency_hz = c.f;
  r.bands = c.bands;
  return r;
}

}  // namespace nvh
