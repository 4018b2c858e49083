#include "exporters/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/atomic_file.h"
#include "exporters/internal/png.h"

namespace reactgan {

namespace {

// 5x7 glyphs, one byte a row (bit 4 is the left column). Lower case is drawn as upper.
struct Glyph {
  char c;
  uint8_t rows[7];
};
constexpr Glyph kFont[] = {
    {'0', {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E}},
    {'1', {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E}},
    {'2', {0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F}},
    {'3', {0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E}},
    {'4', {0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02}},
    {'5', {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E}},
    {'6', {0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E}},
    {'7', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08}},
    {'8', {0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E}},
    {'9', {0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C}},
    {'A', {0x0E, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11}},
    {'B', {0x1E, 0x11, 0x11, 0x1E, 0x11, 0x11, 0x1E}},
    {'C', {0x0E, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0E}},
    {'D', {0x1C, 0x12, 0x11, 0x11, 0x11, 0x12, 0x1C}},
    {'E', {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F}},
    {'F', {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x10}},
    {'G', {0x0E, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0F}},
    {'H', {0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11}},
    {'I', {0x0E, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E}},
    {'J', {0x07, 0x02, 0x02, 0x02, 0x02, 0x12, 0x0C}},
    {'K', {0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11}},
    {'L', {0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1F}},
    {'M', {0x11, 0x1B, 0x15, 0x15, 0x11, 0x11, 0x11}},
    {'N', {0x11, 0x11, 0x19, 0x15, 0x13, 0x11, 0x11}},
    {'O', {0x0E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}},
    {'P', {0x1E, 0x11, 0x11, 0x1E, 0x10, 0x10, 0x10}},
    {'Q', {0x0E, 0x11, 0x11, 0x11, 0x15, 0x12, 0x0D}},
    {'R', {0x1E, 0x11, 0x11, 0x1E, 0x14, 0x12, 0x11}},
    {'S', {0x0F, 0x10, 0x10, 0x0E, 0x01, 0x01, 0x1E}},
    {'T', {0x1F, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04}},
    {'U', {0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}},
    {'V', {0x11, 0x11, 0x11, 0x11, 0x11, 0x0A, 0x04}},
    {'W', {0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0A}},
    {'X', {0x11, 0x11, 0x0A, 0x04, 0x0A, 0x11, 0x11}},
    {'Y', {0x11, 0x11, 0x11, 0x0A, 0x04, 0x04, 0x04}},
    {'Z', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1F}},
    {'.', {0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C}},
    {'-', {0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00}},
    {':', {0x00, 0x0C, 0x0C, 0x00, 0x0C, 0x0C, 0x00}},
    {'_', {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x1F}},
    {'/', {0x00, 0x01, 0x02, 0x04, 0x08, 0x10, 0x00}},
    {'(', {0x02, 0x04, 0x08, 0x08, 0x08, 0x04, 0x02}},
    {')', {0x08, 0x04, 0x02, 0x02, 0x02, 0x04, 0x08}},
    {'%', {0x18, 0x19, 0x02, 0x04, 0x08, 0x13, 0x03}},
    {'+', {0x00, 0x04, 0x04, 0x1F, 0x04, 0x04, 0x00}},
    {'=', {0x00, 0x00, 0x1F, 0x00, 0x1F, 0x00, 0x00}},
    {'^', {0x04, 0x0A, 0x11, 0x00, 0x00, 0x00, 0x00}},
    {',', {0x00, 0x00, 0x00, 0x00, 0x0C, 0x04, 0x08}},
    {' ', {0, 0, 0, 0, 0, 0, 0}},
};
constexpr uint8_t kUnknownGlyph[7] = {0x1F, 0x11, 0x11, 0x11, 0x11, 0x11, 0x1F};
constexpr int kScale = 2;             // pixels per font dot
constexpr int kAdvance = 6 * kScale;  // a glyph and its gap
constexpr int kTextHeight = 7 * kScale;
constexpr Rgb kInk = {40, 40, 40}, kGrid = {225, 225, 225}, kPaper = {255, 255, 255};

const uint8_t* glyph_rows(char c) {
  const char upper = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  for (const Glyph& glyph : kFont)
    if (glyph.c == upper) return glyph.rows;
  return kUnknownGlyph;
}

class Canvas {
 public:
  Canvas(int width, int height) {
    image_.width = width, image_.height = height;
    image_.rgb.assign(static_cast<size_t>(width) * height * 3, 255);
  }
  void pixel(int x, int y, const Rgb& color) {
    if (x < 0 || y < 0 || x >= image_.width || y >= image_.height) return;
    std::copy(color.begin(), color.end(),
              image_.rgb.begin() + (static_cast<size_t>(y) * image_.width + x) * 3);
  }
  void rectangle(int x0, int y0, int x1, int y1, const Rgb& color) {
    for (int y = std::min(y0, y1); y <= std::max(y0, y1); ++y)
      for (int x = std::min(x0, x1); x <= std::max(x0, x1); ++x) pixel(x, y, color);
  }
  // Two pixels thick (Bresenham, doubled downwards).
  void line(int x0, int y0, int x1, int y1, const Rgb& color) {
    const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
    const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
    int error = dx + dy;
    for (;;) {
      pixel(x0, y0, color), pixel(x0, y0 + 1, color);
      if (x0 == x1 && y0 == y1) break;
      const int twice = 2 * error;
      if (twice >= dy) error += dy, x0 += sx;
      if (twice <= dx) error += dx, y0 += sy;
    }
  }
  // Text with its top-left corner at (x, y).
  void text(int x, int y, const std::string& text, const Rgb& color) {
    for (char c : text) {
      const uint8_t* rows = glyph_rows(c);
      for (int row = 0; row < 7; ++row)
        for (int column = 0; column < 5; ++column)
          if (rows[row] & (0x10 >> column))
            rectangle(x + column * kScale, y + row * kScale, x + column * kScale + kScale - 1,
                      y + row * kScale + kScale - 1, color);
      x += kAdvance;
    }
  }
  void centred_text(int centre_x, int y, const std::string& text, const Rgb& color) {
    this->text(centre_x - static_cast<int>(text.size()) * kAdvance / 2, y, text, color);
  }
  Image take() { return std::move(image_); }

 private:
  Image image_;
};

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

// A round top for the y axis just above the largest value: 1, 2, 2.5 or 5 times a power of ten.
double nice_top(double largest) {
  if (!(largest > 0) || !std::isfinite(largest)) return 1.0;
  const double power = std::pow(10.0, std::floor(std::log10(largest)));
  for (double step : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (step * power >= largest * 1.0001) return step * power;
  return 10 * power;
}

double largest_value(const Chart& chart) {
  double largest = 0;
  for (const Series& series : chart.series)
    for (double value : series.values)
      if (std::isfinite(value)) largest = std::max(largest, value);
  return largest;
}

// Title, axes, y grid with labels, axis labels and the legend; returns the plot area.
PlotFrame draw_frame(Canvas& canvas, const Chart& chart, int width, int height) {
  PlotFrame frame;
  frame.left = 90, frame.top = 70, frame.right = width - 20, frame.bottom = height - 70;
  frame.y_max = nice_top(largest_value(chart));
  canvas.centred_text(width / 2, 10, chart.title, kInk);  // title, then legend and y label
  for (int tick = 0; tick <= 5; ++tick) {
    const double value = frame.y_max * tick / 5;
    const int y = frame.y_pixel(value);
    canvas.rectangle(frame.left, y, frame.right, y, tick == 0 ? kInk : kGrid);
    const std::string label = number(value);
    canvas.text(frame.left - 8 - static_cast<int>(label.size()) * kAdvance, y - kTextHeight / 2,
                label, kInk);
  }
  canvas.rectangle(frame.left, frame.top, frame.left + 1, frame.bottom, kInk);
  canvas.text(8, 38, chart.y_label, kInk);
  canvas.centred_text((frame.left + frame.right) / 2, height - 22, chart.x_label, kInk);
  // Legend: a swatch and the name per series, along the top right.
  int x = frame.right;
  for (auto series = chart.series.rbegin(); series != chart.series.rend(); ++series) {
    x -= static_cast<int>(series->name.size()) * kAdvance + 34;
    canvas.rectangle(x, 38, x + 14, 38 + 13, series->color);
    canvas.text(x + 20, 38, series->name, kInk);
  }
  return frame;
}

}  // namespace

Rgb Image::at(int x, int y) const {
  const size_t i = (static_cast<size_t>(y) * width + x) * 3;
  return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

int PlotFrame::y_pixel(double value) const {
  const double clamped = std::clamp(value, 0.0, y_max);
  return bottom - static_cast<int>(std::lround(clamped / y_max * (bottom - top)));
}

Image bar_chart(const Chart& chart, PlotFrame* frame_out, int width, int height) {
  Canvas canvas(width, height);
  const PlotFrame frame = draw_frame(canvas, chart, width, height);
  const int groups = std::max<int>(1, static_cast<int>(chart.groups.size()));
  const int bars = std::max<int>(1, static_cast<int>(chart.series.size()));
  const double group_width = static_cast<double>(frame.right - frame.left - 4) / groups;
  const double bar_width = group_width * 0.8 / bars;
  for (int g = 0; g < groups; ++g) {
    const double group_left = frame.left + 4 + g * group_width + group_width * 0.1;
    for (int s = 0; s < static_cast<int>(chart.series.size()); ++s) {
      const Series& series = chart.series[s];
      if (g >= static_cast<int>(series.values.size()) || !std::isfinite(series.values[g])) continue;
      const int x0 = static_cast<int>(group_left + s * bar_width);
      const int x1 = static_cast<int>(group_left + (s + 1) * bar_width) - 2;
      canvas.rectangle(x0, frame.y_pixel(series.values[g]), x1, frame.bottom - 1, series.color);
    }
    if (g < static_cast<int>(chart.groups.size())) {
      std::string label = chart.groups[g];
      const size_t fits = static_cast<size_t>(std::max(1.0, group_width / kAdvance));
      if (label.size() > fits) label.resize(fits);
      canvas.centred_text(static_cast<int>(group_left + group_width * 0.4), frame.bottom + 10,
                          label, kInk);
    }
  }
  if (frame_out) *frame_out = frame;
  return canvas.take();
}

Image line_chart(const Chart& chart, PlotFrame* frame_out, int width, int height) {
  Canvas canvas(width, height);
  const PlotFrame frame = draw_frame(canvas, chart, width, height);
  size_t points = 1;
  for (const Series& series : chart.series) points = std::max(points, series.values.size());
  auto x_pixel = [&](size_t i) {
    return points < 2
               ? frame.left
               : frame.left + static_cast<int>(std::lround(static_cast<double>(i) / (points - 1) *
                                                           (frame.right - frame.left)));
  };
  for (int tick = 0; tick <= 4; ++tick) {  // x = 1..points
    const size_t i = (points - 1) * tick / 4;
    canvas.centred_text(x_pixel(i), frame.bottom + 10, std::to_string(i + 1), kInk);
  }
  for (const Series& series : chart.series)
    for (size_t i = 1; i < series.values.size(); ++i)
      if (std::isfinite(series.values[i - 1]) && std::isfinite(series.values[i]))
        canvas.line(x_pixel(i - 1), frame.y_pixel(series.values[i - 1]), x_pixel(i),
                    frame.y_pixel(series.values[i]), series.color);
  if (frame_out) *frame_out = frame;
  return canvas.take();
}

void write_png(const std::string& path, const Image& image) {
  write_file_atomically(path, encode_png_rgb(image.width, image.height, image.rgb));
}

Rgb series_color(int index) {
  static const Rgb colors[] = {{214, 39, 40},  {31, 119, 180}, {44, 160, 44},   {148, 103, 189},
                               {255, 127, 14}, {140, 86, 75},  {227, 119, 194}, {127, 127, 127}};
  return colors[index % 8];
}

}  // namespace reactgan
