#include "solve/direct_response.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/constants.h"
#include "core/error.h"
#include "solve/dof_partition.h"
#include "solve/response_internal.h"
#include "solve/sparse_factor.h"

namespace nvh {
namespace {

// Position of entry (row, col) in a compressed matrix's value array.
int EntryIndex(const SparseMatrixR& a, int row, int col) {
  const int* begin = a.innerIndexPtr() + a.outerIndexPtr()[col];
  const int* end = a.innerIndexPtr() + a.outerIndexPtr()[col + 1];
  const int* it = std::lower_bound(begin, end, row);
  NVH_CHECK(it != end && *it == row, "spring entry missing from the pattern");
  return static_cast<int>(it - a.innerIndexPtr());
}

}  // namespace

struct DirectResponse::Impl {
  const StructuralSystem& system;
  DofPartition dofs;
  SparseMatrixR k, keta, c, m;              // free block, all on one union pattern
  SparseMatrixR k_cf, keta_cf, c_cf, m_cf;  // fixed rows, free columns
  mutable ComplexLu lu;

  explicit Impl(const StructuralSystem& s) : system(s), dofs(s) {
    std::vector<Eigen::Triplet<double>> t;
    for (const SpringEntry& e : dofs.FreeEntries(SpringEntries(system, 0.0)))
      t.emplace_back(e.row, e.col, 0.0);
    SparseMatrixR pattern(dofs.free_count(), dofs.free_count());
    pattern.setFromTriplets(t.begin(), t.end());
    const SparseMatrixR kf = dofs.FreeBlock(system.stiffness);
    const SparseMatrixR ef = dofs.FreeBlock(system.damping_stiffness);
    const SparseMatrixR mf = dofs.FreeBlock(system.mass);
    const SparseMatrixR cf = dofs.FreeBlock(system.viscous_damping);
    pattern = pattern + 0.0 * kf + 0.0 * ef + 0.0 * mf + 0.0 * cf;
    k = pattern + kf;
    keta = pattern + ef;
    c = pattern + cf;
    m = pattern + mf;
    for (SparseMatrixR* a : {&k, &keta, &c, &m}) a->makeCompressed();
    k_cf = dofs.FixedFreeBlock(system.stiffness);
    keta_cf = dofs.FixedFreeBlock(system.damping_stiffness);
    c_cf = dofs.FixedFreeBlock(system.viscous_damping);
    m_cf = dofs.FixedFreeBlock(system.mass);
  }

  SparseMatrixC Dynamic(double w, const std::vector<SpringEntry>& springs) const {
    SparseMatrixC d = k.cast<std::complex<double>>();
    const Eigen::Index nz = d.nonZeros();
    auto dv = Eigen::Map<Eigen::VectorXcd>(d.valuePtr(), nz);
    dv.real() -= w * w * Eigen::Map<const Eigen::VectorXd>(m.valuePtr(), nz);
    dv.imag() = Eigen::Map<const Eigen::VectorXd>(keta.valuePtr(), nz) +
                w * Eigen::Map<const Eigen::VectorXd>(c.valuePtr(), nz);
    for (const SpringEntry& e : dofs.FreeEntries(springs))
      d.valuePtr()[EntryIndex(k, e.row, e.col)] += e.value;
    return d;
  }
};

DirectResponse::DirectResponse(const StructuralSystem& system)
    : impl_(std::make_unique<Impl>(system)) {}
DirectResponse::~DirectResponse() = default;

FrfResult DirectResponse::Solve(double frequency_hz, const FrfRequest& request) const {
  const Impl& s = *impl_;
  ValidateRequest(s.system, s.dofs, request);
  if (!(frequency_hz >= 0) || !std::isfinite(frequency_hz)) {
    throw InputError("direct response: frequency", "a finite frequency >= 0 Hz");
  }
  const double w = kTwoPi * frequency_hz;
  const std::vector<SpringEntry> springs = SpringEntries(s.system, frequency_hz);
  const ComplexLu::Status st = s.lu.Factor(s.Dynamic(w, springs));
  if (!st.ok || st.rcond < kSingularRcond) {
    throw SolveError("direct response at " + std::to_string(frequency_hz) +
                     " Hz: the dynamic stiffness of the free DOFs is singular (pivot ratio " +
                     std::to_string(st.rcond) +
                     "); check for an unsupported rigid-body motion "
                     "(missing fixed points or connections) or DOFs without stiffness");
  }
  const int nl = LoadCount(request);
  const int nin = static_cast<int>(request.input_dofs.size());
  FrfResult out;
  out.frequency_hz = frequency_hz;
  out.receptance.resize(static_cast<Eigen::Index>(request.output_dofs.size()), nl);
  out.support_force = LoadsAtSupports(s.dofs, request);
  const Eigen::MatrixXcd extra =
      request.extra_loads.size() ? s.dofs.Restrict(request.extra_loads) : Eigen::MatrixXcd();
  const std::vector<SpringEntry> springs_cf =
      request.support_dofs.empty() ? std::vector<SpringEntry>{} : s.dofs.FixedFreeEntries(springs);
  for (int j = 0; j < nl; ++j) {
    Eigen::VectorXcd f = Eigen::VectorXcd::Zero(s.dofs.free_count());
    if (j < nin) {
      for (const DofTerm& t : s.dofs.FreeRow(request.input_dofs[j])) f[t.index] += t.value;
    } else {
      f = extra.col(j - nin);
    }
    const Eigen::VectorXcd u = s.lu.Solve(f);
    for (size_t r = 0; r < request.output_dofs.size(); ++r) {
      std::complex<double> v = 0.0;
      for (const DofTerm& t : s.dofs.FreeRow(request.output_dofs[r])) v += t.value * u[t.index];
      out.receptance(static_cast<Eigen::Index>(r), j) = v;
    }
    if (request.support_dofs.empty()) continue;
    // F^T D T u with the full fixed-free rows, springs included.
    Eigen::VectorXcd dcf_u = s.k_cf * u - (w * w) * (s.m_cf * u);
    dcf_u += std::complex<double>(0, 1) * (s.keta_cf * u + w * (s.c_cf * u));
    for (const SpringEntry& e : springs_cf) dcf_u[e.row] += e.value * u[e.col];
    for (size_t r = 0; r < request.support_dofs.size(); ++r) {
      out.support_force(static_cast<Eigen::Index>(r), j) -=
          dcf_u[s.dofs.FixedIndex(request.support_dofs[r])];
    }
  }
  CheckFinite(s.system, request, out, "direct response");
  return out;
}

}  // namespace nvh
