// Figures of the action games, drawn with OpenCV (anti-aliased text) and
// written as PNG through write_file_atomic.
#include "kicker/env/games/plots.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "kicker/env/world/atomic_file.h"

namespace kicker {

namespace {

// ---- drawing helpers -------------------------------------------------------------

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

int ri(double v) { return static_cast<int>(std::lround(v)); }

cv::Scalar rgb(std::uint8_t r, std::uint8_t g, std::uint8_t b) { return cv::Scalar(b, g, r); }
cv::Scalar rgb(const std::array<std::uint8_t, 3>& c) { return rgb(c[0], c[1], c[2]); }

const cv::Scalar kBlack = rgb(0, 0, 0);
const cv::Scalar kWhite = rgb(255, 255, 255);
const cv::Scalar kDark = rgb(60, 60, 60);
const cv::Scalar kGrey = rgb(130, 130, 130);
const cv::Scalar kLight = rgb(225, 225, 225);

struct TextSize {
  int width = 0, height = 0, baseline = 0;
};

TextSize measure(const std::string& s, double scale, int thickness) {
  int baseline = 0;
  cv::Size sz = cv::getTextSize(s, kFont, scale, thickness, &baseline);
  return {sz.width, sz.height, baseline};
}

// text with its baseline-left corner at org
void text(cv::Mat& img, const std::string& s, cv::Point org, double scale, const cv::Scalar& colour,
          int thickness = 1) {
  cv::putText(img, s, org, kFont, scale, colour, thickness, cv::LINE_AA);
}

// text centred horizontally on cx, vertically on cy
void text_centred(cv::Mat& img, const std::string& s, double cx, double cy, double scale,
                  const cv::Scalar& colour, int thickness = 1) {
  TextSize ts = measure(s, scale, thickness);
  text(img, s, cv::Point(ri(cx - 0.5 * ts.width), ri(cy + 0.5 * ts.height)), scale, colour,
       thickness);
}

// text reading bottom to top, centred on (cx, cy); blended through an
// anti-aliased mask so it looks like horizontal putText
void text_vertical(cv::Mat& img, const std::string& s, double cx, double cy, double scale,
                   const cv::Scalar& colour, int thickness = 1) {
  TextSize ts = measure(s, scale, thickness);
  if (ts.width <= 0) return;
  cv::Mat mask = cv::Mat::zeros(ts.height + ts.baseline + 4, ts.width + 4, CV_8UC1);
  cv::putText(mask, s, cv::Point(2, ts.height + 2), kFont, scale, cv::Scalar(255), thickness,
              cv::LINE_AA);
  cv::Mat rotated;
  cv::rotate(mask, rotated, cv::ROTATE_90_COUNTERCLOCKWISE);
  // the text's vertical centre (between cap height and baseline) in the mask
  // is at row 2 + height / 2, which becomes column 2 + height / 2
  int x0 = ri(cx - (2 + 0.5 * ts.height));
  int y0 = ri(cy - 0.5 * rotated.rows);
  for (int r = 0; r < rotated.rows; ++r) {
    int y = y0 + r;
    if (y < 0 || y >= img.rows) continue;
    for (int c = 0; c < rotated.cols; ++c) {
      int x = x0 + c;
      if (x < 0 || x >= img.cols) continue;
      double a = rotated.at<std::uint8_t>(r, c) / 255.0;
      if (a <= 0) continue;
      cv::Vec3b& p = img.at<cv::Vec3b>(y, x);
      for (int k = 0; k < 3; ++k)
        p[k] = cv::saturate_cast<std::uint8_t>((1 - a) * p[k] + a * colour[k]);
    }
  }
}

std::string format(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string format_g(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

Image to_image(const cv::Mat& bgr) {
  cv::Mat rgb_mat;
  cv::cvtColor(bgr, rgb_mat, cv::COLOR_BGR2RGB);
  Image out;
  out.width = rgb_mat.cols;
  out.height = rgb_mat.rows;
  out.rgb.resize(static_cast<std::size_t>(out.width) * out.height * 3);
  for (int r = 0; r < rgb_mat.rows; ++r)
    std::copy_n(rgb_mat.ptr<std::uint8_t>(r), static_cast<std::size_t>(out.width) * 3,
                out.rgb.data() + static_cast<std::size_t>(r) * out.width * 3);
  return out;
}

cv::Mat to_bgr(const Image& image) {
  cv::Mat rgb_mat(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb_mat, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

void save_png(const Image& image, const std::filesystem::path& png) {
  std::filesystem::path dir = png.parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw std::runtime_error(png.string() + ": cannot write PNG: directory " + dir.string() +
                             " does not exist");
  std::vector<std::uint8_t> buf;
  if (!cv::imencode(".png", to_bgr(image), buf))
    throw std::runtime_error(png.string() + ": cannot encode PNG");
  write_file_atomic(png, std::string(buf.begin(), buf.end()));
}

// a "nice" tick step (1, 2, 2.5 or 5 × 10^k) for about `count` ticks up to max
double nice_step(double max, int count) {
  double raw = max / count;
  double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * mag >= raw * (1 - 1e-9)) return m * mag;
  return 10 * mag;
}

int decimals_for(double step) {
  int d = 0;
  while (d < 6 && std::abs(step * std::pow(10.0, d) - std::round(step * std::pow(10.0, d))) > 1e-6)
    ++d;
  return d;
}

// ---- region geometry -------------------------------------------------------------

constexpr std::array<RodRole, kRodsPerTeam> kRoles = {RodRole::Goalkeeper, RodRole::Defender,
                                                      RodRole::Midfield, RodRole::Attacker};
constexpr std::array<Band, 3> kBands = {Band::NegativeLock, Band::Kickable, Band::PositiveLock};

int region_index(Region r) { return static_cast<int>(r); }

}  // namespace

// ---- bar charts ------------------------------------------------------------------

Image render_bar_chart(const BarChart& chart, int width, int height) {
  if (width < 200 || height < 150)
    throw std::invalid_argument("bar chart: size " + std::to_string(width) + "x" +
                                std::to_string(height) + " is below 200x150");
  if (!(chart.y_max > 0))
    throw std::invalid_argument("bar chart '" + chart.title + "': y_max must be positive");

  cv::Mat img(height, width, CV_8UC3, kWhite);
  const double s = std::min(width / 800.0, height / 500.0);
  const double fs = std::max(0.35, 0.5 * s);  // normal text
  const int th = s >= 1.5 ? 2 : 1;

  bool has_reference = std::any_of(chart.bars.begin(), chart.bars.end(),
                                   [](const BarChart::Bar& b) { return b.reference.has_value(); });

  // the widest tick label decides the left margin
  const double step = nice_step(chart.y_max, 5);
  const int dec = decimals_for(step);
  int tick_w = 0;
  for (double v = 0; v <= chart.y_max * (1 + 1e-9); v += step)
    tick_w = std::max(tick_w, measure(format(v, dec), fs, th).width);

  const int px0 = ri(18 * s + measure("Xg", fs, th).height + 14 * s + tick_w + 8 * s);
  const int px1 = width - ri(20 * s);
  const int py0 = ri(90 * s);
  const int py1 = height - ri(70 * s);
  auto y_of = [&](double v) {
    double f = std::clamp(v / chart.y_max, 0.0, 1.0);
    return py1 - f * (py1 - py0);
  };

  // title and legend
  text_centred(img, chart.title, 0.5 * width, 24 * s, std::max(0.45, 0.75 * s), kBlack, th + 1);
  {
    struct Item {
      std::string name;
      cv::Scalar colour;
    };
    std::vector<Item> items = {{chart.value_legend, rgb(kValueBarRgb)}};
    if (has_reference) items.push_back({chart.reference_legend, rgb(kReferenceBarRgb)});
    const int box = ri(14 * s);
    int total = 0;
    for (const Item& it : items) total += box + ri(6 * s) + measure(it.name, fs, th).width + ri(18 * s);
    int x = px1 - total + ri(18 * s);
    const int yc = ri(54 * s);
    for (const Item& it : items) {
      cv::rectangle(img, cv::Rect(x, yc - box / 2, box, box), it.colour, cv::FILLED);
      x += box + ri(6 * s);
      text_centred(img, it.name, x + 0.5 * measure(it.name, fs, th).width, yc, fs, kBlack, th);
      x += measure(it.name, fs, th).width + ri(18 * s);
    }
  }

  // grid, ticks and y label
  for (double v = 0; v <= chart.y_max * (1 + 1e-9); v += step) {
    int y = ri(y_of(v));
    if (v > 0) cv::line(img, cv::Point(px0, y), cv::Point(px1, y), kLight, 1);
    cv::line(img, cv::Point(px0 - ri(5 * s), y), cv::Point(px0, y), kBlack, 1);
    std::string lbl = format(v, dec);
    TextSize ts = measure(lbl, fs, th);
    text(img, lbl, cv::Point(px0 - ri(8 * s) - ts.width, y + ts.height / 2), fs, kBlack, th);
  }
  text_vertical(img, chart.y_label, 14 * s + 0.5 * measure("Xg", fs, th).height, 0.5 * (py0 + py1),
                fs, kBlack, th);

  // bars
  const int n = static_cast<int>(chart.bars.size());
  if (n == 0) {
    text_centred(img, "no data", 0.5 * (px0 + px1), 0.5 * (py0 + py1), fs, kGrey, th);
  } else {
    const double gw = static_cast<double>(px1 - px0) / n;
    const double bw = has_reference ? 0.33 * gw : 0.5 * gw;
    const double gap = has_reference ? std::max(2.0, 0.03 * gw) : 0.0;
    for (int i = 0; i < n; ++i) {
      const BarChart::Bar& bar = chart.bars[static_cast<std::size_t>(i)];
      const double cx = px0 + (i + 0.5) * gw;
      const double vx0 = has_reference ? cx - gap / 2 - bw : cx - bw / 2;
      const double vy = y_of(bar.value);
      if (ri(vy) < py1)
        cv::rectangle(img, cv::Point(ri(vx0), ri(vy)), cv::Point(ri(vx0 + bw) - 1, py1 - 1),
                      rgb(kValueBarRgb), cv::FILLED);
      if (bar.reference) {
        const double rx0 = cx + gap / 2;
        const double ry = y_of(*bar.reference);
        if (ri(ry) < py1)
          cv::rectangle(img, cv::Point(ri(rx0), ri(ry)), cv::Point(ri(rx0 + bw) - 1, py1 - 1),
                        rgb(kReferenceBarRgb), cv::FILLED);
      }
      if (!bar.annotation.empty()) {
        // centred over the value bar, shrunk to fit the bar group
        double as = fs;
        while (as > 0.3 && measure(bar.annotation, as, th).width > gw - 4) as -= 0.05;
        TextSize ts = measure(bar.annotation, as, th);
        double ax = std::clamp(vx0 + bw / 2, px0 + (i * gw) + 0.5 * ts.width + 2,
                               px0 + ((i + 1) * gw) - 0.5 * ts.width - 2);
        text(img, bar.annotation, cv::Point(ri(ax - 0.5 * ts.width), ri(vy - 6 * s)), as, kBlack,
             th);
      }
      double ls = fs;
      while (ls > 0.3 && measure(bar.label, ls, th).width > gw - 4) ls -= 0.05;
      text_centred(img, bar.label, cx, py1 + 16 * s, ls, kBlack, th);
    }
  }

  // axes and x label
  cv::line(img, cv::Point(px0, py0), cv::Point(px0, py1), kBlack, 1);
  cv::line(img, cv::Point(px0, py1), cv::Point(px1, py1), kBlack, 1);
  text_centred(img, chart.x_label, 0.5 * (px0 + px1), height - 20 * s, fs, kBlack, th);
  return to_image(img);
}

void draw_bar_chart(const BarChart& chart, const std::filesystem::path& png, int width,
                    int height) {
  save_png(render_bar_chart(chart, width, height), png);
}

// ---- line charts ------------------------------------------------------------------

Image render_line_chart(const LineChart& chart, int width, int height) {
  if (width < 200 || height < 150)
    throw std::invalid_argument("line chart: size " + std::to_string(width) + "x" + std::to_string(height) +
                                " is below 200x150");
  if (!(chart.x_max > 0) || !(chart.y_max > 0))
    throw std::invalid_argument("line chart '" + chart.title + "': x_max and y_max must be positive");
  for (const LineChart::Series& ser : chart.series)
    if (ser.x.size() != ser.y.size())
      throw std::invalid_argument("line chart '" + chart.title + "': series '" + ser.name + "' has " +
                                  std::to_string(ser.x.size()) + " x and " + std::to_string(ser.y.size()) + " y");
    else if ((!ser.lo.empty() || !ser.hi.empty()) && (ser.lo.size() != ser.x.size() || ser.hi.size() != ser.x.size()))
      throw std::invalid_argument("line chart '" + chart.title + "': series '" + ser.name + "' has " +
                                  std::to_string(ser.x.size()) + " points but " + std::to_string(ser.lo.size()) +
                                  " lo and " + std::to_string(ser.hi.size()) + " hi");
  cv::Mat img(height, width, CV_8UC3, kWhite);
  const double s = std::min(width / 800.0, height / 500.0);
  const double fs = std::max(0.35, 0.5 * s);
  const int th = s >= 1.5 ? 2 : 1;
  const double ystep = nice_step(chart.y_max, 5), xstep = nice_step(chart.x_max, 6);
  const int ydec = decimals_for(ystep), xdec = decimals_for(xstep);
  int tick_w = 0;
  for (double v = 0; v <= chart.y_max * (1 + 1e-9); v += ystep)
    tick_w = std::max(tick_w, measure(format(v, ydec), fs, th).width);
  const int px0 = ri(18 * s + measure("Xg", fs, th).height + 14 * s + tick_w + 8 * s);
  const int px1 = width - ri(20 * s), py0 = ri(90 * s), py1 = height - ri(70 * s);
  auto x_of = [&](double v) { return px0 + std::clamp(v / chart.x_max, 0.0, 1.0) * (px1 - px0); };
  auto y_of = [&](double v) { return py1 - std::clamp(v / chart.y_max, 0.0, 1.0) * (py1 - py0); };

  text_centred(img, chart.title, 0.5 * width, 24 * s, std::max(0.45, 0.75 * s), kBlack, th + 1);
  const std::array<std::array<std::uint8_t, 3>, 4> colours = {kValueBarRgb, kReferenceBarRgb,
                                                              std::array<std::uint8_t, 3>{44, 160, 44},
                                                              std::array<std::uint8_t, 3>{214, 39, 40}};
  // legend
  {
    int x = px0 + ri(10 * s);
    const int yc = ri(54 * s), box = ri(14 * s);
    for (std::size_t i = 0; i < chart.series.size(); ++i) {
      cv::rectangle(img, cv::Rect(x, yc - box / 2, box, box), rgb(colours[i % colours.size()]), cv::FILLED);
      x += box + ri(6 * s);
      const int w = measure(chart.series[i].name, fs, th).width;
      text_centred(img, chart.series[i].name, x + 0.5 * w, yc, fs, kBlack, th);
      x += w + ri(18 * s);
    }
  }
  // grid, ticks, labels
  for (double v = 0; v <= chart.y_max * (1 + 1e-9); v += ystep) {
    int y = ri(y_of(v));
    if (v > 0) cv::line(img, cv::Point(px0, y), cv::Point(px1, y), kLight, 1);
    std::string lbl = format(v, ydec);
    TextSize ts = measure(lbl, fs, th);
    text(img, lbl, cv::Point(px0 - ri(8 * s) - ts.width, y + ts.height / 2), fs, kBlack, th);
  }
  if (chart.x_ticks.empty())
    for (double v = 0; v <= chart.x_max * (1 + 1e-9); v += xstep) {
      int x = ri(x_of(v));
      cv::line(img, cv::Point(x, py1), cv::Point(x, py1 + ri(5 * s)), kBlack, 1);
      text_centred(img, format(v, xdec), x, py1 + 18 * s, fs, kBlack, th);
    }
  for (const auto& [v, label] : chart.x_ticks) {
    int x = ri(x_of(v));
    cv::line(img, cv::Point(x, py1), cv::Point(x, py1 + ri(5 * s)), kBlack, 1);
    text_centred(img, label, x, py1 + 18 * s, fs, kBlack, th);
  }
  text_vertical(img, chart.y_label, 14 * s + 0.5 * measure("Xg", fs, th).height, 0.5 * (py0 + py1), fs, kBlack, th);
  text_centred(img, chart.x_label, 0.5 * (px0 + px1), py1 + 44 * s, fs, kBlack, th);
  cv::line(img, cv::Point(px0, py0), cv::Point(px0, py1), kBlack, 1);
  cv::line(img, cv::Point(px0, py1), cv::Point(px1, py1), kBlack, 1);
  // the series
  for (std::size_t i = 0; i < chart.series.size(); ++i) {
    const LineChart::Series& ser = chart.series[i];
    std::vector<cv::Point> pts;
    for (std::size_t k = 0; k < ser.x.size(); ++k) pts.emplace_back(ri(x_of(ser.x[k])), ri(y_of(ser.y[k])));
    if (pts.size() >= 2)
      cv::polylines(img, pts, false, rgb(colours[i % colours.size()]), std::max(2, 2 * th), cv::LINE_AA);
    else if (pts.size() == 1)
      cv::circle(img, pts[0], ri(3 * s), rgb(colours[i % colours.size()]), cv::FILLED);
    for (std::size_t k = 0; k < ser.lo.size(); ++k) {
      const cv::Scalar c = rgb(colours[i % colours.size()]);
      const int x = pts[k].x, y0 = ri(y_of(ser.lo[k])), y1 = ri(y_of(ser.hi[k])), w = ri(5 * s);
      cv::line(img, cv::Point(x, y0), cv::Point(x, y1), c, std::max(1, th), cv::LINE_AA);
      cv::line(img, cv::Point(x - w, y0), cv::Point(x + w, y0), c, std::max(1, th), cv::LINE_AA);
      cv::line(img, cv::Point(x - w, y1), cv::Point(x + w, y1), c, std::max(1, th), cv::LINE_AA);
      cv::circle(img, pts[k], ri(4 * s), c, cv::FILLED);
    }
  }
  if (chart.series.empty()) text_centred(img, "no data", 0.5 * (px0 + px1), 0.5 * (py0 + py1), fs, kGrey, th);
  return to_image(img);
}

void draw_line_chart(const LineChart& chart, const std::filesystem::path& png, int width, int height) {
  save_png(render_line_chart(chart, width, height), png);
}

// ---- region geometry ------------------------------------------------------------

bool valid_cell(const RegionCell& cell) {
  if (cell.band != Band::NegativeLock && cell.band != Band::Kickable &&
      cell.band != Band::PositiveLock)
    return false;
  int r = region_index(cell.region);
  if (r < 0 || r > 4) return false;
  int role = static_cast<int>(cell.rod);
  if (role < 0 || role >= kRodsPerTeam) return false;
  if (cell.rod == RodRole::Goalkeeper && (r == 0 || r == 4)) return false;
  return true;
}

std::vector<RegionCell> all_cells() {
  std::vector<RegionCell> cells;
  for (RodRole role : kRoles)
    for (int r = 0; r < 5; ++r)
      for (Band b : kBands) {
        RegionCell c{role, static_cast<Region>(r), b};
        if (valid_cell(c)) cells.push_back(c);
      }
  return cells;
}

std::string cell_name(const RegionCell& cell) {
  return std::string(rod_role_name(cell.rod)) + "/" + region_name(cell.region) + "/" +
         band_name(cell.band);
}

Rect cell_rect(const TableConfig& t, const RegionCell& cell) {
  if (!valid_cell(cell))
    throw std::invalid_argument("cell_rect: no such cell " + cell_name(cell));
  Rect rect;
  const double x = rod_x(t, Team::Robot, cell.rod);
  const double k = t.bands.kickable, o = t.bands.lock_outer;
  switch (cell.band) {
    case Band::NegativeLock: rect.x0 = x - o, rect.x1 = x - k; break;
    case Band::Kickable: rect.x0 = x - k, rect.x1 = x + k; break;
    case Band::PositiveLock: rect.x0 = x + k, rect.x1 = x + o; break;
    case Band::None: break;  // excluded by valid_cell
  }
  // regions of width w centred on y = 0 (index 0 = Right1 … 4 = Left1), the
  // outermost ones of the rod (the goalkeeper's are Right0 / Left0) to the wall
  const double w = t.regions.width, half = 0.5 * t.field.width;
  const int i = region_index(cell.region);
  const int lo = cell.rod == RodRole::Goalkeeper ? 1 : 0;
  const int hi = cell.rod == RodRole::Goalkeeper ? 3 : 4;
  rect.y0 = i == lo ? -half : std::clamp((i - 2.5) * w, -half, half);
  rect.y1 = i == hi ? half : std::clamp((i - 1.5) * w, -half, half);
  return rect;
}

std::optional<RegionCell> cell_at(const TableConfig& t, Vec2 p) {
  if (!(std::abs(p.y) <= 0.5 * t.field.width) || !(std::abs(p.x) <= 0.5 * t.field.length))
    return std::nullopt;
  for (RodRole role : kRoles) {
    Band b = band_of(t, p.x - rod_x(t, Team::Robot, role));
    if (b == Band::None) continue;
    std::optional<Region> r = region_of(t, role, p.y);
    if (!r) return std::nullopt;
    return RegionCell{role, *r, b};
  }
  return std::nullopt;
}

// ---- region maps -----------------------------------------------------------------

std::array<std::uint8_t, 3> region_map_colour(double fraction) {
  double f = std::isfinite(fraction) ? std::clamp(fraction, 0.0, 1.0) : 0.0;
  auto u8 = [](double v) { return static_cast<std::uint8_t>(std::clamp(ri(v), 0, 255)); };
  if (f <= 0.5) return {255, 255, u8(255 * (1 - 2 * f))};          // white → yellow
  double g = 2 * f - 1;                                              // yellow → red
  return {u8(255 - 35 * g), u8(255 * (1 - g)), 0};
}

namespace {

constexpr double kPixelsPerMetre = 700;

struct PanelLayout {
  int width = 0, height = 0;
  int field_left = 0, field_top = 0;  // pixel of (x_min, +W/2)
  double x_min = 0, y_max = 0;
};

PanelLayout panel_layout(const TableConfig& t) {
  PanelLayout l;
  const double depth = t.field.goal_depth;
  const double w = (t.field.length + 2 * depth) * kPixelsPerMetre;
  const double h = t.field.width * kPixelsPerMetre;
  l.field_left = 24;
  l.field_top = 66;
  l.width = l.field_left + ri(w) + 64;
  l.height = l.field_top + ri(h) + 84;
  l.x_min = -0.5 * t.field.length - depth;
  l.y_max = 0.5 * t.field.width;
  return l;
}

double luminance(const std::array<std::uint8_t, 3>& c) {
  return 0.299 * c[0] + 0.587 * c[1] + 0.114 * c[2];
}

// draws `label` inside the pixel box [x0, x1] × [y0, y1] if it fits,
// horizontally or else reading upwards; returns whether it was drawn
bool label_in_box(cv::Mat& img, const std::string& label, double x0, double x1, double y0,
                  double y1, const cv::Scalar& colour) {
  if (label.empty()) return false;
  const double bw = x1 - x0 - 3, bh = y1 - y0 - 3;
  for (double scale : {0.42, 0.36, 0.3}) {
    TextSize ts = measure(label, scale, 1);
    const double tw = ts.width, tht = ts.height + ts.baseline;
    if (tw <= bw && tht <= bh) {
      text_centred(img, label, 0.5 * (x0 + x1), 0.5 * (y0 + y1), scale, colour);
      return true;
    }
    if (ts.height + 2 <= bw && tw <= bh) {
      text_vertical(img, label, 0.5 * (x0 + x1), 0.5 * (y0 + y1), scale, colour);
      return true;
    }
  }
  return false;
}

void draw_panel(cv::Mat& img, const TableConfig& t, const RegionMap& panel, int ox, int oy) {
  const PanelLayout l = panel_layout(t);
  const double ppm = kPixelsPerMetre;
  auto px = [&](double x) { return ox + l.field_left + (x - l.x_min) * ppm; };
  auto py = [&](double y) { return oy + l.field_top + (l.y_max - y) * ppm; };
  auto pt = [&](double x, double y) { return cv::Point(ri(px(x)), ri(py(y))); };

  const double hl = 0.5 * t.field.length, hw = 0.5 * t.field.width;
  const double gw = 0.5 * t.field.goal_width, gd = t.field.goal_depth;

  // subtitle
  text_centred(img, panel.title, ox + 0.5 * l.width, oy + 18, 0.6, kBlack, 1);

  // goals, field, centre line
  const cv::Scalar goal_fill = rgb(200, 200, 200);
  cv::rectangle(img, pt(-hl - gd, gw), pt(-hl, -gw), goal_fill, cv::FILLED);
  cv::rectangle(img, pt(hl, gw), pt(hl + gd, -gw), goal_fill, cv::FILLED);
  cv::rectangle(img, pt(-hl - gd, gw), pt(-hl, -gw), kDark, 1);
  cv::rectangle(img, pt(hl, gw), pt(hl + gd, -gw), kDark, 1);
  cv::rectangle(img, pt(-hl, hw), pt(hl, -hw), rgb(214, 234, 214), cv::FILLED);
  cv::line(img, pt(0, hw), pt(0, -hw), rgb(245, 250, 245), 1, cv::LINE_AA);

  // the robot's rods: a thin line over the field (hidden by filled cells so
  // it never crosses a label), thick ends past the walls
  const double wall = t.field.wall_thickness;
  for (RodRole role : kRoles) {
    const double x = rod_x(t, Team::Robot, role);
    cv::line(img, pt(x, hw), pt(x, -hw), kGrey, 1, cv::LINE_AA);
    cv::line(img, pt(x, hw + wall), pt(x, hw), kDark, 3);
    cv::line(img, pt(x, -hw), pt(x, -hw - wall), kDark, 3);
    text_centred(img, rod_role_name(role), px(x), py(hw + wall) - 10, 0.4, kDark);
  }

  // cell fills, then the start region in black
  auto box = [&](const Rect& r) { return cv::Rect(pt(r.x0, r.y1), pt(r.x1, r.y0)); };
  for (const RegionMap::Entry& e : panel.cells) {
    std::array<std::uint8_t, 3> c = region_map_colour(e.value / panel.max_value);
    cv::rectangle(img, box(cell_rect(t, e.cell)), rgb(c), cv::FILLED);
  }
  if (panel.highlight) cv::rectangle(img, box(cell_rect(t, *panel.highlight)), kBlack, cv::FILLED);

  // the grid of all cells
  for (const RegionCell& c : all_cells())
    cv::rectangle(img, box(cell_rect(t, c)), rgb(150, 150, 150), 1);


  // walls
  cv::rectangle(img, pt(-hl, hw), pt(hl, -hw), kDark, 2);

  // cell labels (after the rods so they stay readable)
  for (const RegionMap::Entry& e : panel.cells) {
    if (panel.highlight && *panel.highlight == e.cell) continue;
    std::array<std::uint8_t, 3> c = region_map_colour(e.value / panel.max_value);
    Rect r = cell_rect(t, e.cell);
    label_in_box(img, e.label, px(r.x0), px(r.x1), py(r.y1), py(r.y0),
                 luminance(c) < 140 ? kWhite : kBlack);
  }
  if (panel.highlight) {
    for (const RegionMap::Entry& e : panel.cells)
      if (e.cell == *panel.highlight) {
        Rect r = cell_rect(t, e.cell);
        label_in_box(img, e.label, px(r.x0), px(r.x1), py(r.y1), py(r.y0), kWhite);
      }
  }

  // orientation: left (+y) at the top, right (−y) at the bottom, goals
  const double side_x = px(hl + gd) + 8;
  text(img, "left", cv::Point(ri(side_x), ri(py(hw)) + 12), 0.4, kDark);
  text(img, "(+y)", cv::Point(ri(side_x), ri(py(hw)) + 28), 0.35, kGrey);
  text(img, "right", cv::Point(ri(side_x), ri(py(-hw)) - 20), 0.4, kDark);
  text(img, "(-y)", cv::Point(ri(side_x), ri(py(-hw)) - 4), 0.35, kGrey);
  const double below = py(-hw - wall) + 12;
  text_centred(img, "robot goal", px(-hl - 0.5 * gd) + 30, below, 0.42, kDark);
  text_centred(img, "opponent goal", px(hl + 0.5 * gd) - 40, below, 0.42, kDark);
  text_centred(img, "x ->", px(0), below, 0.4, kGrey);

  // colour bar with 0 and max_value, and the start-region swatch
  const int bar_y = ri(below) + 26, bar_h = 14, bar_w = 240;
  const int bar_x = ri(px(-hl)) + 40;
  text(img, "0", cv::Point(bar_x - 8 - measure("0", 0.4, 1).width, bar_y + bar_h - 2), 0.4, kBlack);
  for (int i = 0; i < bar_w; ++i) {
    std::array<std::uint8_t, 3> c = region_map_colour(static_cast<double>(i) / (bar_w - 1));
    cv::line(img, cv::Point(bar_x + i, bar_y), cv::Point(bar_x + i, bar_y + bar_h - 1), rgb(c), 1);
  }
  cv::rectangle(img, cv::Rect(bar_x - 1, bar_y - 1, bar_w + 2, bar_h + 2), kGrey, 1);
  text(img, format_g(panel.max_value), cv::Point(bar_x + bar_w + 8, bar_y + bar_h - 2), 0.4, kBlack);
  int x = bar_x + bar_w + 16 + measure(format_g(panel.max_value), 0.4, 1).width + 30;
  cv::rectangle(img, cv::Rect(x, bar_y, 40, bar_h), rgb(214, 234, 214), cv::FILLED);
  cv::rectangle(img, cv::Rect(x, bar_y, 40, bar_h), kGrey, 1);
  text(img, "not counted", cv::Point(x + 48, bar_y + bar_h - 2), 0.4, kBlack);
  x += 48 + measure("not counted", 0.4, 1).width + 30;
  if (panel.highlight) {
    cv::rectangle(img, cv::Rect(x, bar_y, 40, bar_h), kBlack, cv::FILLED);
    text(img, "start region (" + cell_name(*panel.highlight) + ")",
         cv::Point(x + 48, bar_y + bar_h - 2), 0.4, kBlack);
  }
}

}  // namespace

Image render_region_maps(const TableConfig& t, const std::vector<RegionMap>& panels,
                         const std::string& title) {
  if (panels.empty()) throw std::invalid_argument("region maps '" + title + "': no panels");
  for (const RegionMap& p : panels) {
    if (!(p.max_value > 0))
      throw std::invalid_argument("region map '" + p.title + "': max_value must be positive");
    for (const RegionMap::Entry& e : p.cells)
      if (!valid_cell(e.cell))
        throw std::invalid_argument("region map '" + p.title + "': no such cell " +
                                    cell_name(e.cell));
    if (p.highlight && !valid_cell(*p.highlight))
      throw std::invalid_argument("region map '" + p.title + "': no such cell " +
                                  cell_name(*p.highlight));
  }
  const int n = static_cast<int>(panels.size());
  const int cols = n == 4 ? 2 : std::min(n, 3);
  const int rows = (n + cols - 1) / cols;
  const PanelLayout l = panel_layout(t);
  const int title_h = title.empty() ? 8 : 48;
  cv::Mat img(title_h + rows * l.height, cols * l.width, CV_8UC3, kWhite);
  if (!title.empty()) text_centred(img, title, 0.5 * img.cols, 24, 0.8, kBlack, 2);
  for (int i = 0; i < n; ++i)
    draw_panel(img, t, panels[static_cast<std::size_t>(i)], (i % cols) * l.width,
               title_h + (i / cols) * l.height);
  return to_image(img);
}

void draw_region_maps(const TableConfig& t, const std::vector<RegionMap>& panels,
                      const std::string& title, const std::filesystem::path& png) {
  save_png(render_region_maps(t, panels, title), png);
}

Image read_plot_png(const std::filesystem::path& png) {
  cv::Mat bgr = cv::imread(png.string(), cv::IMREAD_COLOR);
  if (bgr.empty()) throw std::runtime_error(png.string() + ": cannot read or decode the image");
  return to_image(bgr);
}

}  // namespace kicker
