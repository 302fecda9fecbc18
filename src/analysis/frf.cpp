#include "analysis/frf.h"

#include <cmath>
#include <numbers>
#include <utility>

#include "acoustics/levels.h"
#include "analysis/mode_source.h"
#include "model/dof.h"
#include "model/model_builder.h"
#include "solve/direct_response.h"
#include "solve/frequency_response.h"
#include "solve/modes.h"
#include "solve/reduced_model.h"

namespace nvh {
namespace {

struct SupportDof {
  std::string label;
  int dof = 0;
};

// Support DOFs: the DOFs of the [[mesh.fix]] points (unreferenced nodes are fixed too but carry
// nothing).
std::vector<SupportDof> SupportDofs(const BuiltModel& model, const std::vector<FixSpec>& fixes) {
  std::vector<SupportDof> out;
  for (const FixSpec& f : fixes) {
    const int node = model.point_node.at(f.point);
    for (int d = 0; d < kDofsPerNode; ++d)
      if (f.dofs[static_cast<size_t>(d)])
        out.push_back({f.point + ":" + kDofNames[static_cast<size_t>(d)], DofIndex(node, d)});
  }
  return out;
}

// Unit forces at the inputs, receptances at the outputs (InputError for an unknown point).
FrfRequest Request(const FrfSettings& a, const BuiltModel& model) {
  FrfRequest req;
  for (const auto& p : a.inputs)
    req.input_dofs.push_back(DofIndex(PointNode(model, p.point, a.where + ".input"), p.direction));
  for (const auto& p : a.outputs)
    req.output_dofs.push_back(
        DofIndex(PointNode(model, p.point, a.where + ".output"), p.direction));
  return req;
}

// The sweep by the reduced model: the modes of FrfModalOptions and residual vectors at the
// inputs and outputs.
std::vector<FrfResult> ReducedSweep(const FrfSettings& a, const BuiltModel& model,
                                    const std::vector<double>& f, const FrfRequest& req, int& basis,
                                    ModeSource& source, ProgressSink& progress) {
  const std::shared_ptr<const ModalResult> shared = source.Modes(model.system, *FrfModalOptions(a));
  const ModalResult& modes = *shared;
  ReductionOptions ro;
  // Residual vectors at the outputs too: with modes to 1.5 x the top frequency, the truncated
  // modes still matter at response points far from the loads (bogie test: 1.58 dB -> 0.41 dB).
  ro.load_dofs = req.input_dofs;
  ro.load_dofs.insert(ro.load_dofs.end(), req.output_dofs.begin(), req.output_dofs.end());
  const ReducedModel reduced(model.system, modes, ro, source.store());
  basis = reduced.basis_size();
  progress.Stage("frf '" + a.name + "': " + std::to_string(modes.frequencies_hz.size()) +
                 " modes + " + std::to_string(reduced.residual_count()) + " residual vectors, " +
                 std::to_string(f.size()) + " frequencies");
  return Sweep(reduced, f, req);
}

double Db(std::complex<double> x, double ref) {
  return AmplitudeToDb(std::abs(x), ref);
}

FrfOutputCurve OutputCurve(const std::vector<FrfResult>& sweep, const std::vector<double>& f, int o,
                           int i) {
  FrfOutputCurve c;
  for (size_t k = 0; k < f.size(); ++k) {
    const double w2 = std::pow(2 * std::numbers::pi * f[k], 2);
    const std::complex<double> h = sweep[k].receptance(o, i);
    c.receptance.push_back(h);
    c.accelerance_db.push_back(Db(w2 * h, 1.0));
  }
  size_t peak = 0;
  for (size_t k = 0; k < f.size(); ++k)
    if (c.accelerance_db[k] > c.accelerance_db[peak]) peak = k;
  c.peak_accelerance_db = c.accelerance_db[peak];
  c.peak_frequency_hz = f[peak];
  return c;
}

FrfSupportCurve SupportCurve(const std::vector<FrfResult>& sweep, int s, int i) {
  FrfSupportCurve c;
  for (const FrfResult& fr : sweep) {
    const std::complex<double> rf = fr.support_force(s, i);
    c.force.push_back(rf);
    c.force_db.push_back(Db(rf, kForceRef));
  }
  return c;
}

}  // namespace

std::optional<ModalOptions> FrfModalOptions(const FrfSettings& a) {
  if (a.direct) return std::nullopt;
  ModalOptions mo;
  mo.max_frequency_hz = a.max_mode_frequency_hz > 0 ? a.max_mode_frequency_hz : 1.5 * a.f_hi_hz;
  mo.reference_frequency_hz = a.f_lo_hz;
  return mo;
}

FrfAnalysisResult RunFrf(const FrfSettings& a, const BuiltModel& model,
                         const std::vector<FixSpec>& fixes, ModeSource& modes,
                         ProgressSink& progress) {
  FrfRequest req = Request(a, model);
  const std::vector<SupportDof> supports = SupportDofs(model, fixes);
  for (const SupportDof& s : supports) req.support_dofs.push_back(s.dof);
  FrfAnalysisResult r;
  r.direct = a.direct;
  r.frequency_hz = FrequencyGrid(a.f_lo_hz, a.f_hi_hz, a.df_hz);
  const std::vector<double>& f = r.frequency_hz;

  std::vector<FrfResult> sweep;
  if (a.direct) {
    progress.Stage("frf '" + a.name + "': direct solve at " + std::to_string(f.size()) +
                   " frequencies");
    sweep = Sweep(DirectResponse(model.system), f, req);
  } else {
    sweep = ReducedSweep(a, model, f, req, r.basis_size, modes, progress);
  }

  for (size_t i = 0; i < a.inputs.size(); ++i) {
    FrfInputResponse in;
    in.input = a.inputs[i].Label();
    for (size_t o = 0; o < a.outputs.size(); ++o) {
      in.outputs.push_back(OutputCurve(sweep, f, static_cast<int>(o), static_cast<int>(i)));
      in.outputs.back().output = a.outputs[o].Label();
    }
    for (size_t s = 0; s < supports.size(); ++s) {
      in.supports.push_back(SupportCurve(sweep, static_cast<int>(s), static_cast<int>(i)));
      in.supports.back().support = supports[s].label;
    }
    r.inputs.push_back(std::move(in));
  }
  return r;
}

}  // namespace nvh
