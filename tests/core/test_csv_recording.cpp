// CsvWriter's empty cell for a missing (non-finite) value, and reading a recording whose
// writer was cut short: the partial last line is dropped and said so.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

#include "bioaware/core/csv.hpp"
#include "test_util.hpp"

namespace bioaware {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(CsvWriter, NonFiniteValuesAreEmptyCellsNotNan) {
  const std::string path = ::testing::TempDir() + "/bioaware_csv_nan.csv";
  {
    CsvWriter w(path, {"t_s", "inertia_kgm2"});
    w.row({0.0, std::numeric_limits<double>::quiet_NaN()});
    w.row({1.0, std::numeric_limits<double>::infinity()});
    w.row({2.0, 0.25});
  }
  EXPECT_EQ(slurp(path), "t_s,inertia_kgm2\n0,\n1,\n2,0.25\n");
  const auto t = CsvTable::read(path);
  EXPECT_TRUE(t.isEmpty(0, 1));
  EXPECT_FALSE(t.isEmpty(2, 1));
  EXPECT_EQ(t.number(2, 1), 0.25);
  test::expectInputError([&] { t.number(0, 1); }, "bioaware_csv_nan.csv:2", "inertia_kgm2");
  std::remove(path.c_str());
}

TEST(CsvTable, RecordingDropsOnlyAnUnterminatedLastLine) {
  const auto whole = CsvTable::parseRecording("a,b\n1,2\n3,4\n", "rec.csv");
  EXPECT_EQ(whole.rows(), 2u);
  EXPECT_FALSE(whole.partialLineDropped());
  const auto cut = CsvTable::parseRecording("a,b\n1,2\n3,4\n5,6.12", "rec.csv");  // killed mid-row
  EXPECT_EQ(cut.rows(), 2u);
  EXPECT_TRUE(cut.partialLineDropped());
  EXPECT_EQ(cut.number(1, 1), 4.0);
  const auto header_only = CsvTable::parseRecording("a,b\n", "rec.csv");
  EXPECT_EQ(header_only.rows(), 0u);
  // The plain reader would take the cut number as a value: why recordings need their reader.
  EXPECT_EQ(CsvTable::parse("a,b\n1,2\n3,4\n5,6.12", "rec.csv").rows(), 3u);
  test::expectInputError([] { CsvTable::parseRecording("a,", "rec.csv"); }, "rec.csv", "header");
}

}  // namespace
}  // namespace bioaware
