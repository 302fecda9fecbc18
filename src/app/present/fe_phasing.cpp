// Analysis `phasing` on a mesh in the report: results["phasing"][name] (the sweep, the picks and
// the ODS there), the excitation, natural-frequency and pick tables, the mean delta-L chart, the
// orbits and ODS shapes at the picks (present/fe_phasing_charts.h), and what it shares with the
// lumped sweep (present/phasing_common.h). Keys: docs/results.md.
#include <tuple>

#include "analysis/fe_phasing.h"
#include "app/analysis_output.h"
#include "app/analysis_rows.h"
#include "app/present/fe_phasing_charts.h"
#include "app/present/phasing_common.h"
#include "app/scenario_models.h"
#include "core/format.h"
#include "model/dof.h"

namespace nvh {
namespace {

ResultValue ExcitationJson(const std::vector<FeExcitationSettings>& excitation) {
  ResultValue ex = ResultValue::Array();
  for (const FeExcitationSettings& e : excitation) {
    ResultValue& x = ex.Push(ResultValue::Object());
    x["point"] = e.point;
    x["direction"] = kDofNames[e.direction];
    x["side"] = e.right ? "right" : "left";
  }
  return ex;
}

ResultValue PickedJson(const FePhasingResult& res) {
  const PhasingPick& pick = res.pick;
  ResultValue pk = ResultValue::Object();
  pk["band_hz"] = std::vector<double>{pick.lo_hz, pick.hi_hz};
  pk["largest_variation_frequency_hz"] = res.sweep.frequency_hz[pick.largest];
  pk["largest_variation_mean_delta_db"] = pick.mean_delta_db[pick.largest];
  pk["smallest_variation_frequency_hz"] = res.sweep.frequency_hz[pick.smallest];
  pk["smallest_variation_mean_delta_db"] = pick.mean_delta_db[pick.smallest];
  pk["largest_variation_step_db"] = pick.largest_step_db;
  pk["smallest_variation_step_db"] = pick.smallest_step_db;
  pk["largest_variation_resolved"] = pick.largest_step_db <= kPickStepLimitDb;
  pk["smallest_variation_resolved"] = pick.smallest_step_db <= kPickStepLimitDb;
  return pk;
}

// The response points' displacements at a pick, in-phase and out-of-phase.
ResultValue OdsJson(const std::vector<std::string>& names, const FePickedResponse& p) {
  ResultValue out = ResultValue::Object();
  out["frequency_hz"] = p.frequency_hz;
  for (const auto& [key, phase] : {std::pair{"in_phase", 0.0}, std::pair{"out_of_phase", 180.0}}) {
    ResultValue& c = out[key];
    for (size_t q = 0; q < names.size(); ++q) {
      std::vector<double> re, im;
      for (int k = 0; k < 3; ++k) {
        const std::complex<double> u =
            CombinedResponse(p.response, static_cast<Eigen::Index>(3 * q + k), phase);
        re.push_back(u.real());
        im.push_back(u.imag());
      }
      c[names[q]]["re_m"] = re;
      c[names[q]]["im_m"] = im;
    }
  }
  return out;
}

// results["phasing"][name] up to the picks; points, ods and measured runs follow.
void SweepJson(const FePhasingSettings& a, const FePhasingResult& res, ResultValue& r) {
  r["mesh"] = a.mesh;
  r["method"] = a.direct ? "direct" : "reduced";
  r["level_reference"] = res.sweep.level_label;
  r["level_direction"] = kDofNames[a.response_direction];
  r["amplitude_m"] = a.sweep.amplitude;
  r["excitation"] = ExcitationJson(a.excitation);
  if (res.reduced) r["basis_size"] = res.basis_size;
  if (!res.natural_frequencies_hz.empty()) {
    r["natural_frequencies_hz"] = res.natural_frequencies_hz;
    r["modal_loss_factors"] = res.modal_loss_factors;
  }
  r["phases_deg"] = res.sweep.phases_deg;
  r["frequency_hz"] = res.sweep.frequency_hz;
  r["grid"] = GridJson(res.sweep);
  r["grid"]["pick_refinement_lines"] = res.pick_refinement_lines;
  r["mean_delta_db"] = res.pick.mean_delta_db;
  r["picked"] = PickedJson(res);
}

// The warning for a pick whose neighbours differ from it by more than kPickStepLimitDb.
std::string PickWarning(const FePhasingSettings& a, const FePhasingResult& res) {
  std::string text;
  for (const auto& [which, i, step] :
       {std::tuple{"largest", res.pick.largest, res.pick.largest_step_db},
        std::tuple{"smallest", res.pick.smallest, res.pick.smallest_step_db}}) {
    if (step <= kPickStepLimitDb) continue;
    text += (text.empty() ? "" : "; ") + std::string("the ") + which + "-variation pick at " +
            Fmt(res.sweep.frequency_hz[i], "%.4g") + " Hz changes by " + Fmt(step, "%.1f") +
            " dB to an adjacent line";
  }
  if (text.empty()) return "";
  return "Phasing '" + a.name + "': under-resolved pick: " + text + " (limit " +
         Fmt(kPickStepLimitDb, "%g") +
         " dB, mean ΔL or any response level): the picked frequency and its ΔL depend on the "
         "lines; " +
         (a.sweep.grid == FrequencyGridKind::kAdaptive
              ? std::string("a smaller df_hz resolves it.")
              : std::string("grid = \"adaptive\" refines around the modes."));
}

// "step 1 Hz", or on the adaptive grid "step 1 Hz, refined around the modes: 739 lines".
std::string GridText(const PhaseSweepSettings& s, const PhaseSweepResult& sw) {
  std::string t = "step " + Fmt(s.df_hz, "%g") + " Hz";
  if (s.grid == FrequencyGridKind::kAdaptive)
    t += ", refined around the modes: " + std::to_string(sw.frequency_hz.size()) + " lines";
  return t;
}

// Tables: excitation, constrained natural frequencies, picks.
void Tables(const FePhasingSettings& a, const FePhasingResult& res, AnalysisOutput& out) {
  std::string ex_text;
  for (const FeExcitationSettings& e : a.excitation)
    ex_text += (ex_text.empty() ? "" : ", ") + e.point + " " + kDofNames[e.direction] + " (" +
               (e.right ? "right" : "left") + ")";
  const std::vector<double>& fr = res.natural_frequencies_hz;
  ReportTable t{"Phasing '" + a.name + "' on mesh " + a.mesh +
                    ": enforced displacement, left A, right A e^{iΔφ}",
                {"excitation", "A (m)", "method", "basis", "frequencies"},
                {}};
  t.rows.push_back({ex_text, Fmt(a.sweep.amplitude, "%g"),
                    a.direct ? "direct (UMFPACK)" : "reduced (Craig-Bampton)",
                    res.reduced ? std::to_string(fr.size()) + " modes + " +
                                      std::to_string(res.prescribed_dofs) + " constraint modes"
                                : "-",
                    Fmt(a.sweep.f_min_hz, "%g") + "-" + Fmt(a.sweep.f_max_hz, "%g") + " Hz, " +
                        GridText(a.sweep, res.sweep)});
  out.tables.push_back(t);
  if (!fr.empty()) {
    ReportTable nt{"Phasing '" + a.name +
                       "': natural frequencies of the subframe with the excitation DOFs held "
                       "(on its mounts), up to " +
                       Fmt(fr.back(), "%.0f") +
                       " Hz, modal strain-energy loss factors, and the frequency lines in each "
                       "half-power band f(1 ± η/2) of the sweep",
                   {"mode", "f (Hz)", "loss factor η", "half-power band (Hz)", "lines in it"},
                   {}};
    for (size_t j = 0; j < fr.size(); ++j) {
      const double eta = res.modal_loss_factors[j];
      const bool in_band =
          fr[j] >= res.sweep.frequency_hz.front() && fr[j] <= res.sweep.frequency_hz.back();
      nt.rows.push_back(
          {std::to_string(j + 1), Fmt(fr[j], "%.1f"), Fmt(eta, "%.4f"), Fmt(fr[j] * eta, "%.2f"),
           in_band ? std::to_string(LinesInHalfPowerBand(res.sweep.frequency_hz, {fr[j], eta}))
                   : "outside the sweep"});
    }
    out.tables.push_back(nt);
  }
  const PhasingPick& pick = res.pick;
  const std::vector<double>& f = res.sweep.frequency_hz;
  const auto step = [](double db) {
    return Fmt(db, "%.1f") + (db > kPickStepLimitDb ? " (under-resolved)" : "");
  };
  out.tables.push_back(
      {"Phasing '" + a.name +
           "': frequencies of largest and smallest phase variation (mean ΔL over the "
           "response points, searched in " +
           Fmt(pick.lo_hz, "%g") + "-" + Fmt(pick.hi_hz, "%g") +
           " Hz), and the largest change of the mean ΔL or of a level to an adjacent line (a pick "
           "is resolved up to " +
           Fmt(kPickStepLimitDb, "%g") + " dB)",
       {"pick", "f (Hz)", "mean ΔL (dB)", "step to a neighbour (dB)"},
       {{"largest variation", Fmt(f[pick.largest], "%.5g"),
         Fmt(pick.mean_delta_db[pick.largest], "%.1f"), step(pick.largest_step_db)},
        {"smallest variation", Fmt(f[pick.smallest], "%.5g"),
         Fmt(pick.mean_delta_db[pick.smallest], "%.1f"), step(pick.smallest_step_db)}}});
}

// The sweep's input: enforced motion of amplitude A at every excitation point.
PhasingInput Input(const FePhasingSettings& a) {
  bool rotation = false, translation = false;
  std::string left, right, directions;
  for (const FeExcitationSettings& e : a.excitation) {
    (e.direction >= 3 ? rotation : translation) = true;
    std::string& side = e.right ? right : left;
    side += (side.empty() ? "" : ", ") + e.point;
    if (directions.find(kDofNames[e.direction]) == std::string::npos)
      directions += (directions.empty() ? "" : "/") + std::string(kDofNames[e.direction]);
  }
  const std::string amp = rotation && !translation ? AmplitudeText(a.sweep.amplitude, "rad")
                                                   : AmplitudeText(a.sweep.amplitude, "m") +
                                                         (rotation ? " (rad on rotations)" : "");
  return {"A = " + amp + " each side",
          "for an enforced " + directions + " displacement of amplitude A = " + amp +
              " at every excitation point (left: " + left + "; right: " + right +
              ", phase-shifted); levels scale as 20 lg A"};
}

}  // namespace

FePhasingResult RunFePhasingStep(const FePhasingSettings& s, AnalysisContext& c) {
  c.progress.Stage("analysis phasing '" + s.name + "' on mesh " + s.mesh);
  const LoadedModel& lm = c.models.Loaded(s.mesh);
  return RunFePhasing(s, c.models.Fe(s.mesh, c.progress), lm.loaded.mesh, lm.points, c.progress,
                      c.models.modes().store());
}

void PresentFePhasing(const FePhasingSettings& s, const FePhasingResult& res, Presentation& p) {
  ResultValue& r = p.results["phasing"][s.name];
  SweepJson(s, res, r);
  Tables(s, res, p.out);
  PhasingPointOutputs(s.name, Input(s), s.sweep.cover_tolerance_db, res.sweep, r, p.out);
  ResolutionWarnings({PeakResolutionWarning(s.name, res.sweep), PickWarning(s, res)}, r, p.out);
  p.out.charts.push_back(FePhasingMeanDeltaChart(s, res));
  const Mesh& mesh = p.models.Loaded(s.mesh).loaded.mesh;
  ResultValue& ods = r["ods"];
  for (const FePickedResponse& pick : res.picked) {
    ods[pick.which + "_variation"] = OdsJson(res.response_points, pick);
    p.out.charts.push_back(FePhasingOrbitFigure(s, res, pick));
    for (size_t c = 0; c < 2; ++c) p.out.shapes.push_back(FePhasingOdsShape(s, mesh, pick, c));
  }
  if (res.measured) PhasingMeasuredOutputs(s.name, *res.measured, r, p.out);
}

}  // namespace nvh
