// CSV reading by column name, with the offending line in every error; and the writer.
#include "bioaware/core/csv.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "bioaware/core/time_series.hpp"
#include "test_util.hpp"

using namespace bioaware;

TEST(Csv, ColumnsByNameInAnyOrder) {
  auto t = CsvTable::parse("# comment\nb,a,extra\n1,2,x\n3,4,y\n", "log.csv");
  EXPECT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.numbers("a"), (std::vector<double>{2, 4}));
  EXPECT_EQ(t.numbers("b"), (std::vector<double>{1, 3}));
  EXPECT_EQ(t.line(1), 4u);
}

TEST(Csv, ErrorsNameLineAndColumn) {
  auto t = CsvTable::parse("a,b\n1,2\n3,nan\n4,zz\n", "log.csv");
  test::expectInputError([&] { t.numbers("c"); }, "log.csv", "missing column 'c'");
  test::expectInputError([&] { t.number(1, 1); }, "log.csv:3", "finite");
  test::expectInputError([&] { t.number(2, 1); }, "log.csv:4", "'zz'");
  test::expectInputError([] { CsvTable::parse("a,b\n1\n", "x.csv"); }, "x.csv:2", "expected 2 cells");
  test::expectInputError([] { CsvTable::parse("", "e.csv"); }, "e.csv", "header");
}

TEST(Csv, TimeSeriesWritesWhatItHolds) {
  TimeSeries ts({"x_m", "y_m"});
  ts.append(0.0, {1.0, 2.0});
  ts.append(0.5, {3.0, 4.0});
  const auto path = std::filesystem::temp_directory_path() / "bioaware_ts_test.csv";
  ts.writeCsv(path.string());
  auto back = CsvTable::read(path.string());
  EXPECT_EQ(back.header(), (std::vector<std::string>{"t_s", "x_m", "y_m"}));
  EXPECT_EQ(back.numbers("t_s"), ts.time());
  EXPECT_EQ(back.numbers("y_m"), ts.channel("y_m"));
  EXPECT_THROW(ts.append(1.0, {1.0}), std::invalid_argument);
  std::filesystem::remove(path);
}
