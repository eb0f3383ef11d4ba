// The figures library of the action games (thesis §7.1): the cells of the
// region maps (cell_rect / cell_at), the bar chart of Fig. 7.1 and the region
// maps of Figs. 7.2–7.4, rendered to pixels and written as PNG files.
#include "kicker/env/games/plots.h"

#include "../world/world_test_util.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace kicker {
namespace {

namespace fs = std::filesystem;

const TableConfig& table() {
  static const TableConfig t =
      TableConfig::load(fs::path(KICKER_SOURCE_DIR) / "configs" / "table.json");
  return t;
}

using test::ScratchDir;

std::vector<std::string> entries_of(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  return names;
}

struct PngHeader {
  bool signature_ok = false;
  bool ihdr_ok = false;
  std::uint32_t width = 0, height = 0;
};

// the PNG signature and the IHDR chunk's size, read from the file's bytes
PngHeader png_header(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::vector<unsigned char> b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  PngHeader h;
  if (b.size() < 24) return h;
  const std::array<unsigned char, 8> sig = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  h.signature_ok = std::equal(sig.begin(), sig.end(), b.begin());
  h.ihdr_ok = b[12] == 'I' && b[13] == 'H' && b[14] == 'D' && b[15] == 'R';
  auto be32 = [&](std::size_t i) {
    return static_cast<std::uint32_t>(b[i]) << 24 | static_cast<std::uint32_t>(b[i + 1]) << 16 |
           static_cast<std::uint32_t>(b[i + 2]) << 8 | static_cast<std::uint32_t>(b[i + 3]);
  };
  h.width = be32(16);
  h.height = be32(20);
  return h;
}

std::array<std::uint8_t, 3> pixel(const Image& img, int x, int y) {
  std::size_t i = (static_cast<std::size_t>(y) * img.width + x) * 3;
  return {img.rgb[i], img.rgb[i + 1], img.rgb[i + 2]};
}

int count_colour(const Image& img, const std::array<std::uint8_t, 3>& c, int x0 = 0, int x1 = -1) {
  if (x1 < 0) x1 = img.width;
  int n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = x0; x < x1; ++x)
      if (pixel(img, x, y) == c) ++n;
  return n;
}

// the longest unbroken vertical run of colour c in any column of [x0, x1):
// the height of the tallest bar of that colour (a legend swatch is short)
int tallest_column(const Image& img, const std::array<std::uint8_t, 3>& c, int x0, int x1) {
  int best = 0;
  for (int x = x0; x < x1; ++x) {
    int run = 0;
    for (int y = 0; y < img.height; ++y) {
      run = pixel(img, x, y) == c ? run + 1 : 0;
      best = std::max(best, run);
    }
  }
  return best;
}

template <class F>
std::string runtime_error_of(F&& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  } catch (...) {
    ADD_FAILURE() << "expected a std::runtime_error, got another exception";
    return "";
  }
  ADD_FAILURE() << "expected a std::runtime_error, nothing was thrown";
  return "";
}

BarChart two_bars(double a, double b) {
  BarChart c;
  c.title = "two bars";
  c.x_label = "class";
  c.y_label = "rate";
  c.bars = {{"a", a, "", std::nullopt}, {"b", b, "", std::nullopt}};
  return c;
}

RegionMap sample_map() {
  RegionMap m;
  m.title = "(a) reached regions";
  m.highlight = RegionCell{RodRole::Defender, Region::Left1, Band::PositiveLock};
  m.cells = {{{RodRole::Defender, Region::Left0, Band::PositiveLock}, 0.9, "0.90"},
             {{RodRole::Defender, Region::Middle, Band::Kickable}, 0.3, "0.30"},
             {{RodRole::Goalkeeper, Region::Right0, Band::NegativeLock}, 0.05, "0.05"}};
  return m;
}

// ---- cells -------------------------------------------------------------------------

TEST(PlotsCells, ThereAre54CellsGoalkeeperNineOthersFifteen) {
  std::vector<RegionCell> cells = all_cells();
  EXPECT_EQ(cells.size(), 54u);
  std::array<int, kRodsPerTeam> per_rod{};
  for (const RegionCell& c : cells) ++per_rod[static_cast<std::size_t>(c.rod)];
  EXPECT_EQ(per_rod[0], 9);
  EXPECT_EQ(per_rod[1], 15);
  EXPECT_EQ(per_rod[2], 15);
  EXPECT_EQ(per_rod[3], 15);
  for (std::size_t i = 0; i < cells.size(); ++i)
    for (std::size_t j = i + 1; j < cells.size(); ++j)
      EXPECT_FALSE(cells[i] == cells[j]) << cell_name(cells[i]) << " twice";
}

TEST(PlotsCells, CentreOfEveryCellRectMapsBackToThatCell) {
  const TableConfig& t = table();
  for (const RegionCell& c : all_cells()) {
    Rect r = cell_rect(t, c);
    EXPECT_LT(r.x0, r.x1) << cell_name(c);
    EXPECT_LT(r.y0, r.y1) << cell_name(c);
    std::optional<RegionCell> back = cell_at(t, {0.5 * (r.x0 + r.x1), 0.5 * (r.y0 + r.y1)});
    ASSERT_TRUE(back.has_value()) << cell_name(c);
    EXPECT_EQ(*back, c) << cell_name(c) << " came back as " << cell_name(*back);
  }
}

TEST(PlotsCells, RectsHaveTheBoundsOfFig53AndTheBands) {
  const TableConfig& t = table();
  constexpr double kTol = 1e-12;
  const double k = t.bands.kickable, o = t.bands.lock_outer;
  Rect r = cell_rect(t, {RodRole::Defender, Region::Right1, Band::Kickable});
  EXPECT_NEAR(r.x0, -0.375 - k, kTol);
  EXPECT_NEAR(r.x1, -0.375 + k, kTol);
  EXPECT_NEAR(r.y0, -0.340, kTol);
  EXPECT_NEAR(r.y1, -0.204, kTol);
  r = cell_rect(t, {RodRole::Midfield, Region::Middle, Band::NegativeLock});
  EXPECT_NEAR(r.x0, -0.075 - o, kTol);
  EXPECT_NEAR(r.x1, -0.075 - k, kTol);
  EXPECT_NEAR(r.y0, -0.068, kTol);
  EXPECT_NEAR(r.y1, 0.068, kTol);
  r = cell_rect(t, {RodRole::Attacker, Region::Left0, Band::PositiveLock});
  EXPECT_NEAR(r.x0, 0.225 + k, kTol);
  EXPECT_NEAR(r.x1, 0.225 + o, kTol);
  EXPECT_NEAR(r.y0, 0.068, kTol);
  EXPECT_NEAR(r.y1, 0.204, kTol);
  // the goalkeeper's outer regions fold into Left0 / Right0
  r = cell_rect(t, {RodRole::Goalkeeper, Region::Left0, Band::Kickable});
  EXPECT_NEAR(r.y0, 0.068, kTol);
  EXPECT_NEAR(r.y1, 0.340, kTol);
  r = cell_rect(t, {RodRole::Goalkeeper, Region::Right0, Band::Kickable});
  EXPECT_NEAR(r.y0, -0.340, kTol);
  EXPECT_NEAR(r.y1, -0.068, kTol);
}

TEST(PlotsCells, EveryPointOfTheFieldIsInTheRectOfItsCell) {
  // sampled on a grid: cell_at and cell_rect agree everywhere, and the
  // cells of a rod cover its bands over the whole field width
  const TableConfig& t = table();
  int inside = 0;
  for (double x = -0.6; x <= 0.6; x += 0.0013)
    for (double y = -0.34; y <= 0.34; y += 0.0071) {
      std::optional<RegionCell> c = cell_at(t, {x, y});
      bool in_band = false;
      for (RodRole role : {RodRole::Goalkeeper, RodRole::Defender, RodRole::Midfield,
                           RodRole::Attacker})
        in_band |= band_of(t, x - rod_x(t, Team::Robot, role)) != Band::None;
      EXPECT_EQ(c.has_value(), in_band) << "x=" << x << " y=" << y;
      if (!c) continue;
      ++inside;
      Rect r = cell_rect(t, *c);
      EXPECT_TRUE(x >= r.x0 - 1e-12 && x <= r.x1 + 1e-12 && y >= r.y0 - 1e-12 && y <= r.y1 + 1e-12)
          << "x=" << x << " y=" << y << " " << cell_name(*c);
    }
  EXPECT_GT(inside, 1000);
}

TEST(PlotsCells, PointsBetweenRodsOrOffTheFieldAreInNoCell) {
  const TableConfig& t = table();
  const double g = rod_x(t, Team::Robot, RodRole::Goalkeeper);
  const double d = rod_x(t, Team::Robot, RodRole::Defender);
  const double m = rod_x(t, Team::Robot, RodRole::Midfield);
  const double a = rod_x(t, Team::Robot, RodRole::Attacker);
  for (double y : {-0.3, -0.1, 0.0, 0.15, 0.33}) {
    EXPECT_FALSE(cell_at(t, {0.5 * (g + d), y})) << y;
    EXPECT_FALSE(cell_at(t, {0.5 * (d + m), y})) << y;
    EXPECT_FALSE(cell_at(t, {0.5 * (m + a), y})) << y;
    EXPECT_FALSE(cell_at(t, {a + 0.1, y})) << y;  // towards the opponent's goal
    EXPECT_FALSE(cell_at(t, {g - t.bands.lock_outer - 0.005, y})) << y;  // behind the goalkeeper
    EXPECT_FALSE(cell_at(t, {d + t.bands.lock_outer + 1e-6, y})) << y;
  }
  EXPECT_FALSE(cell_at(t, {d, 0.35}));  // beyond the left wall
  EXPECT_FALSE(cell_at(t, {d, -0.35}));
  EXPECT_TRUE(cell_at(t, {d + t.bands.lock_outer - 1e-6, 0.0}));
}

TEST(PlotsCells, InvalidCellsAreRejected) {
  const TableConfig& t = table();
  EXPECT_FALSE(valid_cell({RodRole::Goalkeeper, Region::Left1, Band::Kickable}));
  EXPECT_FALSE(valid_cell({RodRole::Defender, Region::Left1, Band::None}));
  EXPECT_TRUE(valid_cell({RodRole::Defender, Region::Left1, Band::NegativeLock}));
  EXPECT_THROW(cell_rect(t, {RodRole::Goalkeeper, Region::Right1, Band::Kickable}),
               std::invalid_argument);
  EXPECT_THROW(cell_rect(t, {RodRole::Midfield, Region::Middle, Band::None}),
               std::invalid_argument);
}

// ---- bar chart ---------------------------------------------------------------------

TEST(PlotsBarChart, WritesADecodablePngOfTheRequestedSize) {
  ScratchDir dir;
  fs::path png = dir / "chart.png";
  BarChart c = two_bars(0.2, 0.8);
  c.bars[0].reference = 0.3;
  c.bars[0].annotation = "4/20";
  draw_bar_chart(c, png, 640, 420);
  ASSERT_TRUE(fs::exists(png));
  PngHeader h = png_header(png);
  EXPECT_TRUE(h.signature_ok);
  EXPECT_TRUE(h.ihdr_ok);
  EXPECT_EQ(h.width, 640u);
  EXPECT_EQ(h.height, 420u);
  Image back = read_plot_png(png);
  EXPECT_EQ(back.width, 640);
  EXPECT_EQ(back.height, 420);
  // the file holds exactly what render_bar_chart draws (PNG is lossless)
  EXPECT_EQ(back.rgb, render_bar_chart(c, 640, 420).rgb);
}

TEST(PlotsBarChart, TheHigherValueHasTheTallerBar) {
  Image img = render_bar_chart(two_bars(0.2, 0.8));
  ASSERT_EQ(img.width, 800);
  ASSERT_EQ(img.height, 500);
  const int half = img.width / 2;
  const int left = count_colour(img, kValueBarRgb, 0, half);
  const int right = count_colour(img, kValueBarRgb, half, img.width);
  EXPECT_GT(left, 0);
  EXPECT_GT(right, 2 * left);
  // heights in proportion to the values: 0.8 / 0.2 = 4
  const int h_left = tallest_column(img, kValueBarRgb, 0, half);
  const int h_right = tallest_column(img, kValueBarRgb, half, img.width);
  ASSERT_GT(h_left, 0);
  EXPECT_NEAR(static_cast<double>(h_right) / h_left, 4.0, 0.1);
  // and swapped values swap the sides
  Image swapped = render_bar_chart(two_bars(0.8, 0.2));
  EXPECT_GT(count_colour(swapped, kValueBarRgb, 0, half),
            2 * count_colour(swapped, kValueBarRgb, half, swapped.width));
}

TEST(PlotsBarChart, ReferenceBarsAreDrawnBesideInTheirOwnColour) {
  BarChart c = two_bars(0.5, 0.5);
  EXPECT_EQ(count_colour(render_bar_chart(c), kReferenceBarRgb), 0);
  c.bars[1].reference = 1.0;
  Image img = render_bar_chart(c);
  const int half = img.width / 2;
  EXPECT_EQ(count_colour(img, kReferenceBarRgb, 0, half), 0);
  EXPECT_GT(count_colour(img, kReferenceBarRgb, half, img.width), 0);
  // the reference (1.0) is twice as tall as the value (0.5) of its group
  const int hv = tallest_column(img, kValueBarRgb, half, img.width);
  const int hr = tallest_column(img, kReferenceBarRgb, half, img.width);
  ASSERT_GT(hv, 0);
  EXPECT_NEAR(static_cast<double>(hr) / hv, 2.0, 0.05);
}

TEST(PlotsBarChart, ValuesAboveYMaxAreClippedAndYMaxScales) {
  Image full = render_bar_chart(two_bars(1.0, 1.0));
  Image over = render_bar_chart(two_bars(5.0, 1.0));
  const int half = full.width / 2;
  EXPECT_EQ(tallest_column(over, kValueBarRgb, 0, half), tallest_column(full, kValueBarRgb, 0, half));
  BarChart c = two_bars(10.0, 20.0);
  c.y_max = 40;
  Image scaled = render_bar_chart(c);
  EXPECT_NEAR(static_cast<double>(tallest_column(scaled, kValueBarRgb, 0, half)) /
                  tallest_column(full, kValueBarRgb, 0, half),
              0.25, 0.02);
}

TEST(PlotsBarChart, BadSizesAndAnEmptyChartAreHandled) {
  EXPECT_THROW(render_bar_chart(two_bars(0.1, 0.2), 100, 100), std::invalid_argument);
  BarChart c = two_bars(0.1, 0.2);
  c.y_max = 0;
  EXPECT_THROW(render_bar_chart(c), std::invalid_argument);
  BarChart empty;
  Image img = render_bar_chart(empty, 300, 200);
  EXPECT_EQ(img.width, 300);
  EXPECT_EQ(img.height, 200);
  // only the legend's swatch has the bars' colour
  EXPECT_LT(tallest_column(img, kValueBarRgb, 0, img.width), 12);
  EXPECT_EQ(count_colour(img, kReferenceBarRgb), 0);
}

// ---- files -------------------------------------------------------------------------

TEST(PlotsFiles, WritingIntoAMissingDirectoryNamesThePath) {
  ScratchDir dir;
  fs::path png = dir / "no" / "such" / "dir" / "chart.png";
  std::string msg = runtime_error_of([&] { draw_bar_chart(two_bars(0.2, 0.8), png); });
  EXPECT_NE(msg.find(png.string()), std::string::npos) << msg;
  EXPECT_NE(msg.find("does not exist"), std::string::npos) << msg;
  msg = runtime_error_of([&] { draw_region_maps(table(), {sample_map()}, "maps", png); });
  EXPECT_NE(msg.find(png.string()), std::string::npos) << msg;
  EXPECT_FALSE(fs::exists(png.parent_path()));
  EXPECT_TRUE(entries_of(dir.path()).empty());
}

TEST(PlotsFiles, NoTemporaryFileIsLeftBehindAndFilesAreReplaced) {
  ScratchDir dir;
  draw_bar_chart(two_bars(0.2, 0.8), dir / "chart.png", 400, 300);
  draw_region_maps(table(), {sample_map()}, "maps", dir / "maps.png");
  // overwriting an existing file replaces it
  draw_bar_chart(two_bars(0.2, 0.8), dir / "chart.png", 500, 320);
  std::vector<std::string> names = entries_of(dir.path());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"chart.png", "maps.png"}));
  EXPECT_EQ(png_header(dir / "chart.png").width, 500u);
  EXPECT_EQ(read_plot_png(dir / "chart.png").height, 320);
}

TEST(PlotsFiles, ReadingAMissingOrBrokenFileNamesIt) {
  ScratchDir dir;
  fs::path bad = dir / "broken.png";
  std::ofstream(bad) << "not a png";
  std::string msg = runtime_error_of([&] { read_plot_png(bad); });
  EXPECT_NE(msg.find(bad.string()), std::string::npos) << msg;
  msg = runtime_error_of([&] { read_plot_png(dir / "missing.png"); });
  EXPECT_NE(msg.find("missing.png"), std::string::npos) << msg;
}

// ---- region maps -------------------------------------------------------------------

TEST(PlotsRegionMaps, ColourScaleRunsFromWhiteThroughYellowToRed) {
  using C = std::array<std::uint8_t, 3>;
  EXPECT_EQ(region_map_colour(0.0), (C{255, 255, 255}));
  EXPECT_EQ(region_map_colour(0.5), (C{255, 255, 0}));
  C top = region_map_colour(1.0);
  EXPECT_GT(top[0], 200);
  EXPECT_EQ(top[1], 0);
  EXPECT_EQ(top[2], 0);
  EXPECT_EQ(region_map_colour(-3), region_map_colour(0));
  EXPECT_EQ(region_map_colour(7), region_map_colour(1));
  for (double f = 0.05; f <= 1.0; f += 0.05) {  // ever darker
    C a = region_map_colour(f - 0.05), b = region_map_colour(f);
    EXPECT_LE(b[0] + b[1] + b[2], a[0] + a[1] + a[2]) << f;
  }
}

TEST(PlotsRegionMaps, WritesADecodablePngOfTheRenderedSize) {
  ScratchDir dir;
  std::vector<RegionMap> panels(4, sample_map());
  fs::path png = dir / "maps.png";
  draw_region_maps(table(), panels, "PassParallel", png);
  Image rendered = render_region_maps(table(), panels, "PassParallel");
  PngHeader h = png_header(png);
  EXPECT_TRUE(h.signature_ok);
  EXPECT_TRUE(h.ihdr_ok);
  EXPECT_EQ(h.width, static_cast<std::uint32_t>(rendered.width));
  EXPECT_EQ(h.height, static_cast<std::uint32_t>(rendered.height));
  EXPECT_EQ(read_plot_png(png).rgb, rendered.rgb);
}

TEST(PlotsRegionMaps, PanelsAreLaidOutSideBySideOrTwoByTwo) {
  const TableConfig& t = table();
  Image one = render_region_maps(t, {sample_map()}, "t");
  Image two = render_region_maps(t, std::vector<RegionMap>(2, sample_map()), "t");
  Image three = render_region_maps(t, std::vector<RegionMap>(3, sample_map()), "t");
  Image four = render_region_maps(t, std::vector<RegionMap>(4, sample_map()), "t");
  EXPECT_GT(one.width, one.height);  // x (1.2 m and the goals) runs across the image
  EXPECT_EQ(two.width, 2 * one.width);
  EXPECT_EQ(three.width, 3 * one.width);
  EXPECT_EQ(two.height, one.height);
  EXPECT_EQ(four.width, 2 * one.width);
  EXPECT_GT(four.height, 2 * one.height - 100);  // two rows of panels under one title
}

TEST(PlotsRegionMaps, TheStartRegionIsBlackAndValuesAreColoured) {
  const TableConfig& t = table();
  RegionMap plain;
  plain.title = "plain";
  const std::array<std::uint8_t, 3> black = {0, 0, 0};
  const std::array<std::uint8_t, 3> red = region_map_colour(1.0);
  Image base = render_region_maps(t, {plain}, "");
  // a cell is 0.025 m × 0.136 m at 700 px/m: well over 1000 pixels
  RegionMap start = plain;
  start.highlight = RegionCell{RodRole::Midfield, Region::Middle, Band::NegativeLock};
  Image with_start = render_region_maps(t, {start}, "");
  EXPECT_GT(count_colour(with_start, black), count_colour(base, black) + 1000);
  RegionMap valued = plain;
  valued.cells = {{{RodRole::Attacker, Region::Left1, Band::Kickable}, 2.0, ""}};
  valued.max_value = 2.0;
  Image with_value = render_region_maps(t, {valued}, "");
  EXPECT_GT(count_colour(with_value, red), count_colour(base, red) + 1000);
  // the same value on a larger scale is a lighter colour: fewer red pixels
  valued.max_value = 4.0;
  EXPECT_LT(count_colour(render_region_maps(t, {valued}, ""), red),
            count_colour(with_value, red) - 1000);
}

TEST(PlotsRegionMaps, InvalidPanelsAreRejected) {
  const TableConfig& t = table();
  EXPECT_THROW(render_region_maps(t, {}, "none"), std::invalid_argument);
  RegionMap m = sample_map();
  m.max_value = 0;
  EXPECT_THROW(render_region_maps(t, {m}, "zero"), std::invalid_argument);
  m = sample_map();
  m.cells.push_back({{RodRole::Goalkeeper, Region::Left1, Band::Kickable}, 1.0, ""});
  EXPECT_THROW(render_region_maps(t, {m}, "bad cell"), std::invalid_argument);
  m = sample_map();
  m.highlight = RegionCell{RodRole::Defender, Region::Middle, Band::None};
  EXPECT_THROW(render_region_maps(t, {m}, "bad start"), std::invalid_argument);
}

// ---- examples ----------------------------------------------------------------------

// writes one example of each figure into $KICKER_PLOTS_EXAMPLE_DIR (skipped
// when unset), with illustrative numbers, for a person to look at
TEST(PlotsExamples, WriteExampleFigures) {
  const char* env = std::getenv("KICKER_PLOTS_EXAMPLE_DIR");
  if (!env || !*env) GTEST_SKIP() << "set KICKER_PLOTS_EXAMPLE_DIR to write example figures";
  const fs::path dir(env);
  fs::create_directories(dir);
  const TableConfig& t = table();

  BarChart c;
  c.title = "LockFast success rate per ball speed (illustrative numbers)";
  c.x_label = "ball speed (mm/s)";
  c.y_label = "success rate";
  c.bars = {{"< 500", 1.0, "20/20", 1.0},
            {"500 - 900", 0.8, "16/20", 0.75},
            {"900 - 1300", 0.45, "9/20", 0.5},
            {"> 1300", 0.1, "2/20", 0.08}};
  draw_bar_chart(c, dir / "bar_chart.png");
  EXPECT_TRUE(png_header(dir / "bar_chart.png").signature_ok);

  // a PassParallel-like outcome from the defender's Left1 PositiveLock
  const RegionCell start{RodRole::Defender, Region::Left1, Band::PositiveLock};
  std::vector<RegionMap> panels(4);
  const std::array<const char*, 4> titles = {"(a) reached regions", "(b) stays < 4 cycles",
                                             "(c) stays 5-9 cycles", "(d) stays >= 10 cycles"};
  for (std::size_t i = 0; i < 4; ++i) {
    panels[i].title = titles[i];
    panels[i].highlight = start;
  }
  auto add = [&](std::size_t panel, RegionCell cell, int count) {
    double v = count / 20.0;
    panels[panel].cells.push_back({cell, v, std::to_string(count) + "/20"});
  };
  add(0, start, 20);
  add(0, {RodRole::Defender, Region::Left0, Band::PositiveLock}, 19);
  add(0, {RodRole::Defender, Region::Left0, Band::Kickable}, 6);
  add(0, {RodRole::Defender, Region::Middle, Band::PositiveLock}, 2);
  add(0, {RodRole::Defender, Region::Left1, Band::Kickable}, 4);
  add(1, {RodRole::Defender, Region::Left0, Band::Kickable}, 5);
  add(1, {RodRole::Defender, Region::Middle, Band::PositiveLock}, 2);
  add(1, {RodRole::Defender, Region::Left1, Band::Kickable}, 4);
  add(2, {RodRole::Defender, Region::Left0, Band::Kickable}, 1);
  add(2, {RodRole::Defender, Region::Left0, Band::PositiveLock}, 1);
  add(3, {RodRole::Defender, Region::Left0, Band::PositiveLock}, 18);
  draw_region_maps(t, panels, "PassParallel (illustrative numbers)", dir / "region_maps.png");
  EXPECT_TRUE(png_header(dir / "region_maps.png").signature_ok);

  // every cell labelled, to check the grid and the label placement
  RegionMap all;
  all.title = "all 54 cells, value = index / 53";
  all.highlight = RegionCell{RodRole::Goalkeeper, Region::Middle, Band::Kickable};
  std::vector<RegionCell> cells = all_cells();
  for (std::size_t i = 0; i < cells.size(); ++i)
    all.cells.push_back({cells[i], static_cast<double>(i) / 53.0, std::to_string(i)});
  draw_region_maps(t, {all}, "cell grid", dir / "region_grid.png");
  EXPECT_TRUE(png_header(dir / "region_grid.png").signature_ok);
}

}  // namespace
}  // namespace kicker
