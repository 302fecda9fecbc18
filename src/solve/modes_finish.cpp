#include "solve/modes_internal.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/constants.h"
#include "core/error.h"

namespace nvh {
namespace {

// A deterministic sign: the largest component (first one on ties) is positive.
void FixSign(Eigen::Ref<Eigen::VectorXd> v) {
  Eigen::Index at = 0;
  v.cwiseAbs().maxCoeff(&at);
  if (v[at] < 0) v = -v;
}

int CountRigid(const std::vector<double>& f, const ModalOptions& options) {
  double first_elastic = 0;
  for (double x : f) {
    if (x >= options.rigid_threshold_hz) {
      first_elastic = x;
      break;
    }
  }
  int count = 0;
  for (double x : f) {
    if (x < options.rigid_threshold_hz || x < options.rigid_relative * first_elastic) ++count;
  }
  return count;
}

}  // namespace

void SortPairs(EigenPairs& pairs) {
  const int n = static_cast<int>(pairs.values.size());
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return pairs.values[a] < pairs.values[b]; });
  EigenPairs sorted;
  sorted.values.resize(n);
  sorted.vectors.resize(pairs.vectors.rows(), n);
  for (int j = 0; j < n; ++j) {
    sorted.values[j] = pairs.values[order[j]];
    sorted.vectors.col(j) = pairs.vectors.col(order[j]);
  }
  pairs = std::move(sorted);
}

void AppendPairs(const EigenPairs& from, const std::vector<int>& columns, EigenPairs& to) {
  const Eigen::Index old = to.values.size();
  const Eigen::Index add = static_cast<Eigen::Index>(columns.size());
  to.values.conservativeResize(old + add);
  to.vectors.conservativeResize(from.vectors.rows(), old + add);
  for (Eigen::Index j = 0; j < add; ++j) {
    to.values[old + j] = from.values[columns[j]];
    to.vectors.col(old + j) = from.vectors.col(columns[j]);
  }
}

void FinishModes(const StructuralSystem& system, const DofPartition& dofs,
                 const SparseMatrixR& mass_free, EigenPairs& pairs, const ModalOptions& options,
                 ModalResult& result) {
  const int n = static_cast<int>(pairs.values.size());
  Eigen::MatrixXd q(dofs.free_count(), n);
  for (int j = 0; j < n; ++j) {
    Eigen::VectorXd v = pairs.vectors.col(j);
    const double generalized_mass = v.dot(mass_free * v);
    NVH_CHECK(generalized_mass > 0, "a computed mode has no kinetic energy");
    v /= std::sqrt(generalized_mass);
    FixSign(v);
    q.col(j) = v;
    result.eigenvalues.push_back(pairs.values[j]);
    result.frequencies_hz.push_back(std::sqrt(std::max(pairs.values[j], 0.0)) / kTwoPi);
  }
  pairs.vectors.resize(0, 0);
  result.shapes = dofs.Expand(q);  // slaves follow their masters: u = T q
  result.rigid_body_count = CountRigid(result.frequencies_hz, options);
  ComputeEffectiveMass(system, result);
}

ModalResult ModesUpTo(const ModalResult& modes, double max_frequency_hz) {
  const auto end =
      std::upper_bound(modes.frequencies_hz.begin(), modes.frequencies_hz.end(), max_frequency_hz);
  const int n = static_cast<int>(end - modes.frequencies_hz.begin());
  ModalResult r;
  r.eigenvalues.assign(modes.eigenvalues.begin(), modes.eigenvalues.begin() + n);
  r.frequencies_hz.assign(modes.frequencies_hz.begin(), end);
  r.shapes = modes.shapes.leftCols(n);
  r.rigid_body_count = std::min(modes.rigid_body_count, n);
  if (modes.effective_mass_fraction.rows() >= n)
    r.effective_mass_fraction = modes.effective_mass_fraction.topRows(n);
  r.has_rotational_fractions = modes.has_rotational_fractions;
  r.reference_frequency_hz = modes.reference_frequency_hz;
  r.lowest_shift = modes.lowest_shift;
  r.stats = modes.stats;
  return r;
}

Eigen::MatrixXd RigidBodyModes(const StructuralSystem& system, const Vec3& centre) {
  if (system.dof_count % 6 != 0) return {};
  const int nodes = system.dof_count / 6;
  const bool positions = static_cast<int>(system.node_positions.size()) == nodes;
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(system.dof_count, 6);
  for (int node = 0; node < nodes; ++node) {
    for (int j = 0; j < 3; ++j) t(6 * node + j, j) = 1.0;
    if (!positions) continue;
    const Vec3 r = system.node_positions[node] - centre;
    for (int j = 0; j < 3; ++j) {
      Vec3 axis;
      axis[j] = 1.0;
      const Vec3 u = Cross(axis, r);  // small rotation about axis j through the centre
      for (int c = 0; c < 3; ++c) t(6 * node + c, 3 + j) = u[c];
      t(6 * node + 3 + j, 3 + j) = 1.0;
    }
  }
  return t;
}

void ComputeEffectiveMass(const StructuralSystem& system, ModalResult& result) {
  const Eigen::Index modes = result.shapes.cols();
  result.effective_mass_fraction = Eigen::MatrixXd::Zero(modes, 6);
  result.has_rotational_fractions = false;
  if (system.dof_count % 6 != 0 || modes == 0) return;
  const int nodes = system.dof_count / 6;
  result.has_rotational_fractions = static_cast<int>(system.node_positions.size()) == nodes;
  // Centre of mass from the translational mass: m_j c_j = t_j^T M x_j (x_j: coordinate j in u_j).
  Vec3 centre;
  if (result.has_rotational_fractions) {
    const Eigen::MatrixXd t0 = RigidBodyModes(system, Vec3{});
    for (int j = 0; j < 3; ++j) {
      Eigen::VectorXd coordinate = Eigen::VectorXd::Zero(system.dof_count);
      for (int node = 0; node < nodes; ++node)
        coordinate[6 * node + j] = system.node_positions[node][j];
      const double m = t0.col(j).dot(system.mass * t0.col(j));
      if (m > 0) centre[j] = t0.col(j).dot(system.mass * coordinate) / m;
    }
  }
  Eigen::MatrixXd t = RigidBodyModes(system, centre);
  for (int d : system.fixed_dofs) t.row(d).setZero();  // rigid motion of the free DOFs only
  const Eigen::MatrixXd mt = system.mass * t;
  const Eigen::MatrixXd gamma = result.shapes.transpose() * mt;  // participation factors
  const int directions = result.has_rotational_fractions ? 6 : 3;
  for (int j = 0; j < directions; ++j) {
    const double total = t.col(j).dot(mt.col(j));
    if (total > 0) result.effective_mass_fraction.col(j) = gamma.col(j).array().square() / total;
  }
}

}  // namespace nvh
