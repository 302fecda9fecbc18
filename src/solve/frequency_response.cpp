#include "solve/frequency_response.h"

#include <cmath>
#include <string>

#include "core/constants.h"
#include "core/error.h"
#include "solve/response_internal.h"

namespace nvh {
namespace {}

std::vector<FrfResult> Sweep(const FrequencyResponseSolver& solver,
                             const std::vector<double>& frequencies_hz, const FrfRequest& request) {
  std::vector<FrfResult> out;
  out.reserve(frequencies_hz.size());
  for (double f : frequencies_hz) out.push_back(solver.Solve(f, request));
  return out;
}

std::vector<double> FrequencyGrid(double lo_hz, double hi_hz, double step_hz) {
  if (!(std::isfinite(lo_hz) && std::isfinite(hi_hz) && lo_hz >= 0 && hi_hz >= lo_hz)) {
    throw InputError("frequency grid", "0 <= lo <= hi, finite (got lo = " + std::to_string(lo_hz) +
                                           ", hi = " + std::to_string(hi_hz) + ")");
  }
  if (!(step_hz > 0) || !std::isfinite(step_hz)) {
    throw InputError("frequency grid: step",
                     "a positive step in Hz (got " + std::to_string(step_hz) + ")");
  }
  const double intervals = (hi_hz - lo_hz) / step_hz;
  if (intervals > 1e7) throw InputError("frequency grid", "at most 1e7 points");
  const long count = static_cast<long>(std::floor(intervals + 1e-9)) + 1;
  std::vector<double> f(static_cast<size_t>(count));
  for (long i = 0; i < count; ++i)
    f[static_cast<size_t>(i)] = lo_hz + static_cast<double>(i) * step_hz;
  return f;
}

Eigen::MatrixXcd Mobility(const Eigen::MatrixXcd& receptance, double frequency_hz) {
  return receptance * std::complex<double>(0, kTwoPi * frequency_hz);
}

Eigen::MatrixXcd Accelerance(const Eigen::MatrixXcd& receptance, double frequency_hz) {
  const double w = kTwoPi * frequency_hz;
  return receptance * (-w * w);
}

Eigen::MatrixXcd ForceTransmissibility(const Eigen::MatrixXcd& support_force,
                                       const Eigen::VectorXcd& applied_amplitude) {
  NVH_CHECK(applied_amplitude.size() == support_force.cols(), "one amplitude per load column");
  Eigen::MatrixXcd t = support_force;
  for (Eigen::Index j = 0; j < t.cols(); ++j) t.col(j) /= applied_amplitude[j];
  return t;
}

void ValidateRequest(const StructuralSystem& system, const DofPartition& dofs,
                     const FrfRequest& request) {
  const int n = system.dof_count;
  auto check_range = [n](int d, const char* what) {
    if (d < 0 || d >= n) {
      throw InputError(std::string("frequency response: ") + what + " " + std::to_string(d),
                       "a DOF within 0.." + std::to_string(n - 1));
    }
  };
  for (int d : request.input_dofs) check_range(d, "input DOF");
  for (int d : request.output_dofs) check_range(d, "output DOF");
  for (int d : request.support_dofs) {
    check_range(d, "support DOF");
    if (dofs.FixedIndex(d) < 0) {
      throw InputError("frequency response: support " + DescribeDof(system, d),
                       "a fixed DOF (support forces exist only where the system is constrained)");
    }
  }
  if (request.extra_loads.size() != 0 && request.extra_loads.rows() != n) {
    throw InputError("frequency response: extra_loads",
                     "dof_count = " + std::to_string(n) + " rows");
  }
  if (LoadCount(request) == 0) throw InputError("frequency response", "at least one load");
}

int LoadCount(const FrfRequest& request) {
  return static_cast<int>(request.input_dofs.size()) +
         (request.extra_loads.size() ? static_cast<int>(request.extra_loads.cols()) : 0);
}

Eigen::MatrixXcd LoadsAtSupports(const DofPartition& dofs, const FrfRequest& request) {
  const int nin = static_cast<int>(request.input_dofs.size());
  const Eigen::Index ns = static_cast<Eigen::Index>(request.support_dofs.size());
  Eigen::MatrixXcd f = Eigen::MatrixXcd::Zero(ns, LoadCount(request));
  if (ns == 0) return f;
  std::vector<int> support_row(static_cast<size_t>(dofs.fixed_count()), -1);
  for (size_t r = 0; r < request.support_dofs.size(); ++r)
    support_row[static_cast<size_t>(dofs.FixedIndex(request.support_dofs[r]))] =
        static_cast<int>(r);
  for (int j = 0; j < nin; ++j)
    for (const DofTerm& t : dofs.FixedRow(request.input_dofs[j]))
      if (support_row[static_cast<size_t>(t.index)] >= 0)
        f(support_row[static_cast<size_t>(t.index)], j) += t.value;
  if (request.extra_loads.size()) {
    const Eigen::MatrixXcd fixed = dofs.RestrictFixed(request.extra_loads);
    for (Eigen::Index c = 0; c < fixed.rows(); ++c)
      if (support_row[static_cast<size_t>(c)] >= 0)
        f.row(support_row[static_cast<size_t>(c)]).tail(request.extra_loads.cols()) = fixed.row(c);
  }
  return f;
}

void CheckFinite(const StructuralSystem& system, const FrfRequest& request, const FrfResult& result,
                 const std::string& solver) {
  auto check = [&](const Eigen::MatrixXcd& m, const std::vector<int>& rows, const char* what) {
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
      if (!m.row(i).allFinite()) {
        throw SolveError(
            solver + " at " + std::to_string(result.frequency_hz) + " Hz: " + what + " at " +
            DescribeDof(system, rows[static_cast<size_t>(i)]) +
            " is not finite; check for a singular or non-finite model near this frequency");
      }
    }
  };
  check(result.receptance, request.output_dofs, "the response");
  check(result.support_force, request.support_dofs, "the support force");
}

}  // namespace nvh
