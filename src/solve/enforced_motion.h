// Steady-state harmonic response to enforced (prescribed) motion: a set of DOFs p moves with given
// complex amplitudes u_p (m or rad), one column per load case; no external force acts on the
// other free DOFs f. Partitioning D(w) = K + i K_eta + S(f) - w^2 M (see frequency_response.h):
//     D_ff u_f = -D_fp u_p,        f_p = D_pf u_f + D_pp u_p
// u_f the response (m, rad), f_p the force the drive must apply at each prescribed DOF (N, N m).
// The system's own fixed DOFs stay at zero. Constraints (rigid links, spiders) are exact: a slave
// of a prescribed master moves with it (u = T q + X u_p, X the prescribed columns of F in
// solve/dof_partition.h), and the drive force includes what the slaves carry; a slave itself
// cannot be prescribed (InputError: prescribe its master).
//
// Two solvers with one interface:
//  - DirectEnforcedMotion: the partitioned system solved exactly at every frequency by sparse
//    complex LU (DirectResponse on the system with p held; the reference, small models).
//  - ReducedEnforcedMotion: Craig-Bampton. Basis T = [Phi Psi; 0 I] over (f, p): Phi the
//    fixed-interface modes (p held, ComputeModes) up to a frequency limit, Psi = -K_ff^-1 K_fp
//    the static constraint modes (CHOLMOD; K with the frequency-dependent springs' real part at
//    the modal reference frequency). Beside the modes, the q block holds correction vectors
//    (M-orthogonal to the modes): static inertia corrections of the constraint modes,
//    X_1 = K_ff^-1 (M_ff Psi + M_fp), X_j = K_ff^-1 M_ff X_(j-1) (the leading w^2 terms of the
//    truncated modes' dynamic part, which a point-driven shell needs: without them modes to 1.5 x
//    the band left errors of several dB), and attachment vectors at fd-spring and chosen DOFs.
//    K, K_eta and M are projected once; per frequency the springs' S(f) enter exactly through
//    T's rows at their DOFs, and D_r,qq q = -D_r,qp u_p is solved densely. Exact at w = 0 (static
//    constraint modes) and as the mode limit grows.
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "core/content_store.h"
#include "model/system.h"
#include "solve/modes.h"

namespace nvh {

struct EnforcedMotionResult {
  double frequency_hz = 0;
  Eigen::MatrixXcd response;  // output DOFs x cases: m or rad (a prescribed DOF: its amplitude)
  Eigen::MatrixXcd prescribed_force;  // prescribed DOFs x cases: N or N m applied by the drive
};

class EnforcedMotionSolver {
 public:
  virtual ~EnforcedMotionSolver() = default;
  // amplitudes: prescribed_dofs().size() x cases. Output DOFs may be free, prescribed or fixed
  // (zero). Throws InputError for a bad shape or DOF, SolveError for a singular D_ff.
  virtual EnforcedMotionResult Solve(double frequency_hz, const Eigen::MatrixXcd& amplitudes,
                                     const std::vector<int>& output_dofs) const = 0;
  // The whole field (dof_count x cases), e.g. for operational deflection shapes.
  virtual Eigen::MatrixXcd FullResponse(double frequency_hz,
                                        const Eigen::MatrixXcd& amplitudes) const = 0;
  const std::vector<int>& prescribed_dofs() const { return prescribed_; }

 protected:
  std::vector<int> prescribed_;
};

// `system` with `dofs` added to its fixed DOFs (ascending, unique). InputError when a DOF is out of
// range, already fixed, listed twice, or a constraint slave.
StructuralSystem HoldDofs(const StructuralSystem& system, const std::vector<int>& dofs);

class DirectEnforcedMotion final : public EnforcedMotionSolver {
 public:
  DirectEnforcedMotion(const StructuralSystem& system,
                       std::vector<int> prescribed_dofs);  // keeps a reference
  ~DirectEnforcedMotion() override;
  EnforcedMotionResult Solve(double frequency_hz, const Eigen::MatrixXcd& amplitudes,
                             const std::vector<int>& output_dofs) const override;
  Eigen::MatrixXcd FullResponse(double frequency_hz,
                                const Eigen::MatrixXcd& amplitudes) const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct EnforcedMotionOptions {
  ModalOptions modes;  // fixed-interface modes: max_frequency_hz required (1.5 x the top frequency)
  // Blocks of static inertia correction vectors of the constraint modes (0 = plain Craig-Bampton).
  int krylov_levels = 4;
  std::vector<int> residual_dofs;  // attachment vectors K^-1 e_d here (fd-spring and dashpot
                                   // DOFs always)
};

class ReducedEnforcedMotion final : public EnforcedMotionSolver {
 public:
  // Keeps a reference to system. Throws SolveError when the constraint-mode solve fails.
  // cache (may be null): where the fixed-interface eigen solve is looked up and kept.
  ReducedEnforcedMotion(const StructuralSystem& system, std::vector<int> prescribed_dofs,
                        const EnforcedMotionOptions& options, ContentStore* cache = nullptr);
  ~ReducedEnforcedMotion() override;
  EnforcedMotionResult Solve(double frequency_hz, const Eigen::MatrixXcd& amplitudes,
                             const std::vector<int>& output_dofs) const override;
  Eigen::MatrixXcd FullResponse(double frequency_hz,
                                const Eigen::MatrixXcd& amplitudes) const override;

  // Fixed-interface modes (prescribed DOFs held): natural frequencies of the held structure.
  const ModalResult& fixed_interface_modes() const;
  int basis_size() const;        // modes + correction vectors + constraint modes
  int correction_count() const;  // correction (inertia and attachment) vectors kept
  // True when K_ff was singular (the held structure has a mechanism) and the constraint modes
  // were taken at the modal solver's negative shift instead (then not exact at w = 0).
  bool shifted_constraint_modes() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace nvh
