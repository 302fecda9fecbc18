#include "solve/enforced_motion.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <string>

#include "core/constants.h"
#include "core/error.h"
#include "solve/direct_response.h"
#include "solve/dof_partition.h"
#include "solve/modal_cache.h"
#include "solve/response_internal.h"
#include "solve/sparse_factor.h"

namespace nvh {
// A named namespace, not an anonymous one: the Impl classes below hold a PrescribedField.
namespace enforced_motion_detail {

// X, the prescribed columns of F in the held system's partition: the full displacement a unit
// motion of prescribed DOF k causes with every free DOF at rest (1 at p_k, and the coefficients of
// the rigid-link slaves that follow it).
struct PrescribedField {
  std::vector<std::vector<DofTerm>> columns;  // per prescribed k: (full DOF, coefficient)
  std::vector<std::vector<DofTerm>> rows;     // per full DOF: (k, coefficient)
};

}  // namespace enforced_motion_detail
using enforced_motion_detail::PrescribedField;

namespace {

void CheckFrequency(double f, const char* solver) {
  if (!(f >= 0) || !std::isfinite(f))
    throw InputError(std::string(solver) + ": frequency", "a finite frequency >= 0 Hz");
}

void CheckAmplitudes(const Eigen::MatrixXcd& amplitudes, size_t prescribed, const char* solver) {
  if (amplitudes.rows() != static_cast<Eigen::Index>(prescribed) || amplitudes.cols() < 1)
    throw InputError(
        std::string(solver) + ": amplitudes",
        std::to_string(prescribed) + " rows (one per prescribed DOF) and at least one case column");
  if (!amplitudes.allFinite())
    throw InputError(std::string(solver) + ": amplitudes", "finite values");
}

void CheckOutputs(const StructuralSystem& s, const std::vector<int>& outputs, const char* solver) {
  for (int d : outputs)
    if (d < 0 || d >= s.dof_count)
      throw InputError(std::string(solver) + ": output DOF " + std::to_string(d),
                       "a DOF within 0.." + std::to_string(s.dof_count - 1));
}

PrescribedField MakePrescribedField(const DofPartition& held, const std::vector<int>& p) {
  std::vector<int> k_of_fixed(static_cast<size_t>(held.fixed_count()), -1);
  for (size_t k = 0; k < p.size(); ++k)
    k_of_fixed[static_cast<size_t>(held.FixedIndex(p[k]))] = static_cast<int>(k);
  PrescribedField x;
  x.columns.resize(p.size());
  x.rows.resize(static_cast<size_t>(held.dof_count()));
  for (int d = 0; d < held.dof_count(); ++d) {
    for (const DofTerm& t : held.FixedRow(d)) {
      const int k = k_of_fixed[static_cast<size_t>(t.index)];
      if (k < 0) continue;
      x.columns[static_cast<size_t>(k)].push_back({d, t.value});
      x.rows[static_cast<size_t>(d)].push_back({k, t.value});
    }
  }
  return x;
}

// D(w) X u_p as a dense dof_count x cases matrix (springs included).
Eigen::MatrixXcd CouplingTimes(const StructuralSystem& s, const PrescribedField& x,
                               const std::vector<SpringEntry>& springs, double w,
                               const Eigen::MatrixXcd& u_p) {
  Eigen::MatrixXcd out = Eigen::MatrixXcd::Zero(s.dof_count, u_p.cols());
  for (size_t k = 0; k < x.columns.size(); ++k) {
    const Eigen::Index kk = static_cast<Eigen::Index>(k);
    for (const DofTerm& c : x.columns[k]) {
      for (SparseMatrixR::InnerIterator it(s.stiffness, c.index); it; ++it)
        out.row(it.row()) += (c.value * it.value()) * u_p.row(kk);
      for (SparseMatrixR::InnerIterator it(s.mass, c.index); it; ++it)
        out.row(it.row()) -= (c.value * w * w * it.value()) * u_p.row(kk);
      if (s.damping_stiffness.size() != 0)
        for (SparseMatrixR::InnerIterator it(s.damping_stiffness, c.index); it; ++it)
          out.row(it.row()) += (kI * (c.value * it.value())) * u_p.row(kk);
      if (s.viscous_damping.size() != 0)
        for (SparseMatrixR::InnerIterator it(s.viscous_damping, c.index); it; ++it)
          out.row(it.row()) += (kI * (w * c.value * it.value())) * u_p.row(kk);
    }
  }
  for (const SpringEntry& e : springs)
    for (const DofTerm& c : x.rows[static_cast<size_t>(e.col)])
      out.row(e.row) += (c.value * e.value) * u_p.row(c.index);
  return out;
}

// T^T A X (free rows x prescribed columns), springs' real part at f_ref added to the stiffness.
Eigen::MatrixXd FreePrescribedBlock(const DofPartition& dofs, const SparseMatrixR& a,
                                    const PrescribedField& x) {
  Eigen::MatrixXd out =
      Eigen::MatrixXd::Zero(dofs.free_count(), static_cast<Eigen::Index>(x.columns.size()));
  for (size_t k = 0; k < x.columns.size(); ++k)
    for (const DofTerm& c : x.columns[k])
      for (SparseMatrixR::InnerIterator it(a, c.index); it; ++it)
        for (const DofTerm& r : dofs.FreeRow(static_cast<int>(it.row())))
          out(r.index, static_cast<Eigen::Index>(k)) += r.value * c.value * it.value();
  return out;
}

// Unit loads T^T e_d at each listed full DOF (deduplicated), free_count x columns.
Eigen::MatrixXd UnitLoads(const DofPartition& dofs, std::vector<int> at) {
  std::sort(at.begin(), at.end());
  at.erase(std::unique(at.begin(), at.end()), at.end());
  at.erase(std::remove_if(at.begin(), at.end(), [&](int d) { return dofs.FreeRow(d).empty(); }),
           at.end());
  Eigen::MatrixXd e =
      Eigen::MatrixXd::Zero(dofs.free_count(), static_cast<Eigen::Index>(at.size()));
  for (size_t j = 0; j < at.size(); ++j)
    for (const DofTerm& t : dofs.FreeRow(at[j]))
      e(t.index, static_cast<Eigen::Index>(j)) += t.value;
  return e;
}

}  // namespace

StructuralSystem HoldDofs(const StructuralSystem& system, const std::vector<int>& dofs) {
  std::vector<bool> fixed(static_cast<size_t>(system.dof_count), false);
  std::vector<bool> slave(fixed.size(), false);
  for (const LinearConstraint& c : system.constraints)
    if (c.slave_dof >= 0 && c.slave_dof < system.dof_count)
      slave[static_cast<size_t>(c.slave_dof)] = true;
  for (int d : system.fixed_dofs)
    if (d >= 0 && d < system.dof_count) fixed[static_cast<size_t>(d)] = true;
  std::vector<bool> seen(fixed.size(), false);
  for (int d : dofs) {
    if (d < 0 || d >= system.dof_count)
      throw InputError("enforced motion: prescribed DOF " + std::to_string(d),
                       "a DOF within 0.." + std::to_string(system.dof_count - 1));
    if (fixed[static_cast<size_t>(d)])
      throw InputError("enforced motion: prescribed " + DescribeDof(system, d),
                       "a DOF that is not fixed");
    if (slave[static_cast<size_t>(d)])
      throw InputError("enforced motion: prescribed " + DescribeDof(system, d),
                       "a DOF that is not a rigid-link or spider slave (prescribe the link's "
                       "master point instead)");
    if (seen[static_cast<size_t>(d)])
      throw InputError("enforced motion: prescribed " + DescribeDof(system, d),
                       "each DOF listed once");
    seen[static_cast<size_t>(d)] = true;
  }
  if (dofs.empty()) throw InputError("enforced motion", "at least one prescribed DOF");
  StructuralSystem held = system;
  held.fixed_dofs.insert(held.fixed_dofs.end(), dofs.begin(), dofs.end());
  std::sort(held.fixed_dofs.begin(), held.fixed_dofs.end());
  return held;
}

// ---- direct ------------------------------------------------------------------------------------

struct DirectEnforcedMotion::Impl {
  const StructuralSystem& system;
  StructuralSystem held;
  DofPartition dofs;  // of `held`
  PrescribedField x;
  DirectResponse direct;
  Impl(const StructuralSystem& s, const std::vector<int>& p)
      : system(s),
        held(HoldDofs(s, p)),
        dofs(held),
        x(MakePrescribedField(dofs, p)),
        direct(held) {}
};

DirectEnforcedMotion::DirectEnforcedMotion(const StructuralSystem& system,
                                           std::vector<int> prescribed_dofs) {
  prescribed_ = std::move(prescribed_dofs);
  impl_ = std::make_unique<Impl>(system, prescribed_);
}
DirectEnforcedMotion::~DirectEnforcedMotion() = default;

EnforcedMotionResult DirectEnforcedMotion::Solve(double frequency_hz,
                                                 const Eigen::MatrixXcd& amplitudes,
                                                 const std::vector<int>& output_dofs) const {
  const Impl& s = *impl_;
  CheckFrequency(frequency_hz, "direct enforced motion");
  CheckAmplitudes(amplitudes, prescribed_.size(), "direct enforced motion");
  CheckOutputs(s.system, output_dofs, "direct enforced motion");
  const double w = kTwoPi * frequency_hz;
  const Eigen::MatrixXcd d_up =
      CouplingTimes(s.system, s.x, SpringEntries(s.system, frequency_hz), w, amplitudes);
  FrfRequest req;
  req.extra_loads = -d_up;
  for (int d : s.held.fixed_dofs) req.extra_loads.row(d).setZero();  // loads act on free DOFs only
  std::vector<int> free_out;
  for (int d : output_dofs)
    if (s.dofs.FixedIndex(d) < 0) free_out.push_back(d);
  req.output_dofs = free_out;
  req.support_dofs = prescribed_;
  const FrfResult r = s.direct.Solve(frequency_hz, req);
  EnforcedMotionResult out;
  out.frequency_hz = frequency_hz;
  out.response =
      Eigen::MatrixXcd::Zero(static_cast<Eigen::Index>(output_dofs.size()), amplitudes.cols());
  size_t next_free = 0;
  for (size_t o = 0; o < output_dofs.size(); ++o) {  // u = T q + X u_p
    const int d = output_dofs[o];
    const Eigen::Index oo = static_cast<Eigen::Index>(o);
    if (s.dofs.FixedIndex(d) < 0)
      out.response.row(oo) = r.receptance.row(static_cast<Eigen::Index>(next_free++));
    for (const DofTerm& c : s.x.rows[static_cast<size_t>(d)])
      out.response.row(oo) += c.value * amplitudes.row(c.index);
  }
  // f_p = X_k^T D (T q + X u_p). DirectResponse's support force R = F^T (f - D T q) with the
  // loads f = -D X u_p (zero on held rows), so f_p = -R + (D X u_p)_p: the slaves' rows cancel.
  out.prescribed_force.resize(static_cast<Eigen::Index>(prescribed_.size()), amplitudes.cols());
  for (size_t k = 0; k < prescribed_.size(); ++k)
    out.prescribed_force.row(static_cast<Eigen::Index>(k)) =
        -r.support_force.row(static_cast<Eigen::Index>(k)) + d_up.row(prescribed_[k]);
  return out;
}

Eigen::MatrixXcd DirectEnforcedMotion::FullResponse(double frequency_hz,
                                                    const Eigen::MatrixXcd& amplitudes) const {
  std::vector<int> all(static_cast<size_t>(impl_->system.dof_count));
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  return Solve(frequency_hz, amplitudes, all).response;
}

// ---- reduced (Craig-Bampton)
// ---------------------------------------------------------------------

struct ReducedEnforcedMotion::Impl {
  const StructuralSystem& system;
  ModalResult modes;  // fixed-interface modes (shapes released after building t)
  Eigen::MatrixXd
      t;  // dof_count x (nq + np): [Phi X Psi] on free rows, I on prescribed rows, 0 on fixed
  Eigen::MatrixXd kr, er, cr, mr;  // cr empty without viscous dampers
  std::vector<int> spring_dofs;    // DOFs touched by frequency-dependent springs (full numbering)
  std::vector<int> spring_local;   // full DOF -> position in spring_dofs, or -1
  Eigen::MatrixXd t_spring;        // t rows at spring_dofs
  int nm = 0, nq = 0, np = 0;      // modes, modes + correction vectors, prescribed DOFs
  bool shifted = false;

  Impl(const StructuralSystem& s, const std::vector<int>& p, const EnforcedMotionOptions& options,
       ContentStore* cache)
      : system(s) {
    const StructuralSystem held = HoldDofs(s, p);
    const DofPartition dofs(held);
    const PrescribedField field = MakePrescribedField(dofs, p);
    modes = CachedModes(cache, held, options.modes);
    nm = static_cast<int>(modes.shapes.cols());
    np = static_cast<int>(p.size());
    Eigen::MatrixXd x;
    const Eigen::MatrixXd psi = ConstraintModes(held, dofs, field, options, x);
    nq = nm + static_cast<int>(x.cols());
    t = Eigen::MatrixXd::Zero(s.dof_count, nq + np);
    t.leftCols(nm) = modes.shapes;
    modes.shapes.resize(0, 0);
    t.middleCols(nm, nq - nm) = dofs.Expand(x);
    t.rightCols(np) = dofs.Expand(psi);
    for (int k = 0; k < np; ++k)
      for (const DofTerm& c : field.columns[static_cast<size_t>(k)]) t(c.index, nq + k) += c.value;
    kr = Project(s.stiffness);
    er = s.damping_stiffness.size() ? Project(s.damping_stiffness)
                                    : Eigen::MatrixXd::Zero(nq + np, nq + np);
    mr = Project(s.mass);
    if (s.viscous_damping.size() != 0) cr = Project(s.viscous_damping);
    spring_local.assign(static_cast<size_t>(s.dof_count), -1);
    for (const auto& spring : s.fd_springs)
      for (int d : {spring.dof1, spring.dof2})
        if (d >= 0 && spring_local[static_cast<size_t>(d)] < 0) {
          spring_local[static_cast<size_t>(d)] = static_cast<int>(spring_dofs.size());
          spring_dofs.push_back(d);
        }
    t_spring.resize(static_cast<Eigen::Index>(spring_dofs.size()), nq + np);
    for (size_t i = 0; i < spring_dofs.size(); ++i)
      t_spring.row(static_cast<Eigen::Index>(i)) = t.row(spring_dofs[i]);
  }

  Eigen::MatrixXd Project(const SparseMatrixR& a) const {
    Eigen::MatrixXd r = t.transpose() * (a * t);
    return 0.5 * (r + r.transpose());
  }

  // Psi = -(K_ff)^-1 K_fp (free rows x np), K with the fd springs' real part at the modal
  // reference; and in *x the correction vectors (see CorrectionVectors).
  Eigen::MatrixXd ConstraintModes(const StructuralSystem& held, const DofPartition& dofs,
                                  const PrescribedField& field,
                                  const EnforcedMotionOptions& options, Eigen::MatrixXd& x) {
    const double f_ref = modes.reference_frequency_hz;
    Eigen::MatrixXd kfp = FreePrescribedBlock(dofs, held.stiffness, field);
    const Eigen::MatrixXd mfp = FreePrescribedBlock(dofs, held.mass, field);
    for (const SpringEntry& e : SpringEntries(held, f_ref))
      for (const DofTerm& c : field.rows[static_cast<size_t>(e.col)])
        for (const DofTerm& r : dofs.FreeRow(e.row))
          kfp(r.index, c.index) += r.value * c.value * e.value.real();
    const SparseMatrixR kb =
        dofs.FreeBlock(held.stiffness) + SpringStiffnessRealFree(held, dofs, f_ref);
    const SparseMatrixR mf = dofs.FreeBlock(held.mass);
    SymmetricFactor chol(SymmetricFactor::Kind::kCholesky);
    double sigma = 0;
    SparseMatrixR a = kb - sigma * mf;  // the union pattern, reused if a shift is needed
    a.makeCompressed();
    SymmetricFactor::Status st = chol.Factor(a);
    if (!st.ok) {  // the held structure has a mechanism: quasi-static constraint modes at a
                   // negative shift
      sigma = modes.lowest_shift < 0 ? modes.lowest_shift : -1.0;
      a = kb - sigma * mf;
      a.makeCompressed();
      st = chol.Factor(a);
      shifted = true;
    }
    if (!st.ok) {
      const std::string where =
          st.failed_row >= 0
              ? DescribeDof(held, dofs.free_dofs()[static_cast<size_t>(st.failed_row)])
              : std::string("an unknown DOF");
      throw SolveError(
          "enforced motion: the stiffness with the prescribed DOFs held is not positive definite "
          "at " +
          where + "; check for DOFs with neither stiffness nor mass");
    }
    const Eigen::MatrixXd psi = -chol.Solve(Eigen::MatrixXd(kfp - sigma * mfp));
    x = CorrectionVectors(held, dofs, chol, mf, psi, mfp, options);
    return psi;
  }

  // Vectors added to the modes in the q block, M-orthonormal and M-orthogonal to the modes:
  //  - options.krylov_levels blocks of the static inertia correction of the constraint modes,
  //    X_1 = K^-1 (M_ff Psi + M_fp), X_j = K^-1 M_ff X_(j-1) with each block orthogonalised before
  //    the next solve (so later blocks do not collapse onto the lowest mode): the leading terms of
  //    the truncated modes' dynamic part;
  //  - attachment vectors K^-1 e_d at the fd springs' DOFs and options.residual_dofs.
  Eigen::MatrixXd CorrectionVectors(const StructuralSystem& held, const DofPartition& dofs,
                                    const SymmetricFactor& chol, const SparseMatrixR& mf,
                                    const Eigen::MatrixXd& psi, const Eigen::MatrixXd& mfp,
                                    const EnforcedMotionOptions& options) {
    const int nf = dofs.free_count();
    Eigen::MatrixXd basis(nf, nm);  // modes on the free DOFs, then the kept vectors
    for (Eigen::Index j = 0; j < nm; ++j)
      for (int i = 0; i < nf; ++i)
        basis(i, j) = modes.shapes(dofs.free_dofs()[static_cast<size_t>(i)], j);
    Eigen::MatrixXd prev = psi;
    for (int level = 0; level < options.krylov_levels; ++level) {
      Eigen::MatrixXd rhs = mf * prev;
      if (level == 0) rhs += mfp;
      prev = AppendOrthonormal(chol.Solve(rhs), mf, basis);
      if (prev.cols() == 0) break;
    }
    std::vector<int> at;
    for (const auto& spring : held.fd_springs)
      for (int d : {spring.dof1, spring.dof2})
        if (d >= 0) at.push_back(d);
    for (int j = 0; j < held.viscous_damping.outerSize(); ++j)  // dashpot DOFs
      if (SparseMatrixR::InnerIterator(held.viscous_damping, j)) at.push_back(j);
    for (int d : options.residual_dofs) {
      if (d < 0 || d >= held.dof_count)
        throw InputError("enforced motion: residual DOF " + std::to_string(d),
                         "a DOF of the system");
      at.push_back(d);
    }
    const Eigen::MatrixXd e = UnitLoads(dofs, at);
    if (e.cols() > 0) AppendOrthonormal(chol.Solve(e), mf, basis);
    return basis.rightCols(basis.cols() - nm);
  }

  // M-orthonormalises the columns of x against `basis` and each other, appends what is left to
  // basis and returns it. A column keeps a direction only where more than 1e-6 of its M-norm is
  // left: below that it is the modes' own error (Lanczos tolerance ~1e-10) or rounding.
  static Eigen::MatrixXd AppendOrthonormal(Eigen::MatrixXd x, const SparseMatrixR& mf,
                                           Eigen::MatrixXd& basis) {
    for (Eigen::Index j = 0; j < x.cols(); ++j) {
      const double n2 = x.col(j).dot(mf * x.col(j));
      if (n2 > 0) x.col(j) /= std::sqrt(n2);
    }
    for (int pass = 0; pass < 2; ++pass)
      if (basis.cols() > 0) x -= basis * (basis.transpose() * (mf * x));
    Eigen::MatrixXd gram = x.transpose() * (mf * x);
    gram = 0.5 * (gram + gram.transpose());
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(gram);
    NVH_CHECK(eig.info() == Eigen::Success, "Gram matrix eigen-decomposition failed");
    std::vector<Eigen::Index> keep;
    for (Eigen::Index i = gram.rows() - 1; i >= 0; --i)
      if (eig.eigenvalues()[i] > 1e-12) keep.push_back(i);
    Eigen::MatrixXd q(gram.rows(), static_cast<Eigen::Index>(keep.size()));
    for (size_t j = 0; j < keep.size(); ++j)
      q.col(static_cast<Eigen::Index>(j)) =
          eig.eigenvectors().col(keep[j]) / std::sqrt(eig.eigenvalues()[keep[j]]);
    x = x * q;
    for (int pass = 0; pass < 2; ++pass)
      if (basis.cols() > 0) x -= basis * (basis.transpose() * (mf * x));
    basis.conservativeResize(Eigen::NoChange, basis.cols() + x.cols());
    basis.rightCols(x.cols()) = x;
    return x;
  }

  // Reduced dynamic stiffness T^T D(f) T, springs exact.
  Eigen::MatrixXcd Dynamic(double frequency_hz) const {
    const double w = kTwoPi * frequency_hz;
    Eigen::MatrixXcd d =
        kr.cast<std::complex<double>>() + kI * er - std::complex<double>(w * w) * mr;
    if (cr.size() != 0) d += (kI * w) * cr;
    if (spring_dofs.empty()) return d;
    const Eigen::Index r = static_cast<Eigen::Index>(spring_dofs.size());
    Eigen::MatrixXcd sm = Eigen::MatrixXcd::Zero(r, r);
    for (const SpringEntry& e : SpringEntries(system, frequency_hz))
      sm(spring_local[static_cast<size_t>(e.row)], spring_local[static_cast<size_t>(e.col)]) +=
          e.value;
    d += t_spring.transpose() * sm * t_spring;
    return d;
  }

  // Reduced coordinates z = [q; u_p] and the drive forces.
  Eigen::MatrixXcd Coordinates(double frequency_hz, const Eigen::MatrixXcd& u_p,
                               Eigen::MatrixXcd* force) const {
    const Eigen::MatrixXcd d = Dynamic(frequency_hz);
    Eigen::MatrixXcd z(nq + np, u_p.cols());
    z.bottomRows(np) = u_p;
    if (nq > 0) {
      const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(d.topLeftCorner(nq, nq));
      if (!(lu.rcond() >= kSingularRcond))
        throw SolveError(
            "reduced enforced motion at " + std::to_string(frequency_hz) +
            " Hz: the reduced dynamic stiffness is singular (an undamped mode at this frequency?)");
      z.topRows(nq) = -lu.solve(d.topRightCorner(nq, np) * u_p);
    }
    if (force) *force = d.bottomRows(np) * z;
    return z;
  }
};

ReducedEnforcedMotion::ReducedEnforcedMotion(const StructuralSystem& system,
                                             std::vector<int> prescribed_dofs,
                                             const EnforcedMotionOptions& options,
                                             ContentStore* cache) {
  prescribed_ = std::move(prescribed_dofs);
  impl_ = std::make_unique<Impl>(system, prescribed_, options, cache);
}
ReducedEnforcedMotion::~ReducedEnforcedMotion() = default;
const ModalResult& ReducedEnforcedMotion::fixed_interface_modes() const {
  return impl_->modes;
}
int ReducedEnforcedMotion::basis_size() const {
  return impl_->nq + impl_->np;
}
int ReducedEnforcedMotion::correction_count() const {
  return impl_->nq - impl_->nm;
}
bool ReducedEnforcedMotion::shifted_constraint_modes() const {
  return impl_->shifted;
}

EnforcedMotionResult ReducedEnforcedMotion::Solve(double frequency_hz,
                                                  const Eigen::MatrixXcd& amplitudes,
                                                  const std::vector<int>& output_dofs) const {
  const Impl& s = *impl_;
  CheckFrequency(frequency_hz, "reduced enforced motion");
  CheckAmplitudes(amplitudes, prescribed_.size(), "reduced enforced motion");
  CheckOutputs(s.system, output_dofs, "reduced enforced motion");
  EnforcedMotionResult out;
  out.frequency_hz = frequency_hz;
  const Eigen::MatrixXcd z = s.Coordinates(frequency_hz, amplitudes, &out.prescribed_force);
  out.response.resize(static_cast<Eigen::Index>(output_dofs.size()), amplitudes.cols());
  for (size_t o = 0; o < output_dofs.size(); ++o)
    out.response.row(static_cast<Eigen::Index>(o)) =
        s.t.row(output_dofs[o]).cast<std::complex<double>>() * z;
  if (!out.response.allFinite() || !out.prescribed_force.allFinite())
    throw SolveError("reduced enforced motion at " + std::to_string(frequency_hz) +
                     " Hz: non-finite response");
  return out;
}

Eigen::MatrixXcd ReducedEnforcedMotion::FullResponse(double frequency_hz,
                                                     const Eigen::MatrixXcd& amplitudes) const {
  CheckFrequency(frequency_hz, "reduced enforced motion");
  CheckAmplitudes(amplitudes, prescribed_.size(), "reduced enforced motion");
  const Eigen::MatrixXcd z = impl_->Coordinates(frequency_hz, amplitudes, nullptr);
  Eigen::MatrixXcd u(impl_->t.rows(),
                     z.cols());  // real T times complex z without a complex copy of T
  u.real() = impl_->t * z.real();
  u.imag() = impl_->t * z.imag();
  return u;
}

}  // namespace nvh
