// Charts put bars and lines where their values say, on a scale with a round top, and the
// PNG they are written to holds the image.
#include "exporters/plot.h"

#include <catch2/catch.hpp>
#include <fstream>

#include "tests/temp_dir.h"

using namespace reactgan;

namespace {

// The topmost row of colour in column x (the bar's or line's top), or -1.
int top_of(const Image& image, int x, const Rgb& color) {
  for (int y = 0; y < image.height; ++y)
    if (image.at(x, y) == color) return y;
  return -1;
}

// The runs of this colour along a row, as the middle column of each.
std::vector<int> runs_of(const Image& image, const Rgb& color, int row) {
  std::vector<int> middles;
  for (int x = 0; x < image.width; ++x) {
    if (image.at(x, row) != color) continue;
    const int first = x;
    while (x + 1 < image.width && image.at(x + 1, row) == color) ++x;
    middles.push_back((first + x) / 2);
  }
  return middles;
}

}  // namespace

TEST_CASE("bar charts draw each bar to its value on a round scale", "[exporters][plot]") {
  const Rgb red = series_color(0), blue = series_color(1);
  Chart chart;
  chart.title = "AFD";
  chart.groups = {"1", "2"};
  chart.series = {{"generated", blue, {0.03, 0.06}}, {"baseline", red, {0.09, NAN}}};
  PlotFrame frame;
  const Image image = bar_chart(chart, &frame);
  CHECK(frame.y_max == Approx(0.1));  // the round top above 0.09
  const int row = frame.bottom - 2;   // every bar reaches down to the axis
  // Blue in both groups, red in group 1 only (its group-2 value is NaN), red after blue.
  const std::vector<int> blue_bars = runs_of(image, blue, row), red_bars = runs_of(image, red, row);
  REQUIRE(blue_bars.size() == 2);
  REQUIRE(red_bars.size() == 1);
  CHECK(blue_bars[0] < red_bars[0]);
  CHECK(red_bars[0] < blue_bars[1]);
  CHECK(top_of(image, blue_bars[0], blue) == frame.y_pixel(0.03));
  CHECK(top_of(image, red_bars[0], red) == frame.y_pixel(0.09));
  // Heights in proportion: 0.06 is twice 0.03, to the pixel.
  const int height_1 = frame.bottom - top_of(image, blue_bars[0], blue);
  const int height_2 = frame.bottom - top_of(image, blue_bars[1], blue);
  CHECK(std::abs(height_2 - 2 * height_1) <= 1);
}

TEST_CASE("line charts pass through their points", "[exporters][plot]") {
  const Rgb green = series_color(2);
  Chart chart;
  chart.series = {{"fold 1", green, {0.2, 0.1, 0.05}}};
  PlotFrame frame;
  const Image image = line_chart(chart, &frame);
  CHECK(frame.y_max == Approx(0.25));  // a round top with room above 0.2
  CHECK(top_of(image, frame.left + 1, green) == Approx(frame.y_pixel(0.2)).margin(1));
  CHECK(top_of(image, frame.right - 1, green) == Approx(frame.y_pixel(0.05)).margin(1));
  const int middle = (frame.left + frame.right) / 2;
  CHECK(top_of(image, middle, green) == Approx(frame.y_pixel(0.1)).margin(1));
}

TEST_CASE("a chart's PNG has the image's size", "[exporters][plot]") {
  TempDir dir;
  Chart chart;
  chart.series = {{"x", series_color(0), {1, 2}}};
  chart.groups = {"a", "b"};
  write_png(dir.file("chart.png"), bar_chart(chart, nullptr, 320, 200));
  std::ifstream in(dir.file("chart.png"), std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  REQUIRE(bytes.size() > 33);
  CHECK(bytes.substr(1, 3) == "PNG");
  auto be32 = [&](size_t at) {
    return (static_cast<uint32_t>(static_cast<uint8_t>(bytes[at])) << 24) |
           (static_cast<uint32_t>(static_cast<uint8_t>(bytes[at + 1])) << 16) |
           (static_cast<uint32_t>(static_cast<uint8_t>(bytes[at + 2])) << 8) |
           static_cast<uint32_t>(static_cast<uint8_t>(bytes[at + 3]));
  };
  CHECK(be32(16) == 320);  // IHDR width, height
  CHECK(be32(20) == 200);
}
