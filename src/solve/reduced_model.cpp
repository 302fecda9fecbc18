#include "solve/reduced_model.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <mutex>
#include <string>

#include "core/constants.h"
#include "core/error.h"
#include "solve/dof_partition.h"
#include "solve/reduced_internal.h"
#include "solve/response_internal.h"

namespace nvh {
namespace {

// When w^2 comes this close (relative) to an eigenvalue of the spring-reference reduced matrix,
// the Woodbury form loses digits to cancellation; that frequency is solved densely instead.
constexpr double kNearPole = 1e-8;
// Below this reciprocal condition number of A's eigenvector matrix the diagonal form is not used
// (rounding in the reduced response then grows by up to 1e6, to ~1e-10 relative): Schur instead.
constexpr double kDiagonalRcond = 1e-6;

bool SameRequest(const FrfRequest& a, const FrfRequest& b) {
  return a.input_dofs == b.input_dofs && a.output_dofs == b.output_dofs &&
         a.support_dofs == b.support_dofs && a.extra_loads.rows() == b.extra_loads.rows() &&
         a.extra_loads.cols() == b.extra_loads.cols() && a.extra_loads == b.extra_loads;
}

}  // namespace

// Method per frequency, with A = K_r + i K_eta,r + B S_ref B^T = Q T Q^H (complex Schur, once),
// B = V^T at the springs' free DOFs, dS = S(f) - S_ref:
//   (A - w^2 I + B dS B^T)^-1 F = G F - G B dS (I + B^T G B dS)^-1 B^T G F,  G = Q (T - w^2 I)^-1
//   Q^H
// so each frequency costs triangular solves, O(m^2 (loads + spring DOFs)), not an O(m^3) LU.
struct ReducedModel::Impl {
  const StructuralSystem& system;
  DofPartition dofs;
  ReducedBasis basis;
  std::vector<int> spring_dofs;   // free indices of the springs' DOFs
  std::vector<int> spring_local;  // free index -> position in spring_dofs, or -1
  Eigen::MatrixXd bt;             // B^T: V rows at the springs' DOFs (r x m)
  Eigen::MatrixXcd s_ref;         // spring matrix at the reference frequency (r x r)
  // A = Q T Q^-1 with A = K_r + i K_eta,r + B^T S_ref B. Diagonal: Q A's eigenvectors, T its
  // eigenvalues (a line then costs O(m r^2) instead of the triangular solves' O(m^2 r)); used
  // when Q is well conditioned, which the M-orthonormal modes make the rule. Otherwise the Schur
  // factors: Q unitary, T upper triangular, Q^-1 = Q^H.
  Eigen::MatrixXcd q, q_inv, t;
  bool diagonal = false;
  Eigen::MatrixXcd qh_b, bt_q;       // Q^H B (m x r), B^T Q (r x m)
  Eigen::MatrixXcd ke_cf_q, m_cf_q;  // (K + i K_eta)_cf V Q, M_cf V Q
  Eigen::MatrixXcd c_cf_q;           // C_cf V Q (viscous dampers only)

  struct Prepared {
    FrfRequest request;
    Eigen::MatrixXcd qh_f;   // Q^H V^T F
    Eigen::MatrixXcd fr;     // V^T F (dense fallback)
    Eigen::MatrixXcd c_q;    // V rows at outputs times Q
    Eigen::MatrixXcd f_sup;  // loads at supports
  };
  mutable std::mutex mutex;
  mutable std::shared_ptr<const Prepared> prepared;

  Impl(const StructuralSystem& s, const ModalResult& modes, const ReductionOptions& options,
       ContentStore* cache)
      : system(s), dofs(s), basis(CachedReducedBasis(cache, s, dofs, modes, options)) {
    spring_local.assign(dofs.free_count(), -1);
    for (const auto& spring : s.fd_springs) {
      for (int d : {spring.dof1, spring.dof2}) {
        if (d < 0) continue;
        for (const DofTerm& t : dofs.FreeRow(d)) {
          if (spring_local[t.index] >= 0) continue;
          spring_local[t.index] = static_cast<int>(spring_dofs.size());
          spring_dofs.push_back(t.index);
        }
      }
    }
    const Eigen::Index m = basis.v.cols(), r = static_cast<Eigen::Index>(spring_dofs.size());
    bt.resize(r, m);
    for (Eigen::Index i = 0; i < r; ++i) bt.row(i) = basis.v.row(spring_dofs[i]);
    s_ref = SpringMatrix(SpringEntries(s, modes.reference_frequency_hz));
    const Eigen::MatrixXcd a =
        basis.kr.cast<std::complex<double>>() + kI * basis.er + bt.transpose() * s_ref * bt;
    if (m > 0) Factor(a, options.diagonalise);
    qh_b = q_inv * bt.transpose();
    bt_q = bt * q;
    ke_cf_q = (basis.k_cf_v.cast<std::complex<double>>() + kI * basis.e_cf_v) * q;
    m_cf_q = basis.m_cf_v * q;
    if (basis.viscous) c_cf_q = basis.c_cf_v * q;
  }

  void Factor(const Eigen::MatrixXcd& a, bool try_diagonal) {
    if (try_diagonal) {
      const Eigen::ComplexEigenSolver<Eigen::MatrixXcd> eig(a);
      if (eig.info() != Eigen::Success) return FactorSchur(a);
      const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(eig.eigenvectors());
      if (lu.rcond() >= kDiagonalRcond) {
        q = eig.eigenvectors();
        q_inv = lu.inverse();
        t = eig.eigenvalues().asDiagonal();
        diagonal = true;
        return;
      }
    }
    FactorSchur(a);
  }

  void FactorSchur(const Eigen::MatrixXcd& a) {
    const Eigen::ComplexSchur<Eigen::MatrixXcd> schur(a);
    if (schur.info() != Eigen::Success)
      throw SolveError("reduced model: Schur decomposition failed");
    q = schur.matrixU();
    q_inv = q.adjoint();
    t = schur.matrixT();
  }

  // (T - w^2 I)^-1 rhs.
  Eigen::MatrixXcd ShiftedSolve(double w, const Eigen::MatrixXcd& rhs) const {
    if (diagonal) {
      const Eigen::VectorXcd inv = (t.diagonal().array() - w * w).inverse();
      return inv.asDiagonal() * rhs;
    }
    Eigen::MatrixXcd ts = t;
    ts.diagonal().array() -= w * w;
    return ts.triangularView<Eigen::Upper>().solve(rhs);
  }

  // Free-free spring stamps on the springs' DOFs (r x r).
  Eigen::MatrixXcd SpringMatrix(const std::vector<SpringEntry>& entries) const {
    const Eigen::Index r = static_cast<Eigen::Index>(spring_dofs.size());
    Eigen::MatrixXcd sm = Eigen::MatrixXcd::Zero(r, r);
    for (const SpringEntry& e : dofs.FreeEntries(entries))
      sm(spring_local[e.row], spring_local[e.col]) += e.value;
    return sm;
  }

  std::shared_ptr<const Prepared> Prepare(const FrfRequest& request) const {
    std::lock_guard<std::mutex> lock(mutex);
    if (prepared && SameRequest(prepared->request, request)) return prepared;
    auto p = std::make_shared<Prepared>();
    p->request = request;
    const Eigen::MatrixXd& v = basis.v;
    const int nl = LoadCount(request), nin = static_cast<int>(request.input_dofs.size());
    p->fr = Eigen::MatrixXcd::Zero(v.cols(), nl);
    for (int j = 0; j < nin; ++j)
      for (const DofTerm& t : dofs.FreeRow(request.input_dofs[j]))
        p->fr.col(j) += t.value * v.row(t.index).transpose();
    if (request.extra_loads.size()) {
      const Eigen::MatrixXcd f = dofs.Restrict(request.extra_loads);
      for (int i = 0; i < dofs.free_count(); ++i)
        p->fr.rightCols(nl - nin) += v.row(i).transpose() * f.row(i);
    }
    p->qh_f = q_inv * p->fr;
    p->c_q =
        Eigen::MatrixXcd::Zero(static_cast<Eigen::Index>(request.output_dofs.size()), v.cols());
    for (size_t o = 0; o < request.output_dofs.size(); ++o) {
      Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(v.cols());
      for (const DofTerm& t : dofs.FreeRow(request.output_dofs[o])) row += t.value * v.row(t.index);
      p->c_q.row(static_cast<Eigen::Index>(o)) = row * q;
    }
    p->f_sup = LoadsAtSupports(dofs, request);
    prepared = p;
    return p;
  }

  // z with q z = the reduced response; empty when w^2 is too close to a pole of A.
  bool SolveSchur(double w, const Eigen::MatrixXcd& ds, const Prepared& p,
                  Eigen::MatrixXcd& z) const {
    const double scale = t.diagonal().cwiseAbs().maxCoeff() + w * w;
    if ((t.diagonal().array() - w * w).abs().minCoeff() < kNearPole * scale) return false;
    z = ShiftedSolve(w, p.qh_f);
    if (ds.size() == 0) return true;
    const Eigen::MatrixXcd y_b = ShiftedSolve(w, qh_b);
    const Eigen::MatrixXcd k = Eigen::MatrixXcd::Identity(ds.rows(), ds.cols()) + bt_q * y_b * ds;
    const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(k);
    if (!(lu.rcond() >= kSingularRcond)) return false;
    z -= y_b * (ds * lu.solve(bt_q * z));
    return true;
  }

  // The same by a dense LU of the reduced dynamic stiffness (near poles of A).
  Eigen::MatrixXcd SolveDense(double w, const Eigen::MatrixXcd& springs, const Prepared& p,
                              double frequency_hz) const {
    Eigen::MatrixXcd d =
        basis.kr.cast<std::complex<double>>() + kI * basis.er + bt.transpose() * springs * bt;
    if (basis.viscous) d += (kI * w) * basis.cr;
    d.diagonal().array() -= w * w;
    const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(d);
    if (!(lu.rcond() >= kSingularRcond)) {
      throw SolveError("reduced model at " + std::to_string(frequency_hz) +
                       " Hz: the reduced dynamic stiffness is singular; check for an unsupported "
                       "rigid-body motion (missing fixed points or connections)");
    }
    return q_inv * lu.solve(p.fr);
  }
};

ReducedModel::ReducedModel(const StructuralSystem& system, const ModalResult& modes,
                           const ReductionOptions& options, ContentStore* cache)
    : impl_(std::make_unique<Impl>(system, modes, options, cache)) {}
ReducedModel::~ReducedModel() = default;
int ReducedModel::basis_size() const {
  return static_cast<int>(impl_->basis.v.cols());
}
int ReducedModel::residual_count() const {
  return impl_->basis.residuals;
}
bool ReducedModel::diagonal_form() const {
  return impl_->diagonal;
}

FrfResult ReducedModel::Solve(double frequency_hz, const FrfRequest& request) const {
  return Solve(frequency_hz, request, {});
}

// Reduced coordinates z (basis coordinates V q z) for the request at one frequency; `entries`
// receives the spring stamps used.
Eigen::MatrixXcd ReducedModel::SolveReduced(double frequency_hz, const FrfRequest& request,
                                            const std::vector<StiffnessLawPtr>& laws,
                                            std::vector<SpringEntry>& entries,
                                            std::shared_ptr<const void>& prepared) const {
  const Impl& s = *impl_;
  ValidateRequest(s.system, s.dofs, request);
  if (!(frequency_hz >= 0) || !std::isfinite(frequency_hz)) {
    throw InputError("reduced model: frequency", "a finite frequency >= 0 Hz");
  }
  const double w = kTwoPi * frequency_hz;
  const std::shared_ptr<const Impl::Prepared> p = s.Prepare(request);
  prepared = p;
  entries = SpringEntries(s.system, frequency_hz, laws.empty() ? nullptr : &laws);
  const Eigen::MatrixXcd springs = s.SpringMatrix(entries);
  Eigen::MatrixXcd z;
  // Viscous dampers add i w C_r, which the Schur factors of A do not hold: dense per frequency.
  if (s.basis.viscous || !s.SolveSchur(w, springs - s.s_ref, *p, z))
    z = s.SolveDense(w, springs, *p, frequency_hz);
  return z;
}

Eigen::MatrixXcd ReducedModel::Displacements(double frequency_hz, const Eigen::MatrixXcd& loads,
                                             const std::vector<StiffnessLawPtr>& laws) const {
  const Impl& s = *impl_;
  if (loads.rows() != s.system.dof_count) {
    throw InputError("reduced model: loads",
                     "one row per DOF (" + std::to_string(s.system.dof_count) + ")");
  }
  FrfRequest request;
  request.extra_loads = loads;
  std::vector<SpringEntry> entries;
  std::shared_ptr<const void> prepared;
  const Eigen::MatrixXcd z = SolveReduced(frequency_hz, request, laws, entries, prepared);
  return s.dofs.Expand(Eigen::MatrixXcd(s.basis.v * (s.q * z)));
}

FrfResult ReducedModel::Solve(double frequency_hz, const FrfRequest& request,
                              const std::vector<StiffnessLawPtr>& laws) const {
  const Impl& s = *impl_;
  const double w = kTwoPi * frequency_hz;
  std::vector<SpringEntry> entries;
  std::shared_ptr<const void> prepared_any;
  const Eigen::MatrixXcd z = SolveReduced(frequency_hz, request, laws, entries, prepared_any);
  const auto p = std::static_pointer_cast<const Impl::Prepared>(prepared_any);
  FrfResult out;
  out.frequency_hz = frequency_hz;
  out.receptance = p->c_q * z;
  out.support_force = p->f_sup;
  const std::vector<SpringEntry> springs_cf =
      request.support_dofs.empty() ? std::vector<SpringEntry>{} : s.dofs.FixedFreeEntries(entries);
  for (size_t r = 0; r < request.support_dofs.size(); ++r) {
    const int c = s.dofs.FixedIndex(request.support_dofs[r]);
    Eigen::RowVectorXcd row = s.ke_cf_q.row(c) - (w * w) * s.m_cf_q.row(c);
    if (s.basis.viscous) row += (kI * w) * s.c_cf_q.row(c);
    for (const SpringEntry& e : springs_cf)
      if (e.row == c) row += e.value * s.bt_q.row(s.spring_local[e.col]);
    out.support_force.row(static_cast<Eigen::Index>(r)) -= row * z;
  }
  CheckFinite(s.system, request, out, "reduced model");
  return out;
}

}  // namespace nvh
