// Reduced-order harmonic response. Basis V = [modes, residual vectors], M-orthonormal:
//  - the mass-normalised modes of ComputeModes (computed with the fd springs' real part at the
//    modal reference frequency);
//  - static residual (attachment) vectors for unit loads at the attachment DOFs of the
//    frequency-dependent springs and at `load_dofs`: (K_b - sigma M)^-1 e_d minus its modal
//    part, sigma the modal solver's negative shift (so free bodies need no special treatment),
//    orthogonalised against the modes and each other. They restore the static flexibility of
//    the truncated modes at the springs and the excitation points.
// K, K_eta and M are projected once; per frequency the springs' S(f) enters exactly through
// V's rows at their DOFs, and the small dense complex system is solved by LU. Support forces
// use the full matrices' fixed-free rows applied to the reconstructed response V q.
#pragma once

#include <memory>
#include <vector>

#include "core/content_store.h"
#include "model/system.h"
#include "solve/dof_partition.h"
#include "solve/frequency_response.h"
#include "solve/modes.h"

namespace nvh {

struct ReductionOptions {
  std::vector<int> load_dofs;  // DOFs that will carry loads (residual vectors added)
  bool residual_vectors = true;
  // 1: static residual vectors psi_1 = K^-1 e (minus their modal part), exact in the static
  // limit; 2 (default): also psi_2 = K^-1 M psi_1, the next term of the truncated modes' series
  // sum phi phi^T / (w_k^2 - w^2) = sum phi phi^T (1/w_k^2 + w^2/w_k^4 + ...), which keeps the
  // top of the band accurate when the modes stop at 1.5 x its top frequency.
  int residual_order = 2;
  // Residual vectors also at every DOF a viscous damper (system.viscous_damping) touches. Off for
  // a distributed (e.g. Rayleigh) damping matrix, which touches every DOF: it is then projected.
  bool damper_residuals = true;
  // Per-line solves in A's eigenvector basis when it is well conditioned (O(m r^2) per line, m
  // basis vectors, r spring DOFs); false: always the Schur form (O(m^2 r)), the reference the
  // tests compare against. Same results to rounding (about 1e-12 relative).
  bool diagonalise = true;
};

class ReducedModel final : public FrequencyResponseSolver {
 public:
  // Keeps a reference to system. Throws SolveError if the static solve fails. With a cache
  // (solve/modal_cache.h) the basis and its projections are looked up there first and kept
  // there when built: the same bytes either way.
  ReducedModel(const StructuralSystem& system, const ModalResult& modes,
               const ReductionOptions& options, ContentStore* cache = nullptr);
  ~ReducedModel() override;
  FrfResult Solve(double frequency_hz, const FrfRequest& request) const override;
  // The same basis with other laws for the frequency-dependent springs (one entry per
  // system.fd_springs, null = the system's own): stiffness variants without a new reduction.
  // Exact for any laws, since the basis holds the springs' attachment vectors.
  FrfResult Solve(double frequency_hz, const FrfRequest& request,
                  const std::vector<StiffnessLawPtr>& laws) const;
  // Full displacement field (dof_count x k, fixed DOFs zero) for the load cases `loads`
  // (dof_count x k, N), at one frequency, with `laws` as above: the operating deflection shape.
  Eigen::MatrixXcd Displacements(double frequency_hz, const Eigen::MatrixXcd& loads,
                                 const std::vector<StiffnessLawPtr>& laws = {}) const;

  int basis_size() const;      // modes + residual vectors kept
  int residual_count() const;  // residual vectors kept
  bool diagonal_form() const;  // per-line solves in A's eigenvector basis (ReductionOptions)

 private:
  Eigen::MatrixXcd SolveReduced(double frequency_hz, const FrfRequest& request,
                                const std::vector<StiffnessLawPtr>& laws,
                                std::vector<SpringEntry>& entries,
                                std::shared_ptr<const void>& prepared) const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace nvh
