// Whole-file reading at the boundary: a directory is named as one (not "no such file" nor an
// "empty file"), by the CSV and YAML readers, the CSV writer and the model search alike; and
// the clamp of a request beyond limits (core/limits.hpp), refused with its words otherwise.
#include "bioaware/core/text_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "bioaware/core/csv.hpp"
#include "bioaware/core/limits.hpp"
#include "bioaware/core/model_path.hpp"
#include "bioaware/core/yaml.hpp"
#include "test_util.hpp"

namespace bioaware {
namespace {
namespace fs = std::filesystem;

TEST(TextFile, ADirectoryIsNamedAsOne) {
  const std::string dir = fs::temp_directory_path().string();
  test::expectInputError([&] { readTextFile(dir); }, dir, "is a directory, not a file");
  test::expectInputError([&] { CsvTable::read(dir); }, dir, "is a directory");
  test::expectInputError([&] { CsvTable::readRecording(dir); }, dir, "is a directory");
  test::expectInputError([&] { yaml::loadFile(dir); }, dir, "is a directory");
  test::expectInputError([&] { CsvWriter(dir, {"a"}); }, dir, "is a directory");
  test::expectInputError([&] { findModel(dir, "--model"); }, "--model", "is a directory, not a model file");
  test::expectInputError([] { readTextFile("/no/such/file.csv"); }, "/no/such/file.csv", "cannot open the file: no such file");
}

TEST(TextFile, AFileIsReadWhole) {
  const fs::path p = fs::temp_directory_path() / "bioaware_text_file.txt";
  {
    std::ofstream out(p, std::ios::binary);
    out << "a,b\n1,2\n" << std::string("\0z", 2);
  }
  EXPECT_EQ(readTextFile(p.string()), std::string("a,b\n1,2\n\0z", 10));
  fs::remove(p);
}

TEST(Limits, WithinLimitsClampsOnlyWhenAsked) {
  bool clamped = true;
  EXPECT_EQ(withinLimits(0.5, {0.0, 1.0}, false, clamped, "k", "stiffness", "N/mm", "the FYD"), 0.5);
  EXPECT_FALSE(clamped);
  EXPECT_EQ(withinLimits(5.0, {0.0, 1.0}, true, clamped, "k", "stiffness", "N/mm", "the FYD"), 1.0);
  EXPECT_TRUE(clamped);
  try {
    withinLimits(5.0, {0.0, 1.0}, false, clamped, "k", "stiffness", "N/mm", "the FYD");
    ADD_FAILURE() << "not refused";
  } catch (const BeyondLimitsError& e) {
    EXPECT_EQ(std::string(e.what()), "k: stiffness 5 N/mm beyond the FYD's 0\xE2\x80\x93" "1 N/mm");
  }
  // No nearest limit to a NaN or an infinity: refused (a plain InputError) even with clamp.
  for (double bad : {std::nan(""), HUGE_VAL}) {
    try {
      withinLimits(bad, {0.0, 1.0}, true, clamped, "k", "stiffness", "N/mm", "the FYD");
      ADD_FAILURE() << "clamped " << bad;
    } catch (const BeyondLimitsError&) {
      ADD_FAILURE() << "a non-finite value is no request beyond limits";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("finite"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace bioaware
