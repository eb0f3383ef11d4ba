// Figures of the action games (thesis §7.1): bar charts such as the LockFast
// success rate per ball-speed class (Fig. 7.1), and maps of the playing field
// whose cells are the robot-rod regions × bands of the DribbleStartStates
// (Figs. 7.2–7.4: reached regions and how long the ball stayed in them).
//
// Plain structs only: the drawing (OpenCV) lives in plots.cc. Every PNG is
// written atomically through write_file_atomic.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "kicker/env/sim/image.h"
#include "kicker/env/world/geometry.h"
#include "kicker/env/world/table_config.h"

namespace kicker {

// ---- bar charts (Fig. 7.1) ----------------------------------------------------

struct BarChart {
  std::string title, x_label, y_label;
  struct Bar {
    std::string label;                // under the bar group, e.g. "< 0.5 m/s"
    double value = 0;                 // the simulated value
    std::string annotation;           // printed above the value bar, e.g. "19/20"
    std::optional<double> reference;  // the thesis's value, drawn beside it
  };
  std::vector<Bar> bars;
  std::string value_legend = "simulation", reference_legend = "thesis";
  double y_max = 1.0;  // top of the y axis; values above it are clipped
};

// the fill colours {r, g, b} of the value and reference bars
inline constexpr std::array<std::uint8_t, 3> kValueBarRgb = {31, 119, 180};
inline constexpr std::array<std::uint8_t, 3> kReferenceBarRgb = {255, 127, 14};

// the chart as pixels (no file); throws std::invalid_argument for a size
// below 200 × 150 or y_max ≤ 0
Image render_bar_chart(const BarChart& chart, int width = 800, int height = 500);
// renders and writes a PNG; throws std::runtime_error naming the file when
// its directory is missing or the write fails
void draw_bar_chart(const BarChart& chart, const std::filesystem::path& png, int width = 800,
                    int height = 500);

// ---- line charts (Figs. 7.7, 7.8) -----------------------------------------------

struct LineChart {
  std::string title, x_label, y_label;
  struct Series {
    std::string name;
    std::vector<double> x, y;  // same length, x increasing
    // an interval per point (a 95 % confidence interval), drawn as a
    // whisker with a dot on the point; empty: a plain line
    std::vector<double> lo, hi;
  };
  std::vector<Series> series;  // drawn in the bar colours, then further ones
  double x_max = 1.0, y_max = 1.0;  // the axes run from 0; points beyond are clipped
  // labelled ticks at these x instead of evenly spaced numbers (a
  // categorical axis such as hours of pretraining 0, 0.5, 1, 2, 5, …)
  std::vector<std::pair<double, std::string>> x_ticks;
};

// the chart as pixels; throws std::invalid_argument for a size below
// 200 × 150, an axis maximum ≤ 0, or a series whose x and y (or lo and hi,
// when given) differ in length
Image render_line_chart(const LineChart& chart, int width = 800, int height = 500);
void draw_line_chart(const LineChart& chart, const std::filesystem::path& png, int width = 800,
                     int height = 500);

// ---- region maps (Figs. 7.2–7.4) ------------------------------------------------

// one robot-rod region × band: where a DribbleStartState's ball is
struct RegionCell {
  RodRole rod = RodRole::Goalkeeper;
  Region region = Region::Middle;
  Band band = Band::Kickable;  // NegativeLock, Kickable or PositiveLock
  bool operator==(const RegionCell&) const = default;
};

// an axis-aligned rectangle of the world frame (m): x ∈ [x0, x1], y ∈ [y0, y1]
struct Rect {
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
};

// whether the cell exists: a band other than None, and for the goalkeeper
// one of its three regions Right0, Middle, Left0
bool valid_cell(const RegionCell& cell);
// the 54 cells of the robot's rods (goalkeeper 3 regions × 3 bands, the
// others 5 × 3), ordered by rod, then region, then band
std::vector<RegionCell> all_cells();
// the rectangle of a cell: x = rod_x + the band interval (NegativeLock
// [−lock_outer, −kickable], Kickable [−kickable, kickable], PositiveLock
// [kickable, lock_outer]); y = the region interval of Fig. 5.3 (width
// regions.width centred on y = 0, the outer ones to the wall; the
// goalkeeper's Left0 / Right0 reach the wall since its outer regions fold in).
// Throws std::invalid_argument for an invalid cell.
Rect cell_rect(const TableConfig& t, const RegionCell& cell);
// the robot-rod cell containing p (consistent with band_of / region_of and
// cell_rect); nullopt between the rods' bands or off the field
std::optional<RegionCell> cell_at(const TableConfig& t, Vec2 p);
// "defender/Left0/Kickable"
std::string cell_name(const RegionCell& cell);

struct RegionMap {
  std::string title;  // the panel's subtitle, e.g. "(a) reached regions"
  struct Entry {
    RegionCell cell;
    double value = 0;   // coloured by value / max_value
    std::string label;  // printed in the cell when it fits, e.g. "0.90"
  };
  std::vector<Entry> cells;              // cells not listed are left unfilled
  std::optional<RegionCell> highlight;  // the start region, drawn black
  double max_value = 1;
};

// the panels as pixels (no file): 1 panel alone, 2–3 side by side, 4 in a
// 2 × 2 grid, more in rows of 3; throws std::invalid_argument for no panels,
// an invalid cell, or max_value ≤ 0
Image render_region_maps(const TableConfig& t, const std::vector<RegionMap>& panels,
                         const std::string& title);
// renders and writes a PNG; throws std::runtime_error naming the file when
// its directory is missing or the write fails
void draw_region_maps(const TableConfig& t, const std::vector<RegionMap>& panels,
                      const std::string& title, const std::filesystem::path& png);

// the colour of value / max_value on the maps' scale (white → yellow → red),
// as {r, g, b}; fractions outside [0, 1] are clamped
std::array<std::uint8_t, 3> region_map_colour(double fraction);

// reads a PNG (or any image OpenCV decodes) back as RGB, for tests and tools;
// throws std::runtime_error naming the file when it cannot be decoded
Image read_plot_png(const std::filesystem::path& png);

}  // namespace kicker
