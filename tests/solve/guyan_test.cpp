// Tests of Guyan condensation against closed forms (series springs, a cantilever's static
// deflection and first bending frequency), the full model (static solve, Rayleigh-Ritz bounds),
// a second method (the sparse overload against the dense one; the derivative against central
// differences) and its input errors.
#include "solve/guyan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/constants.h"
#include "core/error.h"

namespace nvh {
namespace solve_guyan_test {

double RelativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / b.norm();
}

// Eigenvalues of K x = lambda M x, ascending.
Eigen::VectorXd Eigenvalues(const Eigen::MatrixXd& k, const Eigen::MatrixXd& m) {
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(k, m, Eigen::EigenvaluesOnly);
  EXPECT_EQ(solver.info(), Eigen::Success);
  return solver.eigenvalues();
}

std::string InputErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

// Cantilever Euler-Bernoulli beam of Hermite elements (one length per element), node 0 clamped
// and removed: DOF 2i is the deflection w (m) of node i+1, DOF 2i+1 its rotation dw/dx (rad).
// Element matrices: K_e = EI/L^3 [12 6L -12 6L; 6L 4L^2 -6L 2L^2; ...], consistent mass
// M_e = rho A L/420 [156 22L 54 -13L; 22L 4L^2 13L -3L^2; ...]. Each entry is c L^p; with
// `derivative` the assembly returns d/dL of the element whose index is `derivative_element`.
struct Beam {
  Eigen::MatrixXd k, m;
};

Beam Assemble(const std::vector<double>& lengths, double ei, double rho_a, bool clamped,
              int derivative_element) {
  const int n = 2 * static_cast<int>(lengths.size()) + (clamped ? 0 : 2);
  Beam b{Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, n)};
  // Coefficient c and power p of the entries of the upper triangle, row-major.
  const double kc[4][4] = {{12, 6, -12, 6}, {6, 4, -6, 2}, {-12, -6, 12, -6}, {6, 2, -6, 4}};
  const int kp[4][4] = {{-3, -2, -3, -2}, {-2, -1, -2, -1}, {-3, -2, -3, -2}, {-2, -1, -2, -1}};
  const double mc[4][4] = {
      {156, 22, 54, -13}, {22, 4, 13, -3}, {54, 13, 156, -22}, {-13, -3, -22, 4}};
  const int mp[4][4] = {{1, 2, 1, 2}, {2, 3, 2, 3}, {1, 2, 1, 2}, {2, 3, 2, 3}};
  for (int e = 0; e < static_cast<int>(lengths.size()); ++e) {
    if (derivative_element >= 0 && e != derivative_element) continue;
    const double len = lengths[static_cast<size_t>(e)];
    const bool d = derivative_element >= 0;
    auto term = [&](double c, int p) {
      return d ? c * p * std::pow(len, p - 1) : c * std::pow(len, p);
    };
    const int base = 2 * e - (clamped ? 2 : 0);  // DOF of the element's first node (node e)
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) {
        const int r = base + i, c = base + j;
        if (r < 0 || c < 0) continue;
        b.k(r, c) += ei * term(kc[i][j], kp[i][j]);
        b.m(r, c) += rho_a / 420.0 * term(mc[i][j], mp[i][j]);
      }
    }
  }
  return b;
}

Beam Cantilever(const std::vector<double>& lengths, double ei, double rho_a,
                int derivative_element = -1) {
  return Assemble(lengths, ei, rho_a, true, derivative_element);
}

std::vector<int> Translations(int elements) {
  std::vector<int> t;
  for (int i = 0; i < elements; ++i) t.push_back(2 * i);
  return t;
}

// A coach-like beam: 20 m, EI = 2e9 N m^2, rho A = 2000 kg/m, ten 2 m elements.
constexpr double kLength = 20.0, kEi = 2e9, kRhoA = 2000.0;
constexpr int kElements = 10;

TEST(Guyan, MasslessSlavesAreExact) {
  // ground --k1-- x0 (massless) --k2-- x1 (m1) --k3-- x2 (massless) --k4-- x3 (m3)
  const double k1 = 3e5, k2 = 1e5, k3 = 2e5, k4 = 4e5, m1 = 50.0, m3 = 20.0;
  Eigen::MatrixXd k(4, 4), m = Eigen::MatrixXd::Zero(4, 4);
  k << k1 + k2, -k2, 0, 0, -k2, k2 + k3, -k3, 0, 0, -k3, k3 + k4, -k4, 0, 0, -k4, k4;
  m(1, 1) = m1;
  m(3, 3) = m3;
  const GuyanReduction r = GuyanReduce(k, m, {3, 1}, "chain");
  ASSERT_EQ(r.masters, (std::vector<int>{1, 3}));
  ASSERT_EQ(r.slaves, (std::vector<int>{0, 2}));
  // Springs in series: m1 grounded through ka, m1 and m3 joined by kb; closed-form roots of
  // m1 m3 L^2 - (m1 kb + m3 (ka + kb)) L + ka kb = 0.
  const double ka = k1 * k2 / (k1 + k2), kb = k3 * k4 / (k3 + k4);
  const double a = m1 * m3, b = -(m1 * kb + m3 * (ka + kb)), c = ka * kb;
  const double s = std::sqrt(b * b - 4 * a * c);
  const double l1 = (-b - s) / (2 * a), l2 = (-b + s) / (2 * a);
  const Eigen::VectorXd l = Eigenvalues(r.stiffness, r.mass);
  // A massless slave is in static equilibrium at every frequency, so Guyan is exact: rounding only
  // (1e-10 relative).
  EXPECT_NEAR(l[0], l1, 1e-10 * l1);
  EXPECT_NEAR(l[1], l2, 1e-10 * l2);
  // Static shape of the slaves: x0 = k2/(k1+k2) x1, x2 = (k3 x1 + k4 x3)/(k3+k4) (1e-14: a few
  // roundings of a 2x2 solve).
  EXPECT_NEAR(r.transform(0, 0), k2 / (k1 + k2), 1e-14);
  EXPECT_NEAR(r.transform(0, 1), 0.0, 1e-14);
  EXPECT_NEAR(r.transform(2, 0), k3 / (k3 + k4), 1e-14);
  EXPECT_NEAR(r.transform(2, 1), k4 / (k3 + k4), 1e-14);
  // No slave inertia: the consistent and the retained mass coincide (products with exact zeros).
  EXPECT_LT(RelativeError(r.mass, r.mass_retained), 1e-15);
  EXPECT_LT(RelativeError(r.stiffness, (Eigen::Matrix2d() << ka + kb, -kb, -kb, kb).finished()),
            1e-12);
}

TEST(Guyan, StaticCondensationIsExactForLoadsAtMasters) {
  const Beam beam = Cantilever(std::vector<double>(kElements, kLength / kElements), kEi, kRhoA);
  const GuyanReduction r = GuyanReduce(beam.k, beam.m, Translations(kElements), "cantilever");
  // Tip load P: Hermite elements are nodally exact for point loads (the exact deflection is cubic
  // between nodes), w(x) = P x^2 (3 L - x) / (6 EI). Loads at masters only: no slave load is
  // dropped, so the condensed solve is the full one. Tolerance 1e-9 relative: cond(K_R) ~ 1e5
  // times eps (~1e-11) for the solve, with margin, and the closed form is exact.
  const double p = 1e4;
  Eigen::VectorXd fm = Eigen::VectorXd::Zero(kElements);
  fm[kElements - 1] = p;
  const Eigen::VectorXd um = r.stiffness.ldlt().solve(fm);
  for (int i = 0; i < kElements; ++i) {
    const double x = (i + 1) * kLength / kElements;
    const double w = p * x * x * (3 * kLength - x) / (6 * kEi);
    EXPECT_NEAR(um[i], w, 1e-9 * std::abs(w)) << "node " << i + 1;
  }
  // Any load at the masters against the full solve K^-1 f (cond(K) ~ 1e5 with the rotations:
  // eps cond ~ 1e-11; 1e-8 relative leaves margin for both solves).
  Eigen::VectorXd f = Eigen::VectorXd::Zero(2 * kElements);
  for (int i = 0; i < kElements; ++i) fm[i] = 1e3 * std::sin(1.0 + i);
  for (int i = 0; i < kElements; ++i) f[2 * i] = fm[i];
  const Eigen::VectorXd u = beam.k.ldlt().solve(f);
  const Eigen::VectorXd ur = r.stiffness.ldlt().solve(fm);
  for (int i = 0; i < kElements; ++i) {
    EXPECT_NEAR(ur[i], u[2 * i], 1e-8 * u.cwiseAbs().maxCoeff()) << "node " << i + 1;
  }
  // Expanding gives the slaves' (rotations') static values too.
  EXPECT_LT(RelativeError(r.transform * ur, u), 1e-8);
}

TEST(Guyan, CantileverFrequenciesAreUpperBoundsAndTheShortcutIsNot) {
  const Beam beam = Cantilever(std::vector<double>(kElements, kLength / kElements), kEi, kRhoA);
  const GuyanReduction r = GuyanReduce(beam.k, beam.m, Translations(kElements), "cantilever");
  const Eigen::VectorXd full = Eigenvalues(beam.k, beam.m);
  const Eigen::VectorXd guyan = Eigenvalues(r.stiffness, r.mass);
  const Eigen::VectorXd shortcut = Eigenvalues(r.stiffness, r.mass_retained);
  // Rayleigh-Ritz on the columns of T: lambda_i(Guyan) >= lambda_i(full) for every i (Poincare
  // separation). Slack: a symmetric-definite eigensolver's absolute error, ~ eps lambda_max
  // (1e-14 = 45 eps).
  const double slack = 1e-14 * full.maxCoeff();
  for (int i = 0; i < kElements; ++i) {
    EXPECT_GE(guyan[i], full[i] - slack) << "mode " << i + 1;
  }
  // First bending frequency against the continuum, 1.8751^2 sqrt(EI / (rho A L^4)) / 2 pi.
  // Why 1 %: it is the accuracy a 10-element model is used for, and it bounds every error
  // present with wide margin: Hermite elements with consistent mass converge as h^4 (~1e-6 at
  // 2 m elements); condensing the rotations raises lambda_1 by ~ (w_1 / w_s)^2, w_s the slaves'
  // lowest frequency with all translations held (an element-scale rotation mode, w_s >> w_1,
  // ~1e-6 again); the rounded 1.8751 (for 1.87510407) lowers the closed form by 4e-6.
  const double f1 = std::sqrt(guyan[0]) / (2 * kPi);
  const double closed =
      1.8751 * 1.8751 * std::sqrt(kEi / (kRhoA * std::pow(kLength, 4))) / (2 * kPi);
  EXPECT_NEAR(f1, closed, 0.01 * closed);
  // The shortcut M_mm is the kinetic energy of the deflection interpolated with zero nodal slopes.
  // For a first-mode shape (one sign of slope and of curvature) that flat interpolant carries more
  // kinetic energy than the Hermite one: per element the difference is about -rho A L_e
  // (Delta_e^2 / 30 + c_e w_a / 3) (Delta_e the element's rise, c_e its bow below the chord),
  // both positive for a first mode; so with the same stiffness K_R the Rayleigh quotient drops:
  // shortcut f1 < Guyan f1.
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> modes(r.stiffness, r.mass);
  const Eigen::VectorXd x = modes.eigenvectors().col(0);
  EXPECT_GT(x.dot(r.mass_retained * x), x.dot(r.mass * x));
  EXPECT_LT(shortcut[0], guyan[0]);
  // That mass error is O(h^2) (~1e-3 in lambda at 2 m elements) while Guyan's error is O(h^4):
  // the shortcut falls below the full model, so it is no upper bound.
  EXPECT_LT(shortcut[0], full[0]);
}

TEST(Guyan, FreeFreeCoachBeamKeepsRigidModes) {
  // The user's case (a): a free-free 20 m coach body as 50 beam elements (102 DOFs), rotations
  // condensed, translations kept.
  constexpr int kCoachElements = 50;
  const Beam beam = Assemble(std::vector<double>(kCoachElements, kLength / kCoachElements), kEi,
                             kRhoA, false, -1);
  std::vector<int> masters;
  for (int i = 0; i <= kCoachElements; ++i) masters.push_back(2 * i);
  const GuyanReduction r = GuyanReduce(beam.k, beam.m, masters, "coach");
  ASSERT_EQ(r.stiffness.rows(), kCoachElements + 1);
  // Rigid heave and pitch need no force, so the slaves' static response to them is the rigid
  // motion itself: both lie in the span of T and K_R annihilates them. Tolerance: the rounding
  // of K_R's sums, a few eps ||K_R|| ||r|| (K_ss, the rotations with the translations held, is
  // diagonally dominant, cond ~ 4): 1e-10 relative.
  Eigen::VectorXd heave = Eigen::VectorXd::Ones(kCoachElements + 1), pitch(kCoachElements + 1);
  for (int i = 0; i <= kCoachElements; ++i) pitch[i] = i * kLength / kCoachElements - kLength / 2;
  EXPECT_LT((r.stiffness * heave).norm(), 1e-10 * r.stiffness.norm() * heave.norm());
  EXPECT_LT((r.stiffness * pitch).norm(), 1e-10 * r.stiffness.norm() * pitch.norm());
  // The slave rows of T reproduce the pitch rotation, 1 rad per rad, at every node (1e-10).
  const Eigen::VectorXd rotation = r.transform * pitch;
  for (int i = 0; i <= kCoachElements; ++i) {
    EXPECT_NEAR(rotation[2 * i + 1], 1.0, 1e-10) << "node " << i;
  }
  // First bending frequency, free-free: 4.7300^2 sqrt(EI / (rho A L^4)) / 2 pi (beta L =
  // 4.730041). 1 % as for the cantilever; with 0.4 m elements every error is smaller still.
  const Eigen::VectorXd l = Eigenvalues(r.stiffness, r.mass);
  const double f1 = std::sqrt(l[2]) / (2 * kPi);
  const double closed =
      4.7300 * 4.7300 * std::sqrt(kEi / (kRhoA * std::pow(kLength, 4))) / (2 * kPi);
  EXPECT_NEAR(f1, closed, 0.01 * closed);
  // The two rigid modes come out at zero: |lambda| below rounding, eps lambda_max (1e-13).
  EXPECT_LT(std::abs(l[0]), 1e-13 * l.maxCoeff());
  EXPECT_LT(std::abs(l[1]), 1e-13 * l.maxCoeff());
}

TEST(Guyan, DenseAndSparseOverloadsAgree) {
  const Beam beam = Cantilever(std::vector<double>(kElements, kLength / kElements), kEi, kRhoA);
  // A mixed master set: every other translation and the tip rotation.
  const std::vector<int> masters = {19, 0, 4, 8, 12, 16, 18};
  const GuyanReduction dense = GuyanReduce(beam.k, beam.m, masters, "dense");
  const Eigen::SparseMatrix<double> ks = beam.k.sparseView(), ms = beam.m.sparseView();
  const GuyanReduction sparse = GuyanReduce(ks, ms, masters, "sparse");
  ASSERT_EQ(sparse.masters, dense.masters);
  ASSERT_EQ(sparse.slaves, dense.slaves);
  // Two Cholesky factorisations of one K_ss (cond ~ 10) in different orders: rounding only,
  // 1e-10 relative.
  EXPECT_LT(RelativeError(sparse.transform, dense.transform), 1e-10);
  EXPECT_LT(RelativeError(sparse.stiffness, dense.stiffness), 1e-10);
  EXPECT_LT(RelativeError(sparse.mass, dense.mass), 1e-10);
  EXPECT_LT(RelativeError(sparse.mass_retained, dense.mass_retained), 1e-15);
  // Projection is linear: Rayleigh damping a K + b M reduces to a K_R + b M_R (1e-12: sums of
  // the same products in another order).
  const double a = 1e-4, b = 0.3;
  EXPECT_LT(RelativeError(ProjectGuyan(dense, a * beam.k + b * beam.m),
                          a * dense.stiffness + b * dense.mass),
            1e-12);
  // All DOFs masters: the identity reduction, exactly.
  std::vector<int> all(20);
  for (int i = 0; i < 20; ++i) all[static_cast<size_t>(i)] = 19 - i;
  const GuyanReduction id = GuyanReduce(ks, ms, all, "all");
  EXPECT_TRUE(id.slaves.empty());
  EXPECT_EQ(id.transform, Eigen::MatrixXd::Identity(20, 20));
  EXPECT_EQ(id.stiffness, beam.k);
  EXPECT_EQ(id.mass, beam.m);
}

TEST(Guyan, DerivativeMatchesCentralDifferences) {
  // p: the length of element 3 (of ten); K and M both depend on it.
  std::vector<double> lengths(kElements, kLength / kElements);
  const double p = 2.3;
  auto reduce = [&](double len) {
    lengths[3] = len;
    const Beam b = Cantilever(lengths, kEi, kRhoA);
    return GuyanReduce(b.k, b.m, Translations(kElements), "beam");
  };
  lengths[3] = p;
  const Beam beam = Cantilever(lengths, kEi, kRhoA);
  const Beam dbeam = Cantilever(lengths, kEi, kRhoA, 3);
  const GuyanReduction r = GuyanReduce(beam.k, beam.m, Translations(kElements), "beam");
  const GuyanDerivative d = DifferentiateGuyan(r, beam.k, beam.m, dbeam.k, dbeam.m);
  // Central step h = 1e-6 p: truncation ~ (h/p)^2 = 1e-12 relative, rounding ~ eps cond(K_ss) /
  // (h/p) ~ 1e-16 * 10 / 1e-6 = 1e-9 (more where entries of K_R cancel); tolerance 1e-6 relative
  // to the derivative.
  const double h = 1e-6 * p;
  const GuyanReduction plus = reduce(p + h), minus = reduce(p - h);
  const Eigen::MatrixXd dk_fd = (plus.stiffness - minus.stiffness) / (2 * h);
  const Eigen::MatrixXd dm_fd = (plus.mass - minus.mass) / (2 * h);
  EXPECT_LT(RelativeError(dk_fd, d.stiffness), 1e-6);
  EXPECT_LT(RelativeError(dm_fd, d.mass), 1e-6);
  // The slave-inertia terms matter: T^T dM T alone is not the derivative of M_R.
  EXPECT_GT(RelativeError(ProjectGuyan(r, dbeam.m), d.mass), 1e-3);
}

TEST(Guyan, RejectsBadMastersAndSizes) {
  const Beam beam = Cantilever(std::vector<double>(4, 1.0), 1.0, 1.0);
  const Eigen::MatrixXd& k = beam.k;
  const Eigen::MatrixXd& m = beam.m;
  const std::string empty = InputErrorOf([&] { GuyanReduce(k, m, {}, "beam"); });
  EXPECT_NE(empty.find("beam: "), std::string::npos) << empty;
  EXPECT_NE(empty.find("at least one master"), std::string::npos) << empty;
  const std::string twice = InputErrorOf([&] { GuyanReduce(k, m, {2, 4, 2}, "beam"); });
  EXPECT_NE(twice.find("DOF 2 is listed twice"), std::string::npos) << twice;
  const std::string high = InputErrorOf([&] { GuyanReduce(k, m, {0, 8}, "beam"); });
  EXPECT_NE(high.find("master 1 is DOF 8, outside the model's DOFs 0..7"), std::string::npos)
      << high;
  const std::string low = InputErrorOf([&] { GuyanReduce(k, m, {-1}, "beam"); });
  EXPECT_NE(low.find("DOF -1"), std::string::npos) << low;
  const std::string size =
      InputErrorOf([&] { GuyanReduce(k, Eigen::MatrixXd(m.topLeftCorner(6, 6)), {0}, "beam"); });
  EXPECT_NE(size.find("K 8x8 and M 6x6"), std::string::npos) << size;
  const Eigen::SparseMatrix<double> ks = k.sparseView();
  const Eigen::SparseMatrix<double> ms6 = Eigen::MatrixXd(m.topLeftCorner(6, 6)).sparseView();
  const std::string sparse_size = InputErrorOf([&] { GuyanReduce(ks, ms6, {0}, "beam"); });
  EXPECT_NE(sparse_size.find("K 8x8 and M 6x6"), std::string::npos) << sparse_size;
  // Non-finite entries, dense and sparse (the sparse message names the entry).
  Eigen::MatrixXd knan = k;
  knan(3, 5) = knan(5, 3) = std::nan("");
  const std::string nan_dense = InputErrorOf([&] { GuyanReduce(knan, m, {0}, "beam"); });
  EXPECT_NE(nan_dense.find("non-finite"), std::string::npos) << nan_dense;
  const Eigen::SparseMatrix<double> knan_s = knan.sparseView(), ms = m.sparseView();
  const std::string nan_sparse = InputErrorOf([&] { GuyanReduce(knan_s, ms, {0}, "beam"); });
  EXPECT_NE(nan_sparse.find("non-finite stiffness at (5, 3)"), std::string::npos) << nan_sparse;
  // Only the upper triangle stored: rejected, not condensed wrongly.
  const Eigen::SparseMatrix<double> upper =
      Eigen::MatrixXd(k.triangularView<Eigen::Upper>()).sparseView();
  const std::string triangle = InputErrorOf([&] { GuyanReduce(upper, ks, {0}, "beam"); });
  EXPECT_NE(triangle.find("stiffness matrix is not symmetric"), std::string::npos) << triangle;
  const std::string dense_triangle = InputErrorOf(
      [&] { GuyanReduce(k, Eigen::MatrixXd(m.triangularView<Eigen::Upper>()), {0}, "beam"); });
  EXPECT_NE(dense_triangle.find("mass matrix is not symmetric"), std::string::npos)
      << dense_triangle;
  const GuyanReduction r = GuyanReduce(k, m, {0, 2, 4, 6}, "beam");
  const std::string project = InputErrorOf([&] { ProjectGuyan(r, Eigen::MatrixXd::Zero(4, 4)); });
  EXPECT_NE(project.find("4x4 matrix; the reduced model has 8 DOFs"), std::string::npos) << project;
}

TEST(Guyan, RejectsSlavesThatAreNotRestrainedByTheMasters) {
  // ground --k-- x0 --k-- x1,   x2 --k-- x3 floating: with x0 held, the pair x2-x3 is a rigid
  // mechanism of the slaves {1, 2, 3}.
  const double s = 1e3;
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(4, 4);
  k << 2 * s, -s, 0, 0, -s, s, 0, 0, 0, 0, s, -s, 0, 0, -s, s;
  const Eigen::MatrixXd m = Eigen::MatrixXd::Identity(4, 4);
  // Natural order: the pivots of K_ss are s, s, then s - s = 0 at the third slave, DOF 3.
  const std::string dense = InputErrorOf([&] { GuyanReduce(k, m, {0}, "bogie"); });
  EXPECT_NE(dense.find("bogie: slave DOF 3 is not restrained when the masters are held fixed"),
            std::string::npos)
      << dense;
  // CHOLMOD's order may eliminate x3 first; the zero pivot then falls on x2. Exact in floating
  // point (integer multiples of s), so the pivot is 0, not a rounding residue.
  const Eigen::SparseMatrix<double> ks = k.sparseView(), ms = m.sparseView();
  const std::string sparse = InputErrorOf([&] { GuyanReduce(ks, ms, {0}, "bogie"); });
  const bool names_pair = sparse.find("slave DOF 3 is not restrained") != std::string::npos ||
                          sparse.find("slave DOF 2 is not restrained") != std::string::npos;
  EXPECT_TRUE(names_pair) << sparse;
  // A free-free beam held at one translation only: the slaves keep its rigid rotation about that
  // node. Lengths that are not binary fractions, so rounding, not exact zeros, decides the sign
  // of the last pivot (CHOLMOD's stays positive on this model: the sparse overload's inverse
  // iteration is what finds it); both overloads must find the mechanism.
  const Beam free = Assemble({1.7, 2.3, 0.9, 3.1}, 2e9, 2000.0, false, -1);
  const Eigen::SparseMatrix<double> kf = free.k.sparseView(), mf = free.m.sparseView();
  for (const std::string& e : {InputErrorOf([&] { GuyanReduce(free.k, free.m, {0}, "free"); }),
                               InputErrorOf([&] { GuyanReduce(kf, mf, {0}, "free"); })}) {
    EXPECT_NE(e.find("free: slave DOF "), std::string::npos) << e;
    EXPECT_NE(e.find("is not restrained when the masters are held fixed"), std::string::npos) << e;
  }
  // Held at two translations it is restrained.
  EXPECT_NO_THROW(GuyanReduce(kf, mf, {0, 4}, "free"));
  // Holding x2 too removes the mechanism.
  EXPECT_NO_THROW(GuyanReduce(k, m, {0, 2}, "bogie"));
  // A DOF with no stiffness at all as a slave: pivot 0 on that DOF.
  Eigen::MatrixXd k0 = k;
  k0.row(1).setZero();
  k0.col(1).setZero();
  const std::string loose = InputErrorOf([&] { GuyanReduce(k0, m, {0, 2}, "bogie"); });
  EXPECT_NE(loose.find("slave DOF 1 is not restrained"), std::string::npos) << loose;
  // The derivative refactorises K_ss and reports the same way.
  const GuyanReduction r = GuyanReduce(k, m, {0, 2}, "bogie");
  const std::string deriv =
      InputErrorOf([&] { DifferentiateGuyan(r, k0, m, Eigen::MatrixXd::Zero(4, 4), m); });
  EXPECT_NE(deriv.find("slave DOF 1 is not restrained"), std::string::npos) << deriv;
}

}  // namespace solve_guyan_test
}  // namespace nvh
