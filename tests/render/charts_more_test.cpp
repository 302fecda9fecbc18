// Hatch plot, orbit plot, spectrogram and stacked bars: goldens, "no data", bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/constants.h"
#include "core/error.h"
#include "render/charts.h"
#include "render/golden.h"
#include "render/renderer.h"

namespace nvh {
namespace render_charts_more_test {

Renderer& R() {
  static Renderer renderer;
  return renderer;
}

size_t Count(const Image& img, int x0, int y0, int x1, int y1, auto pred) {
  size_t n = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) n += pred(img.Pixel(x, y)) ? 1 : 0;
  }
  return n;
}

bool NotWhite(const std::uint8_t* p) {
  return p[0] != 255 || p[1] != 255 || p[2] != 255;
}

HatchPlot SampleHatch() {
  HatchPlot h;
  h.title = "Interior SPL over 6 speeds";
  h.y.label = "SPL (dB re 20 µPa)";
  for (int i = 0; i <= 120; ++i) h.frequencies_hz.push_back(20 * std::pow(10.0, i / 60.0));
  for (int c = 0; c < 6; ++c) {
    HatchCase hc;
    hc.name = "v" + std::to_string(c);
    for (double f : h.frequencies_hz)
      hc.levels.push_back(55 + 8 * std::sin(std::log(f) + 0.3 * c) + c);
    h.cases.push_back(hc);
  }
  return h;
}

OrbitPlot SampleOrbit() {
  OrbitPlot o;
  o.title = "Axlebox orbits at 95 Hz";
  for (int p = 0; p < 3; ++p) {
    OrbitTrack t;
    t.name = "point " + std::to_string(p + 1);
    for (int i = 0; i <= 72; ++i) {
      const double a = 2 * kPi * i / 72;
      t.positions.push_back({(20 - 5 * p) * 1e-6 * std::cos(a), 10e-6 * std::sin(a + p),
                             (5 + 4 * p) * 1e-6 * std::sin(2 * a)});
    }
    o.tracks.push_back(t);
  }
  return o;
}

Spectrogram SampleSpectrogram() {
  Spectrogram s;
  s.title = "Run-up";
  s.level_label = "Level (dB re 1e-6 m/s²)";
  for (int i = 0; i < 40; ++i) s.times_s.push_back(0.25 * i);
  for (int j = 0; j < 60; ++j) s.frequencies_hz.push_back(10.0 * (j + 1));
  for (double t : s.times_s) {
    s.levels_db.emplace_back();
    for (double f : s.frequencies_hz) {
      // An order line f = 50 t Hz over a 40 dB floor.
      s.levels_db.back().push_back(40 + 30 * std::exp(-std::pow((f - 50 * t) / 25, 2)));
    }
  }
  return s;
}

BarChart SampleStacked() {
  BarChart b;
  b.title = "Band contributions";
  b.y.label = "Share of energy (%)";
  b.stacked = true;
  for (int x = -10; x <= 0; ++x) b.band_centres_hz.push_back(1000 * std::pow(10.0, x / 10.0));
  const char* names[3] = {"path 1", "path 2", "path 3"};
  for (int k = 0; k < 3; ++k) {
    BarSeries s;
    s.name = names[k];
    for (size_t i = 0; i < b.band_centres_hz.size(); ++i) {
      const double w[3] = {50 + 3.0 * i, 30 - 2.0 * i, 20 - 1.0 * i};
      s.values.push_back(w[k]);  // the three shares add up to 100 % in every band
    }
    b.series.push_back(s);
  }
  return b;
}

TEST(ChartGolden, HatchPlot) {
  const Image img = R().RenderHatchPlot(SampleHatch(), 480, 270);
  test::ExpectMatchesGolden(img, "hatch_plot", R().RendererString(), R().VersionString());
}

TEST(ChartGolden, HatchPlotWithCases) {
  HatchPlot h = SampleHatch();
  h.show_cases = true;
  const Image img = R().RenderHatchPlot(h, 480, 270);
  test::ExpectMatchesGolden(img, "hatch_plot_cases", R().RendererString(), R().VersionString());
}

TEST(ChartGolden, OrbitPlot) {
  const Image img = R().RenderOrbitPlot(SampleOrbit(), 480, 270);
  test::ExpectMatchesGolden(img, "orbit_plot", R().RendererString(), R().VersionString());
}

TEST(ChartGolden, Spectrogram) {
  const Image img = R().RenderSpectrogram(SampleSpectrogram(), 480, 270);
  test::ExpectMatchesGolden(img, "spectrogram", R().RendererString(), R().VersionString());
}

TEST(ChartGolden, StackedBarChart) {
  const Image img = R().RenderBarChart(SampleStacked(), 480, 270);
  test::ExpectMatchesGolden(img, "stacked_bar_chart", R().RendererString(), R().VersionString());
}

TEST(StackedBars, StacksReachTheSumOfTheShares) {
  // Every band's shares add up to 100 %: all stacks end at the same pixel row, so the rows just
  // above the stacks hold no bar colour while the row at 95 % is full of it across the bands.
  // Same fixed axis and no legend in both, so the layouts are identical.
  BarChart stacked_chart = SampleStacked();
  stacked_chart.y.min = 0;
  stacked_chart.y.max = 120;
  for (auto& s : stacked_chart.series) s.name.clear();
  BarChart b = stacked_chart;
  b.series.resize(1);
  b.series[0].values.assign(b.band_centres_hz.size(), 100.0);
  b.series[0].has_colour = true;
  b.series[0].colour = {1, 0, 0, 1};
  b.series[0].name.clear();
  const Image one = R().RenderBarChart(b, 480, 270);
  const Image stacked = R().RenderBarChart(stacked_chart, 480, 270);
  // The single 100 % bar and the stack of three have the same top edge: compare non-white
  // pixel counts per row over the plot (rows differ only by colour, not by extent).
  for (int y = 20; y < 250; y += 5) {
    const size_t a = Count(one, 60, y, 470, y + 1, NotWhite),
                 c = Count(stacked, 60, y, 470, y + 1, NotWhite);
    // 4 px: antialiased bar edges where two stacked segments meet.
    EXPECT_NEAR(static_cast<double>(a), static_cast<double>(c), 4.0) << "row " << y;
  }
}

TEST(ChartsMore, DeterministicBytes) {
  EXPECT_EQ(R().RenderHatchPlot(SampleHatch(), 320, 200).rgba,
            R().RenderHatchPlot(SampleHatch(), 320, 200).rgba);
  EXPECT_EQ(R().RenderOrbitPlot(SampleOrbit(), 320, 200).rgba,
            R().RenderOrbitPlot(SampleOrbit(), 320, 200).rgba);
  EXPECT_EQ(R().RenderSpectrogram(SampleSpectrogram(), 320, 200).rgba,
            R().RenderSpectrogram(SampleSpectrogram(), 320, 200).rgba);
}

TEST(ChartsMore, NoDataFigures) {
  // Nothing drawable: the "no data" words in the middle, white corners, never a black image.
  auto check = [](const Image& img, const char* what) {
    EXPECT_GT(Count(img, 150, 130, 250, 170, NotWhite), 50u) << what;
    EXPECT_EQ(img.Pixel(2, 297)[0], 255) << what;
  };
  check(R().RenderHatchPlot(HatchPlot{}, 400, 300), "hatch");
  HatchPlot nan_hatch = SampleHatch();
  for (auto& c : nan_hatch.cases)
    c.levels.assign(c.levels.size(), std::numeric_limits<double>::quiet_NaN());
  check(R().RenderHatchPlot(nan_hatch, 400, 300), "hatch all NaN");
  check(R().RenderOrbitPlot(OrbitPlot{}, 400, 300), "orbit");
  check(R().RenderSpectrogram(Spectrogram{}, 400, 300), "spectrogram");
  BarChart stacked_empty;
  stacked_empty.stacked = true;
  check(R().RenderBarChart(stacked_empty, 400, 300), "stacked");
}

TEST(ChartsMore, BadInputIsAnInputError) {
  HatchPlot h = SampleHatch();
  h.cases[2].levels.pop_back();
  EXPECT_THROW(R().RenderHatchPlot(h, 400, 300), InputError);
  h = SampleHatch();
  h.x.min = 500;  // an empty fixed frequency range
  h.x.max = 500;
  EXPECT_THROW(R().RenderHatchPlot(h, 400, 300), InputError);
  Spectrogram s = SampleSpectrogram();
  s.levels_db[3].pop_back();
  EXPECT_THROW(R().RenderSpectrogram(s, 400, 300), InputError);
  s = SampleSpectrogram();
  std::swap(s.frequencies_hz[0], s.frequencies_hz[1]);  // not increasing
  EXPECT_THROW(R().RenderSpectrogram(s, 400, 300), InputError);
  s = SampleSpectrogram();
  s.y.min = 100;
  s.y.max = 100;
  EXPECT_THROW(R().RenderSpectrogram(s, 400, 300), InputError);
}

TEST(ChartsMore, SpectrogramOverlaysAreDrawnClippedAndChecked) {
  // A red line across the map from outside its left edge to outside its right edge: red pixels
  // appear inside the plot and nowhere in the left margin (it is clipped to the plot).
  Spectrogram s = SampleSpectrogram();
  LineSeries line;
  line.has_colour = true;
  line.colour = {1, 0, 0, 1};
  line.width_px = 3;
  line.x = {-5, 20};
  line.y = {300, 300};
  s.overlays = {line};
  auto red = [](const std::uint8_t* p) { return p[0] > 200 && p[1] < 60 && p[2] < 60; };
  const Image plain = R().RenderSpectrogram(SampleSpectrogram(), 640, 400);
  const Image drawn = R().RenderSpectrogram(s, 640, 400);
  EXPECT_EQ(Count(plain, 0, 0, 640, 400, red), 0u);
  EXPECT_GT(Count(drawn, 100, 0, 500, 400, red), 300u);  // about 3 px x the plot width
  EXPECT_EQ(Count(drawn, 0, 0, 40, 400, red), 0u);
  s.overlays[0].y.pop_back();
  EXPECT_THROW(R().RenderSpectrogram(s, 640, 400), InputError);
}

TEST(ChartsMore, ReadableAtTwiceTheSize) {
  // Fonts and lines scale with the figure: the ink fraction at 2560x1440 stays within 40 % of
  // the one at 1280x720 (fixed-pixel text would make it drop to about a quarter).
  auto ink = [](const Image& img) {
    return static_cast<double>(Count(img, 0, 0, img.width, img.height, NotWhite)) /
           (img.width * img.height);
  };
  const double a = ink(R().RenderHatchPlot(SampleHatch(), 1280, 720));
  const double b = ink(R().RenderHatchPlot(SampleHatch(), 2560, 1440));
  EXPECT_NEAR(b / a, 1.0, 0.4);
}

}  // namespace render_charts_more_test
}  // namespace nvh

#include "render/figure_data.h"

namespace nvh {
namespace render_charts_more_test {

TEST(FigureData, HatchCsvHasMinMaxDeltaPerFrequency) {
  // Two cases 50 and 56 dB at 100 Hz: min 50, max 56, delta 6; a NaN-only row stays empty.
  HatchPlot h;
  h.frequencies_hz = {100, 200};
  h.cases = {{"a", {50, NAN}}, {"b, wet", {56, NAN}}};
  EXPECT_EQ(HatchPlotCsv(h),
            "frequency_hz,min,max,delta_l,a,\"b, wet\"\n100,50,56,6,50,56\n200,,,,,\n");
}

TEST(FigureData, OrbitAndSpectrogramCsv) {
  OrbitPlot o;
  OrbitTrack t;
  t.name = "p";
  t.positions = {{1e-6, 0, -2.5e-6}};
  o.tracks = {t};
  EXPECT_EQ(OrbitPlotCsv(o),
            "# values: displacement, metres\ntrack,sample,x_m,y_m,z_m\np,0,1e-06,0,-2.5e-06\n");
  Spectrogram s;
  s.times_s = {0.5};
  s.frequencies_hz = {10, 20};
  s.levels_db = {{40, 41.25}};
  s.level_label.clear();
  EXPECT_EQ(SpectrogramCsv(s), "time_s,frequency_hz,level_db\n0.5,10,40\n0.5,20,41.25\n");
  // A map of other quantities names its own columns.
  s.x_column = "speed_m_per_s";
  s.y_column = "wavelength_m";
  EXPECT_EQ(SpectrogramCsv(s), "speed_m_per_s,wavelength_m,level_db\n0.5,10,40\n0.5,20,41.25\n");
}

}  // namespace render_charts_more_test
}  // namespace nvh
