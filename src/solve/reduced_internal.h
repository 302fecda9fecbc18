// Internal to the reduced model: construction of its basis (modes + static residual vectors)
// and the projected matrices. See reduced_model.h for the method.
#pragma once

#include <Eigen/Core>

#include "core/content_store.h"
#include "model/system.h"
#include "solve/dof_partition.h"
#include "solve/modes.h"
#include "solve/reduced_model.h"

namespace nvh {

struct ReducedBasis {
  Eigen::MatrixXd v;                               // free DOFs x m, V^T M V = I
  Eigen::MatrixXd kr, er, cr;                      // V^T K V, V^T K_eta V, V^T C V (symmetric)
  Eigen::MatrixXd k_cf_v, e_cf_v, c_cf_v, m_cf_v;  // fixed rows of the full K, K_eta, C, M times V
  bool viscous = false;                            // the system has viscous dampers
  int residuals = 0;
};

ReducedBasis BuildReducedBasis(const StructuralSystem& system, const DofPartition& dofs,
                               const ModalResult& modes, const ReductionOptions& options);

// BuildReducedBasis through `cache` (may be null), keyed by everything it reads: the system's
// K, K_eta, C, M, fixed DOFs, constraints and springs (real part at the modes' reference
// frequency), the modes' bits, the options (solve/modal_cache.cpp).
ReducedBasis CachedReducedBasis(ContentStore* cache, const StructuralSystem& system,
                                const DofPartition& dofs, const ModalResult& modes,
                                const ReductionOptions& options);

}  // namespace nvh
