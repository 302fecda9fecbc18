#include <cblas.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "solve/reduced_internal.h"
#include "solve/response_internal.h"
#include "solve/sparse_factor.h"

namespace nvh {
namespace {

// A residual direction whose squared M-norm after orthogonalisation is below this fraction of
// the largest squared M-norm of the static vectors before the modal part was removed is
// rounding noise (its DOF is already represented by the modes) and is dropped: a norm ratio of
// 1e-10, far above the ~1e-16 of cancellation noise and far below real residual flexibility.
constexpr double kDropGram = 1e-20;

// The basis products are tall (free DOFs x a few hundred): OpenBLAS's dgemm runs them on every
// core. It splits the output, not the sums, so the bytes do not depend on the thread count.
// c = alpha op(a) b + beta c, op(a) = a^T when `transpose_a`.
void Gemm(bool transpose_a, double alpha, const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
          double beta, Eigen::MatrixXd& c) {
  const Eigen::Index m = transpose_a ? a.cols() : a.rows(), k = transpose_a ? a.rows() : a.cols();
  NVH_CHECK(b.rows() == k && c.rows() == m && c.cols() == b.cols(), "gemm shapes differ");
  if (m == 0 || b.cols() == 0) return;
  if (k == 0) {
    c *= beta;
    return;
  }
  cblas_dgemm(CblasColMajor, transpose_a ? CblasTrans : CblasNoTrans, CblasNoTrans,
              static_cast<int>(m), static_cast<int>(b.cols()), static_cast<int>(k), alpha, a.data(),
              static_cast<int>(a.rows()), b.data(), static_cast<int>(b.rows()), beta, c.data(),
              static_cast<int>(c.rows()));
}

Eigen::MatrixXd AtB(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  Eigen::MatrixXd c(a.cols(), b.cols());
  Gemm(true, 1.0, a, b, 0.0, c);
  return c;
}

// M-orthogonalises `psi` against the M-orthonormal `phi` (two passes of classical Gram-Schmidt).
void OrthogonaliseAgainst(const Eigen::MatrixXd& phi, const SparseMatrixR& m,
                          Eigen::MatrixXd& psi) {
  if (phi.cols() == 0) return;
  for (int pass = 0; pass < 2; ++pass) {
    const Eigen::MatrixXd mpsi = m * psi;
    Gemm(false, -1.0, phi, AtB(phi, mpsi), 1.0, psi);
  }
}

// M-orthonormal basis of span(psi) from the eigen-decomposition of its Gram matrix.
Eigen::MatrixXd Orthonormalise(const Eigen::MatrixXd& psi, const SparseMatrixR& m, double scale) {
  if (psi.cols() == 0) return psi;
  const Eigen::MatrixXd mpsi = m * psi;
  Eigen::MatrixXd gram = psi.transpose() * mpsi;
  gram = 0.5 * (gram + gram.transpose());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(gram);
  NVH_CHECK(eig.info() == Eigen::Success, "Gram matrix eigen-decomposition failed");
  const double top = scale;
  std::vector<int> keep;
  for (int i = static_cast<int>(gram.rows()) - 1; i >= 0; --i) {
    if (eig.eigenvalues()[i] > kDropGram * top) keep.push_back(i);
  }
  Eigen::MatrixXd q(gram.rows(), static_cast<Eigen::Index>(keep.size()));
  for (size_t j = 0; j < keep.size(); ++j) {
    q.col(static_cast<Eigen::Index>(j)) =
        eig.eigenvectors().col(keep[j]) / std::sqrt(eig.eigenvalues()[keep[j]]);
  }
  return psi * q;
}

// Static response to unit loads at the spring and load DOFs minus its modal part.
Eigen::MatrixXd ResidualVectors(const StructuralSystem& system, const DofPartition& dofs,
                                const ModalResult& modes, const Eigen::MatrixXd& phi,
                                const SparseMatrixR& kf, const SparseMatrixR& mf,
                                const ReductionOptions& options) {
  std::vector<int> at;  // full DOFs that carry a load (T^T e_d nonzero)
  for (const auto& spring : system.fd_springs) {
    for (int d : {spring.dof1, spring.dof2})
      if (d >= 0 && !dofs.FreeRow(d).empty()) at.push_back(d);
  }
  // Dashpot DOFs too: their forces i w C u act where the modes alone represent them poorly.
  const SparseMatrixR& c = system.viscous_damping;
  for (int j = 0; options.damper_residuals && j < c.outerSize(); ++j)
    if (SparseMatrixR::InnerIterator(c, j) && !dofs.FreeRow(j).empty()) at.push_back(j);
  for (int d : options.load_dofs) {
    if (d < 0 || d >= system.dof_count) {
      throw InputError("reduced model: load DOF " + std::to_string(d), "a DOF of the system");
    }
    if (!dofs.FreeRow(d).empty()) at.push_back(d);
  }
  std::sort(at.begin(), at.end());
  at.erase(std::unique(at.begin(), at.end()), at.end());
  const int nf = dofs.free_count();
  if (at.empty()) return Eigen::MatrixXd(nf, 0);
  // Constrained structures: the true static flexibility (sigma = 0), which makes the static
  // limit exact. Free bodies (or if K_b turns out singular): the modal solver's negative shift.
  const SparseMatrixR kb = kf + SpringStiffnessRealFree(system, dofs, modes.reference_frequency_hz);
  const double negative = modes.lowest_shift < 0 ? modes.lowest_shift : -1.0;
  SymmetricFactor chol(SymmetricFactor::Kind::kCholesky);
  double sigma = modes.rigid_body_count == 0 ? 0.0 : negative;
  SparseMatrixR a = kb - sigma * mf;  // K_b and M share their pattern after the sum
  a.makeCompressed();
  SymmetricFactor::Status st = chol.Factor(a);
  if (!st.ok && sigma == 0.0) {
    sigma = negative;
    a = kb - sigma * mf;
    a.makeCompressed();
    st = chol.Factor(a);  // same pattern: the symbolic analysis is reused
  }
  if (!st.ok) {
    const std::string where = st.failed_row >= 0
                                  ? DescribeDof(system, dofs.free_dofs()[st.failed_row])
                                  : std::string("an unknown DOF");
    throw SolveError("reduced model: the static (shifted) stiffness is not positive definite at " +
                     where + "; check for DOFs with neither stiffness nor mass");
  }
  Eigen::MatrixXd e = Eigen::MatrixXd::Zero(nf, static_cast<Eigen::Index>(at.size()));
  for (size_t j = 0; j < at.size(); ++j)
    for (const DofTerm& t : dofs.FreeRow(at[j]))
      e(t.index, static_cast<Eigen::Index>(j)) += t.value;
  Eigen::MatrixXd psi = chol.Solve(e);
  const double scale = (psi.transpose() * (mf * psi)).diagonal().maxCoeff();
  if (phi.cols() > 0) {
    Eigen::VectorXd inv(phi.cols());
    for (Eigen::Index i = 0; i < phi.cols(); ++i) inv[i] = 1.0 / (modes.eigenvalues[i] - sigma);
    psi -= phi * (inv.asDiagonal() * (phi.transpose() * e));
  }
  OrthogonaliseAgainst(phi, mf, psi);
  if (options.residual_order >= 2 && psi.cols() > 0) {
    // Second order from the deflated first-order vectors: (K - sigma M)^-1 M maps the
    // M-orthogonal complement of the modes into itself, so no large modal part cancels here.
    Eigen::MatrixXd psi2 = chol.Solve(mf * psi);
    OrthogonaliseAgainst(phi, mf, psi2);
    // Same M-norm as the first-order vectors, so both orders weigh alike in the drop test.
    const double s1 = (psi.transpose() * (mf * psi)).diagonal().maxCoeff();
    const double s2 = (psi2.transpose() * (mf * psi2)).diagonal().maxCoeff();
    if (s2 > 0) psi2 *= std::sqrt(s1 / s2);
    Eigen::MatrixXd both(nf, 2 * psi.cols());
    both << psi, psi2;
    psi.swap(both);
  }
  psi = Orthonormalise(psi, mf, scale);
  OrthogonaliseAgainst(phi, mf, psi);
  return psi;
}

Eigen::MatrixXd Project(const Eigen::MatrixXd& v, const SparseMatrixR& a) {
  const Eigen::MatrixXd av = a * v;
  Eigen::MatrixXd p = AtB(v, av);
  return 0.5 * (p + p.transpose());
}

}  // namespace

ReducedBasis BuildReducedBasis(const StructuralSystem& s, const DofPartition& dofs,
                               const ModalResult& modes, const ReductionOptions& options) {
  NVH_CHECK(modes.shapes.rows() == s.dof_count || modes.shapes.cols() == 0,
            "modes do not belong to this system");
  const int nf = dofs.free_count();
  Eigen::MatrixXd phi(nf, modes.shapes.cols());
  for (Eigen::Index j = 0; j < phi.cols(); ++j) {  // column-wise gather: shapes is column-major
    for (int i = 0; i < nf; ++i) phi(i, j) = modes.shapes(dofs.free_dofs()[i], j);
  }
  const SparseMatrixR kf = dofs.FreeBlock(s.stiffness);
  const SparseMatrixR mf = dofs.FreeBlock(s.mass);
  const Eigen::MatrixXd psi = options.residual_vectors
                                  ? ResidualVectors(s, dofs, modes, phi, kf, mf, options)
                                  : Eigen::MatrixXd(nf, 0);
  ReducedBasis b;
  b.residuals = static_cast<int>(psi.cols());
  b.v.resize(nf, phi.cols() + psi.cols());
  b.v << phi, psi;
  // Make V^T M V = I to rounding (modes and residuals are M-orthonormal only to ~1e-10).
  const Eigen::MatrixXd mr = Project(b.v, mf);
  if (mr.rows() > 0) {
    const Eigen::LLT<Eigen::MatrixXd> llt(mr);
    if (llt.info() != Eigen::Success) throw SolveError("reduced model: basis is not independent");
    const Eigen::MatrixXd l_inv_t =
        llt.matrixL().solve(Eigen::MatrixXd::Identity(mr.rows(), mr.cols())).transpose();
    Eigen::MatrixXd scaled(b.v.rows(), b.v.cols());
    Gemm(false, 1.0, b.v, l_inv_t, 0.0, scaled);
    b.v.swap(scaled);
  }
  b.kr = Project(b.v, kf);
  b.er = Project(b.v, dofs.FreeBlock(s.damping_stiffness));
  b.k_cf_v = dofs.FixedFreeBlock(s.stiffness) * b.v;
  b.e_cf_v = dofs.FixedFreeBlock(s.damping_stiffness) * b.v;
  b.m_cf_v = dofs.FixedFreeBlock(s.mass) * b.v;
  b.viscous = s.viscous_damping.size() != 0;
  if (b.viscous) {
    b.cr = Project(b.v, dofs.FreeBlock(s.viscous_damping));
    b.c_cf_v = dofs.FixedFreeBlock(s.viscous_damping) * b.v;
  }
  return b;
}

}  // namespace nvh
