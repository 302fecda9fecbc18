// The render benchmark of nvhreport-bench runs end to end on a small mesh.
#include "bench/render_bench.h"

#include <gtest/gtest.h>

#include "render/renderer.h"
#include "render/test_meshes.h"

namespace nvh::bench {
namespace bench_render_bench_test {

TEST(RenderBenchmark, RunsAndReportsEveryNumber) {
  // Not a timing test: only that the benchmark runs end to end and fills every field.
  const Mesh plate = test::FoldedPlate(4, 3);
  Renderer renderer;
  const RenderBenchmark b = BenchmarkRender(renderer, plate, 4, 320, 180);
  EXPECT_EQ(b.frames, 4);
  EXPECT_EQ(b.triangles, plate.triangles.size());
  for (double v :
       {b.ods_frames_per_s, b.ms_line_chart, b.ms_bar_chart, b.ms_stacked_bar_chart,
        b.ms_hatch_plot, b.ms_orbit_plot, b.ms_spectrogram, b.encode_ms, b.stills_encode_ms}) {
    EXPECT_GT(v, 0);
  }
  EXPECT_GT(b.webp_bytes, 100u);
  EXPECT_GT(b.stills_bytes, 100u);
}

}  // namespace bench_render_bench_test
}  // namespace nvh::bench
