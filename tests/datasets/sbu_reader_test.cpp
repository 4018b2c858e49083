#include "datasets/sbu_reader.h"

#include <catch2/catch.hpp>
#include <fstream>

#include "core/error.h"
#include "datasets/sbu_format.h"
#include "datasets/sbu_writer.h"
#include "datasets/synthetic.h"
#include "tests/temp_dir.h"

using namespace reactgan;

namespace {
void write_text(const std::string& path, const std::string& text) {
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  std::ofstream(path) << text;
}

std::string valid_line(int frame) {
  std::string line = std::to_string(frame);
  for (int i = 0; i < 90; ++i) line += ",0." + std::to_string(100 + i);
  return line + "\n";
}

// The error message of reading path, or "" when it reads.
std::string read_error(const std::string& path) {
  try {
    read_sbu_file(path, 15.0f);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}
}  // namespace

TEST_CASE("SBU unit conversion follows the README's formula", "[datasets][sbu]") {
  const Eigen::Vector3f m = sbu_format::to_metres(0.25f, 0.5f, 1.953125f);
  CHECK(m.x() == Approx(0.64));  // (1280 - 640) mm
  CHECK(m.y() == Approx(0.0).margin(1e-6));
  CHECK(m.z() == Approx(2.5));  // 10000 * 1.953125 / 7.8125 mm
  const Eigen::Vector3f back = sbu_format::from_metres(m);
  CHECK(back.x() == Approx(0.25));
  CHECK(back.z() == Approx(1.953125));
}

TEST_CASE("class ids and names", "[datasets][sbu]") {
  CHECK(sbu_format::class_name(3) == "kicking");
  CHECK(sbu_format::class_id_from_name("08") == 8);
  CHECK(sbu_format::class_id_from_name("punch") == 8);
  CHECK(sbu_format::class_id_from_name("hugging") == 6);
  CHECK(sbu_format::class_id_from_name("09") == 0);
  CHECK(sbu_format::paper_class_ids().size() == 6);
}

TEST_CASE("a written SBU file reads back with its layout metadata", "[datasets][sbu]") {
  TempDir dir;
  SynthOptions options;
  const Interaction original = synthesise_interaction(options, "s03s04", 8, 1);
  const std::string path = dir.file("s03s04/08/002/skeleton_pos.txt");
  write_sbu_file(path, original, 350);
  const Interaction read = read_sbu_file(path, 15.0f);
  CHECK(read.set_name == "s03s04");
  CHECK(read.subject_a == 3);
  CHECK(read.subject_b == 4);
  CHECK(read.label == 8);
  CHECK(read.sequence == "002");
  CHECK(read.source_path == path);
  REQUIRE(read.a.frames == original.a.frames);
  REQUIRE(read.a.joints == 15);
  for (size_t i = 0; i < read.a.positions.size(); ++i) {
    REQUIRE(read.a.positions[i] == Approx(original.a.positions[i]).margin(1e-6));
    REQUIRE(read.b.positions[i] == Approx(original.b.positions[i]).margin(1e-6));
  }
}

TEST_CASE("bad SBU files give errors naming the file and line", "[datasets][sbu]") {
  TempDir dir;
  const std::string path = dir.file("bad.txt");

  write_text(path, valid_line(1) + valid_line(2) + "3,0.1,0.2\n");
  std::string error = read_error(path);
  CHECK_THAT(error, Catch::Contains(path + ":3:") && Catch::Contains("expected 91") &&
                        Catch::Contains("found 3"));

  std::string line = valid_line(2);
  line.replace(line.find(",0.105"), 6, ",abc");
  write_text(path, valid_line(1) + line);
  error = read_error(path);
  CHECK_THAT(error, Catch::Contains(path + ":2:") && Catch::Contains("'abc' is not a number"));

  for (const char* bad : {"nan", "inf", "-inf"}) {
    std::string with_bad = valid_line(1);
    with_bad.replace(with_bad.find(",0.150"), 6, std::string(",") + bad);
    write_text(path, with_bad);
    error = read_error(path);
    CHECK_THAT(error, Catch::Contains(path + ":1:") && Catch::Contains("finite"));
  }

  write_text(path, "");
  CHECK_THAT(read_error(path), Catch::Contains(path) && Catch::Contains("no frames"));
  write_text(path, "\n  \n");
  CHECK_THAT(read_error(path), Catch::Contains("no frames"));
  CHECK_THAT(read_error(dir.file("missing.txt")),
             Catch::Contains("missing.txt") && Catch::Contains("no such file"));

  write_text(path, valid_line(1) + "\r\n" + valid_line(2));  // CRLF and blank lines are fine
  CHECK(read_error(path).empty());
  CHECK(read_sbu_file(path, 15.0f).a.frames == 2);
}

TEST_CASE("a dataset scan reports bad files and keeps the good ones", "[datasets][sbu]") {
  TempDir dir;
  SynthOptions options;
  options.sequences_per_class = 1;
  options.classes = {4};
  options.sets = {"s01s02", "s02s03"};
  write_sbu_dataset(synthesise_dataset(options), dir.path().string(), "test");
  write_text(dir.file("s01s02/04/002/skeleton_pos.txt"), "1,2,3\n");
  std::filesystem::create_directories(dir.path() / "s01s02" / "04" / "003");  // no file
  const DatasetScan scan = scan_sbu_dataset(dir.path().string(), 15.0f);
  CHECK(scan.interactions.size() == 2);
  REQUIRE(scan.bad_files.size() == 2);
  CHECK_THAT(scan.bad_files[0].reason, Catch::Contains("002/skeleton_pos.txt:1:"));
  CHECK_THAT(scan.bad_files[1].reason,
             Catch::Contains("003/skeleton_pos.txt") && Catch::Contains("no such file"));
}

TEST_CASE("scanning a missing or empty folder is an error naming it", "[datasets][sbu]") {
  TempDir dir;
  CHECK_THROWS_WITH(scan_sbu_dataset(dir.file("nowhere"), 15.0f),
                    Catch::Contains("nowhere") && Catch::Contains("no such folder"));
  CHECK_THROWS_WITH(scan_sbu_dataset(dir.path().string(), 15.0f),
                    Catch::Contains("no set folders"));
}
