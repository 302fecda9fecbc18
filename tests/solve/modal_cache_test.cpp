// Modes kept between runs (solve/modal_cache.h): the key follows every input the modes depend on
// and no other, the bytes round-trip bit for bit, a cached solve equals a fresh one, and a
// scenario's shared modes come from the store on the second run.
#include "solve/modal_cache.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>

#include "analysis/mode_source.h"
#include "solve/reduced_model.h"
#include "test_systems.h"

namespace nvh {
namespace solve_modal_cache_test {

namespace fs = std::filesystem;
using cd = std::complex<double>;

fs::path FreshDir(const std::string& name) {
  const fs::path dir = fs::path(NVH_TEST_OUTPUT_DIR) / "modal_cache" / name;
  fs::remove_all(dir);
  return dir;
}

// A free-free truss (rigid-body modes included) with one frequency-dependent mount to ground.
StructuralSystem Model() {
  StructuralSystem s = test::Truss(3, 2, 2, 0.5, 2e6, 1.5);
  s.fd_springs.push_back({"mount", 0, -1, std::make_shared<ConstantStiffness>(1e5, 0.1)});
  return s;
}

ModalOptions Options() {
  ModalOptions o;
  o.max_frequency_hz = 400;
  o.dense_threshold = 0;  // the Lanczos path, as on the real models
  o.slice_size = 8;
  return o;
}

bool SameBits(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<size_t>(a.size())) == 0;
}

bool SameModes(const ModalResult& a, const ModalResult& b) {
  return a.eigenvalues == b.eigenvalues && a.frequencies_hz == b.frequencies_hz &&
         SameBits(a.shapes, b.shapes) && a.rigid_body_count == b.rigid_body_count &&
         SameBits(a.effective_mass_fraction, b.effective_mass_fraction) &&
         a.has_rotational_fractions == b.has_rotational_fractions &&
         a.reference_frequency_hz == b.reference_frequency_hz && a.lowest_shift == b.lowest_shift &&
         a.stats.slices == b.stats.slices && a.stats.factorisations == b.stats.factorisations;
}

TEST(ModalCache, KeyFollowsEveryInputTheModesDependOn) {
  const StructuralSystem base = Model();
  const ModalOptions o = Options();
  const std::string k0 = ModalCacheKey(base, o);
  EXPECT_EQ(k0, ModalCacheKey(Model(), o)) << "the same inputs must give the same key";

  auto changed = [&](auto edit) {
    StructuralSystem s = Model();
    ModalOptions oo = Options();
    edit(s, oo);
    return ModalCacheKey(s, oo);
  };
  EXPECT_NE(k0, changed([](StructuralSystem& s, ModalOptions&) {
              s.stiffness.coeffRef(3, 3) *=
                  1 + 1e-15;  // one ulp-scale change of one stiffness entry
            }));
  EXPECT_NE(k0, changed([](StructuralSystem& s, ModalOptions&) { s.mass.coeffRef(0, 0) += 1; }));
  EXPECT_NE(k0, changed([](StructuralSystem& s, ModalOptions&) { s.fixed_dofs.push_back(5); }));
  EXPECT_NE(k0, changed([](StructuralSystem& s, ModalOptions&) {
              s.fd_springs[0].law = std::make_shared<ConstantStiffness>(1.1e5, 0.1);
            }));
  EXPECT_NE(k0, changed([](StructuralSystem& s, ModalOptions&) { s.fd_springs[0].dof1 = 1; }));
  EXPECT_NE(k0, changed([](StructuralSystem& s, ModalOptions&) {
              s.constraints.push_back({7, {{4, 1.0}}});
            }));
  EXPECT_NE(k0, changed([](StructuralSystem&, ModalOptions& oo) { oo.max_frequency_hz = 401; }));
  EXPECT_NE(k0, changed([](StructuralSystem&, ModalOptions& oo) { oo.tolerance = 1e-9; }));
  EXPECT_NE(k0, changed([](StructuralSystem&, ModalOptions& oo) { oo.slice_size = 9; }));
  EXPECT_NE(k0, changed([](StructuralSystem&, ModalOptions& oo) { oo.reference_frequency_hz = 1; }))
      << "the key covers the reference frequency itself, not only the spring values there";
  // What real modes do not depend on leaves the key alone: the hysteretic damping (only its
  // imaginary part), the spring's loss factor, the owners' names.
  EXPECT_EQ(k0, changed([](StructuralSystem& s, ModalOptions&) {
              s.damping_stiffness = 0.05 * s.stiffness;
            }));
  EXPECT_EQ(k0, changed([](StructuralSystem& s, ModalOptions&) {
              s.fd_springs[0].law = std::make_shared<ConstantStiffness>(1e5, 0.3);
            }));
  EXPECT_EQ(k0, changed([](StructuralSystem& s, ModalOptions&) { s.dof_owner = {"frame"}; }));
}

TEST(ModalCache, BytesRoundTripAndForeignBytesAreRefused) {
  const ModalResult m = ComputeModes(Model(), Options());
  ASSERT_GT(m.frequencies_hz.size(), 6u);
  const std::string bytes = SerializeModes(m);
  const auto back = DeserializeModes(bytes);
  ASSERT_TRUE(back);
  EXPECT_TRUE(SameModes(m, *back));
  EXPECT_FALSE(DeserializeModes(bytes.substr(0, bytes.size() - 1)));
  EXPECT_FALSE(DeserializeModes(bytes + "x"));
  std::string other_version = bytes;
  other_version[0] ^= 1;
  EXPECT_FALSE(DeserializeModes(other_version));
  EXPECT_FALSE(DeserializeModes(""));
}

TEST(ModalCache, CachedSolveEqualsFreshSolveAndCorruptionRecomputes) {
  const fs::path dir = FreshDir("cached_solve");
  ContentStore store(dir, 64 << 20);
  const StructuralSystem s = Model();
  const ModalOptions o = Options();
  const ModalResult fresh = ComputeModes(s, o);
  bool hit = true;
  const ModalResult first = CachedModes(&store, s, o, &hit);
  EXPECT_FALSE(hit);
  EXPECT_TRUE(SameModes(fresh, first));
  const ModalResult second = CachedModes(&store, s, o, &hit);
  EXPECT_TRUE(hit);
  EXPECT_TRUE(SameModes(fresh, second));

  // Damage the entry: the checksum catches it, the modes are solved again and equal.
  const std::string key = ModalCacheKey(s, o);
  const fs::path file = dir / key.substr(0, 2) / (key + ".nvhc");
  ASSERT_TRUE(fs::exists(file));
  {
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(fs::file_size(file) / 2));
    f.put('\x5a');
  }
  const ModalResult third = CachedModes(&store, s, o, &hit);
  EXPECT_FALSE(hit);
  EXPECT_EQ(store.stats().corrupt, 1);
  EXPECT_TRUE(SameModes(fresh, third));
  EXPECT_TRUE(CachedModes(&store, s, o, &hit).eigenvalues == fresh.eigenvalues);
  EXPECT_TRUE(hit);
}

TEST(ModalCache, SecondRunTakesSharedModesFromTheStore) {
  const fs::path dir = FreshDir("shared");
  ContentStore store(dir, 64 << 20);
  const StructuralSystem s = Model();
  ModalOptions low = Options(), high = Options();
  low.max_frequency_hz = 150;
  high.max_frequency_hz = 400;
  std::shared_ptr<const ModalResult> cold_low, cold_high;
  {  // run 1: two analyses of one model, one solve (the union), written to the store
    SharedModes run(&store);
    run.Expect("truss", low);
    run.Expect("truss", high);
    run.Bind("truss", s);
    cold_low = run.Modes(s, low);
    cold_high = run.Modes(s, high);
    EXPECT_EQ(run.solves(), 1);
    EXPECT_EQ(run.cache_hits(), 0);
  }
  {  // run 2, same inputs: no eigen solve, the same bits
    SharedModes run(&store);
    run.Expect("truss", low);
    run.Expect("truss", high);
    run.Bind("truss", s);
    EXPECT_TRUE(SameModes(*cold_low, *run.Modes(s, low)));
    EXPECT_TRUE(SameModes(*cold_high, *run.Modes(s, high)));
    EXPECT_EQ(run.solves(), 0);
    EXPECT_EQ(run.cache_hits(), 1);
  }
  {  // without a store every run solves
    SharedModes run;
    run.Bind("truss", s);
    run.Modes(s, high);
    EXPECT_EQ(run.solves(), 1);
  }
}

TEST(ModalCache, ReducedBasisFromTheStoreGivesTheSameResponse) {
  const fs::path dir = FreshDir("reduced");
  ContentStore store(dir, 64 << 20);
  StructuralSystem s = Model();
  s.damping_stiffness = 0.02 * s.stiffness;  // hysteretic damping: K_eta is projected too
  const ModalResult modes = ComputeModes(s, Options());
  ReductionOptions ro;
  ro.load_dofs = {6 * 5 + 2};
  FrfRequest req;
  req.input_dofs = {6 * 5 + 2};
  req.output_dofs = {6 * 5 + 2, 6 * 11 + 0, 0};
  const ReducedModel plain(s, modes, ro);
  const ReducedModel cold(s, modes, ro, &store);
  EXPECT_EQ(store.stats().writes, 1);
  const ReducedModel warm(s, modes, ro, &store);
  EXPECT_EQ(store.stats().hits, 1);
  EXPECT_EQ(warm.basis_size(), plain.basis_size());
  EXPECT_EQ(warm.residual_count(), plain.residual_count());
  EXPECT_GT(plain.residual_count(), 0);
  for (double f : {5.0, 37.0, 250.0}) {  // not 0 Hz: the truss is free but for one mount
    const FrfResult a = plain.Solve(f, req), b = cold.Solve(f, req), c = warm.Solve(f, req);
    ASSERT_EQ(a.receptance.size(), 3);
    EXPECT_EQ(std::memcmp(a.receptance.data(), c.receptance.data(), sizeof(cd) * 3), 0) << f;
    EXPECT_EQ(std::memcmp(a.receptance.data(), b.receptance.data(), sizeof(cd) * 3), 0) << f;
  }
  // Other options, another entry: a different load DOF is not served the first basis.
  ro.load_dofs = {6 * 7 + 1};
  const ReducedModel other(s, modes, ro, &store);
  EXPECT_EQ(store.stats().hits, 1);
  EXPECT_EQ(store.stats().writes, 2);
}

}  // namespace solve_modal_cache_test
}  // namespace nvh
