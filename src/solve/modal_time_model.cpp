// Modal-plus-attachment time-domain model (solve/modal_time_model.h). The basis is the one of the
// frequency-domain ReducedModel (BuildReducedBasis), with the attachment block diagonalised.
#include "solve/modal_time_model.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <string>

#include "core/constants.h"
#include "core/error.h"
#include "core/format.h"
#include "solve/dof_partition.h"
#include "solve/reduced_internal.h"

namespace nvh {
namespace {

// f(t) times a fixed factor: a physical force history seen by one reduced coordinate.
class ScaledHistory final : public TimeFunction {
 public:
  ScaledHistory(TimeFunctionPtr f, double scale) : f_(std::move(f)), scale_(scale) {}
  TimeValue At(double t) const override {
    const TimeValue v = f_->At(t);
    return {scale_ * v.value, scale_ * v.rate, scale_ * v.acceleration};
  }

 private:
  TimeFunctionPtr f_;
  double scale_;
};

// A DOF that must move with the structure: in range, and neither fixed nor tied to fixed DOFs
// only (a slave of fixed masters).
void CheckMovingDof(const StructuralSystem& s, const DofPartition& dofs, int dof,
                    const std::string& where) {
  if (dof < 0 || dof >= s.dof_count) {
    throw InputError(where, "DOF " + std::to_string(dof) + " is not a DOF of the system (0.." +
                                std::to_string(s.dof_count - 1) + ")");
  }
  if (dofs.FreeRow(dof).empty()) {
    throw InputError(where, DescribeDof(s, dof) +
                                " is fixed (or tied to fixed DOFs only): a connection end or a "
                                "load needs a DOF that moves; connect to ground with dof_b < 0");
  }
}

void CheckRatio(double zeta, const std::string& where) {
  if (!(zeta >= 0.0) || !std::isfinite(zeta))
    throw InputError(where, "damping ratio must be finite and >= 0, got " + Fmt(zeta));
}

void Validate(const StructuralSystem& s, const DofPartition& dofs, const ModalResult& modes,
              const ModalTimeInput& in, const std::string& w) {
  if (!s.fd_springs.empty()) {
    throw InputError(w + ": spring '" + s.fd_springs.front().name + "'",
                     "frequency-dependent springs have no time-domain form; model them as "
                     "connections with time-domain force elements");
  }
  const Eigen::Index nm = modes.shapes.cols();
  if ((nm > 0 && modes.shapes.rows() != s.dof_count) ||
      static_cast<Eigen::Index>(modes.eigenvalues.size()) != nm) {
    throw InputError(w, "modes of another system (" + std::to_string(modes.shapes.rows()) +
                            " rows, expected " + std::to_string(s.dof_count) + ")");
  }
  for (const PhysicalConnection& c : in.connections) {
    const std::string at = w + ": connection '" + c.name + "'";
    if (!c.prototype) throw InputError(at, "no force element");
    CheckMovingDof(s, dofs, c.dof_a, at + " end a");
    if (c.dof_b >= 0) CheckMovingDof(s, dofs, c.dof_b, at + " end b");
    if (c.dof_b == c.dof_a) throw InputError(at, "both ends on " + DescribeDof(s, c.dof_a));
  }
  for (size_t i = 0; i < in.forces.size(); ++i) {
    const std::string at = w + ": force " + std::to_string(i + 1);
    if (!in.forces[i].history) throw InputError(at, "no history");
    CheckMovingDof(s, dofs, in.forces[i].dof, at);
  }
  for (int d : in.output_dofs) {
    if (d < 0 || d >= s.dof_count)
      throw InputError(w + ": output", "DOF " + std::to_string(d) + " is not a DOF of the system");
  }
  const ModalTimeDamping& dm = in.damping;
  if (!dm.modal_ratio.empty() && dm.modal_ratio.size() != 1 &&
      static_cast<Eigen::Index>(dm.modal_ratio.size()) != nm) {
    throw InputError(w + ": modal damping", "one ratio per kept mode (" + std::to_string(nm) +
                                                ") or a single ratio for all");
  }
  for (double z : dm.modal_ratio) CheckRatio(z, w + ": modal damping");
  CheckRatio(dm.attachment_ratio, w + ": attachment damping");
  if (in.residual_order != 1 && in.residual_order != 2)
    throw InputError(w, "residual order must be 1 or 2");
}

// Rotates the attachment block (columns from `first`) to diagonalise its stiffness; the block
// stays M-orthonormal and M-orthogonal to the modes.
void DiagonaliseAttachments(ReducedBasis& b, Eigen::Index first) {
  const Eigen::Index m = b.v.cols(), r = m - first;
  if (r <= 0) return;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(b.kr.bottomRightCorner(r, r));
  NVH_CHECK(eig.info() == Eigen::Success, "attachment block eigen-decomposition failed");
  Eigen::MatrixXd rot = Eigen::MatrixXd::Identity(m, m);
  rot.bottomRightCorner(r, r) = eig.eigenvectors();
  b.v.rightCols(r) = b.v.rightCols(r) * eig.eigenvectors();
  for (Eigen::MatrixXd* a : {&b.kr, &b.er, &b.cr})
    if (a->size() != 0) *a = rot.transpose() * *a * rot;
}

// Row `dof` of the physical-to-reduced map T (independent DOFs, then the basis).
Eigen::RowVectorXd BasisRow(const DofPartition& dofs, const Eigen::MatrixXd& v, int dof) {
  Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(v.cols());
  for (const DofTerm& t : dofs.FreeRow(dof)) row += t.value * v.row(t.index);
  return row;
}

// C_r: modal ratios on the diagonal, the projected dashpots, the hysteretic equivalent.
Eigen::MatrixXd ReducedDamping(const ReducedBasis& b, const ModalResult& modes, int mode_count,
                               const ModalTimeDamping& d, const std::vector<double>& w) {
  const Eigen::Index m = b.v.cols();
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(m, m);
  if (d.project_viscous && b.viscous) c += b.cr;
  for (Eigen::Index j = 0; j < m; ++j) {
    if (j < modes.rigid_body_count || !(w[j] > 0.0)) continue;  // rigid: no elastic damping
    double zeta = d.attachment_ratio;
    if (j < mode_count) {
      zeta = d.modal_ratio.empty()       ? 0.0
             : d.modal_ratio.size() == 1 ? d.modal_ratio[0]
                                         : d.modal_ratio[j];
    }
    c(j, j) += 2.0 * zeta * w[j];
    if (d.hysteretic_equivalent) c(j, j) += b.er(j, j) / w[j];  // eta_j w_j = 2 (eta_j / 2) w_j
  }
  return c;
}

std::string ColumnName(Eigen::Index j, int mode_count, double f_hz) {
  const bool mode = j < mode_count;
  const Eigen::Index k = mode ? j + 1 : j - mode_count + 1;
  return (mode ? "mode " : "attachment ") + std::to_string(k) + " (" + Fmt(f_hz) + " Hz)";
}

}  // namespace

ModalTimeModel BuildModalTimeModel(const StructuralSystem& system, const ModalResult& modes,
                                   const ModalTimeInput& input) {
  const std::string w = input.where.empty() ? "modal time model" : input.where;
  const DofPartition dofs(system);
  Validate(system, dofs, modes, input, w);
  ReductionOptions opt;
  opt.residual_vectors = input.attachment_vectors;
  opt.residual_order = input.residual_order;
  opt.damper_residuals = false;  // dashpots are projected like the rest of C
  for (const PhysicalConnection& c : input.connections) {
    opt.load_dofs.push_back(c.dof_a);
    if (c.dof_b >= 0) opt.load_dofs.push_back(c.dof_b);
  }
  for (const DofHistory& f : input.forces) opt.load_dofs.push_back(f.dof);
  ReducedBasis b = BuildReducedBasis(system, dofs, modes, opt);
  const int nm = static_cast<int>(modes.shapes.cols());
  DiagonaliseAttachments(b, nm);
  const Eigen::Index m = b.v.cols();
  if (m == 0) throw InputError(w, "no modes and no attachment vectors: nothing to integrate");

  ModalTimeModel out;
  out.mode_count = nm;
  out.attachment_count = static_cast<int>(m) - nm;
  std::vector<double> omega(static_cast<size_t>(m));
  TimeDomainModel& tm = out.model;
  tm.where = w;
  for (Eigen::Index j = 0; j < m; ++j) {
    omega[j] = std::sqrt(std::max(b.kr(j, j), 0.0));
    out.frequencies_hz.push_back(omega[j] / kTwoPi);
    tm.dof_names.push_back(ColumnName(j, nm, out.frequencies_hz.back()));
    tm.free.push_back(static_cast<int>(j));
  }
  const Eigen::MatrixXd mr = b.v.transpose() * (dofs.FreeBlock(system.mass) * b.v);
  tm.mass = 0.5 * (mr + mr.transpose());
  tm.stiffness = b.kr;
  tm.damping = ReducedDamping(b, modes, nm, input.damping, omega);
  for (const PhysicalConnection& c : input.connections) {
    Eigen::RowVectorXd row = BasisRow(dofs, b.v, c.dof_a);
    if (c.dof_b >= 0) row -= BasisRow(dofs, b.v, c.dof_b);
    tm.elements.push_back({c.name, row.transpose(), c.prototype});
  }
  for (const DofHistory& f : input.forces) {
    const Eigen::RowVectorXd row = BasisRow(dofs, b.v, f.dof);
    for (Eigen::Index j = 0; j < m; ++j)
      if (row[j] != 0.0)
        tm.forces.push_back(
            {static_cast<int>(j), std::make_shared<ScaledHistory>(f.history, row[j])});
  }
  out.output_dofs = input.output_dofs;
  out.output_recovery.resize(static_cast<Eigen::Index>(input.output_dofs.size()), m);
  for (size_t o = 0; o < input.output_dofs.size(); ++o)
    out.output_recovery.row(static_cast<Eigen::Index>(o)) =
        BasisRow(dofs, b.v, input.output_dofs[o]);
  return out;
}

Eigen::MatrixXd RecoverOutputs(const ModalTimeModel& model, const TimeHistory& history) {
  NVH_CHECK(history.displacement.rows() == model.output_recovery.cols(),
            "history of another model");
  return model.output_recovery * history.displacement;
}

}  // namespace nvh
