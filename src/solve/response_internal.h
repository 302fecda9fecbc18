// Internal to the frequency-response solvers: request validation and result checks shared by
// direct_response.cpp and reduced_model.cpp.
#pragma once

#include <string>

#include "model/system.h"
#include "solve/dof_partition.h"
#include "solve/frequency_response.h"

namespace nvh {

// Below this reciprocal condition number (dense LU of a reduced or spring-sized system) or
// UMFPACK pivot ratio (sparse D(w)) a system is treated as singular: an unsupported rigid motion
// at w = 0 gives rounding noise (~1e-16 of the largest pivot), while the stiffness ratios of real
// FE models (rotations against translations) stay well above it.
inline constexpr double kSingularRcond = 1e-14;

// Throws InputError for DOFs out of range, support DOFs that are not fixed, bad load shapes.
void ValidateRequest(const StructuralSystem& system, const DofPartition& dofs,
                     const FrfRequest& request);

int LoadCount(const FrfRequest& request);

// The part of the loads that passes straight to the supports (support_dofs x loads), F^T f at
// the support rows: loads applied at a support DOF, or at a rigid-link slave of one.
Eigen::MatrixXcd LoadsAtSupports(const DofPartition& dofs, const FrfRequest& request);

// SolveError naming the frequency and the first DOF whose result is not finite.
void CheckFinite(const StructuralSystem& system, const FrfRequest& request, const FrfResult& result,
                 const std::string& solver);

}  // namespace nvh
