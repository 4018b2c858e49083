#pragma once
// Charts as PNG images, for reports people would rather look at than tables: grouped bars
// (AFD per fold or class, with the baselines) and lines (training curves). Drawn into RGB
// pixels with a built-in 5x7 font, so there is no plotting dependency.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace reactgan {

using Rgb = std::array<uint8_t, 3>;

struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;  // rows top to bottom, 3 bytes a pixel
  Rgb at(int x, int y) const;
};

struct Series {
  std::string name;
  Rgb color;
  std::vector<double> values;  // bar charts: one per group; line charts: one per x = 1, 2, ...
};

struct Chart {
  std::string title, x_label, y_label;
  std::vector<std::string> groups;  // bar charts: the group under each set of bars
  std::vector<Series> series;
};

// Where a chart's plot area lies in its image, and its y scale (for tests and overlays).
struct PlotFrame {
  int left = 0, top = 0, right = 0, bottom = 0;  // pixels; bottom is y = 0
  double y_max = 1;
  int y_pixel(double value) const;
};

inline constexpr int kChartWidth = 900, kChartHeight = 480;

// One bar per series in each group, from y = 0. Values that are not finite are left out.
Image bar_chart(const Chart& chart, PlotFrame* frame = nullptr, int width = kChartWidth,
                int height = kChartHeight);
// One polyline per series over x = 1..n; series may differ in length.
Image line_chart(const Chart& chart, PlotFrame* frame = nullptr, int width = kChartWidth,
                 int height = kChartHeight);

// Written atomically (temp + rename).
void write_png(const std::string& path, const Image& image);

// Distinct colours for series: A-red and B-blue first, as the glTF stickmen.
Rgb series_color(int index);

}  // namespace reactgan
