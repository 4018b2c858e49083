// Hostile motion files: numbers that overflow after the unit conversion and frame rates
// that would resample to billions of frames are errors naming the file and line.
#include <sys/stat.h>

#include <catch2/catch.hpp>
#include <fstream>
#include <string>

#include "core/error.h"
#include "datasets/motion_io.h"
#include "datasets/sbu_reader.h"
#include "tests/temp_dir.h"

using namespace reactgan;

namespace {
std::string numbers(int count, const std::string& value) {
  std::string line;
  for (int i = 0; i < count; ++i) line += (i ? "," : "") + value;
  return line;
}
}  // namespace

TEST_CASE("values that overflow after conversion and absurd frame rates are refused",
          "[datasets][hostile]") {
  TempDir dir;
  const std::string sbu = dir.file("skeleton_pos.txt");
  std::ofstream(sbu) << "1," << numbers(90, "0.5") << "\n2," << numbers(89, "0.5") << ",3e38\n";
  CHECK_THROWS_WITH(read_sbu_file(sbu, 15.0f),
                    Catch::Contains("skeleton_pos.txt:2") && Catch::Contains("within 1e6"));

  const std::string csv = dir.file("a.csv");
  std::ofstream(csv) << numbers(45, "0.5") << "\n" << numbers(44, "0.5") << ",3e38\n";
  CHECK_THROWS_WITH(read_motion_csv(csv, 15.0f),
                    Catch::Contains("a.csv:2") && Catch::Contains("100 km"));

  const std::string json = dir.file("a.json");
  std::ofstream(json) << R"({"fps": 1e300, "a": [[)" << numbers(45, "0.5") << "]]}";
  CHECK_THROWS_WITH(read_interaction_json(json, 15.0f),
                    Catch::Contains("a.json") && Catch::Contains("0.1 to 10000"));
  std::ofstream(json) << R"({"fps": 1e-9, "a": [[)" << numbers(45, "0.5") << "]]}";
  CHECK_THROWS_WITH(read_interaction_json(json, 15.0f), Catch::Contains("0.1 to 10000"));
}

TEST_CASE("a FIFO named skeleton_pos.txt is refused, not read forever", "[datasets][hostile]") {
  TempDir dir;
  const std::string fifo = dir.file("skeleton_pos.txt");
  REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
  CHECK_THROWS_WITH(read_sbu_file(fifo, 15.0f), Catch::Contains("not a regular file"));
}

TEST_CASE("a CSV's byte order mark is no header, and a half-numeric first line is an error",
          "[datasets][hostile]") {
  TempDir dir;
  const std::string bom = dir.file("excel.csv");
  std::ofstream(bom) << "\xEF\xBB\xBF" << numbers(45, "0.5") << "\n" << numbers(45, "0.25") << "\n";
  const Motion with_bom = read_motion_csv(bom, 15.0f);
  CHECK(with_bom.frames == 2);  // the first frame is not taken for a header
  CHECK(with_bom.at(0, 0).x() == Approx(0.5f));
  const std::string header = dir.file("header.csv");
  std::ofstream(header) << "\xEF\xBB\xBF"
                        << "head_x,head_y\n"
                        << numbers(45, "0.5") << "\n";
  CHECK(read_motion_csv(header, 15.0f).frames == 1);
  const std::string broken = dir.file("broken.csv");
  std::ofstream(broken) << "0.5,zero," << numbers(43, "0.5") << "\n" << numbers(45, "0.5") << "\n";
  CHECK_THROWS_WITH(read_motion_csv(broken, 15.0f),
                    Catch::Contains("broken.csv:1") && Catch::Contains("not a number"));
}
