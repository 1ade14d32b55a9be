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

TEST(Csv, ReadsWhatSpreadsheetsWrite) {
  // Excel's "CSV UTF-8": a byte-order mark and CRLF line ends.
  auto t = CsvTable::parse("\xEF\xBB\xBFsubject,correct\r\n1,0\r\n2,1\r\n", "excel.csv");
  EXPECT_EQ(t.header(), (std::vector<std::string>{"subject", "correct"}));
  EXPECT_EQ(t.numbers("subject"), (std::vector<double>{1, 2}));
  EXPECT_EQ(t.numbers("correct"), (std::vector<double>{0, 1}));
  // A spreadsheet of a locale with decimal commas saves ';'; a TSV has tabs.
  auto semi = CsvTable::parse("a;b\n1.5;2\n3;4\n", "semi.csv");
  EXPECT_EQ(semi.numbers("b"), (std::vector<double>{2, 4}));
  auto tsv = CsvTable::parse("a\tb\r\n1\t2\r\n", "t.tsv");
  EXPECT_EQ(tsv.numbers("a"), (std::vector<double>{1}));
  auto cr = CsvTable::parse("a,b\r1,2\r3,4\r", "mac.csv");
  EXPECT_EQ(cr.numbers("b"), (std::vector<double>{2, 4}));
  EXPECT_EQ(cr.line(1), 3u);
  auto quoted = CsvTable::parse("name,x\n\"Doe, J\",1\n\"say \"\"hi\"\"\",2\n", "q.csv");
  EXPECT_EQ(quoted.text(0, 0), "Doe, J");
  EXPECT_EQ(quoted.text(1, 0), "say \"hi\"");
  // Tabs beside commas are white space.
  EXPECT_EQ(CsvTable::parse("a,\tb\n1,\t2\n", "w.csv").numbers("b"), (std::vector<double>{2}));
}

TEST(Csv, AmbiguousDelimitersAreRefusedNamingTheFix) {
  test::expectInputError([] { CsvTable::parse("a;b\n1,5;2\n", "dec.csv"); }, "dec.csv:2", "delimiter ';' found; use ','");
  test::expectInputError([] { CsvTable::parse("a;b,c\n1;2,3\n", "mix.csv"); }, "mix.csv:1",
                         "delimiter ';' found; use ','");
  test::expectInputError([] { CsvTable::parse("a;b\n1;2;3\n", "n.csv"); }, "n.csv:2", "delimiter ';' found");
  test::expectInputError([] { CsvTable::parse("a\tb\n1,5\t2\n", "t.csv"); }, "t.csv:2", "delimiter tab found; use ','");
  test::expectInputError([] { CsvTable::parse("a;b\tc\n1;2\t3\n", "both.csv"); }, "both.csv:1", "';' and tab");
}

TEST(Csv, MissingColumnsNameTheNearMissOrTheHeader) {
  auto t = CsvTable::parse("Subject,repetiton,x\n1,2,3\n", "r.csv");
  test::expectInputError([&] { t.column("subject"); }, "r.csv", "found 'Subject': did you mean subject?");
  test::expectInputError([&] { t.column("repetition"); }, "r.csv", "did you mean repetition?");
  test::expectInputError([&] { t.column("correct"); }, "r.csv", "the header is 'Subject,repetiton,x'");
}

TEST(Csv, MessagesAreBoundedAndQuoteAtMostTheLine) {
  std::string wide = "a,b\n1,2\n";
  for (int i = 0; i < 20000; ++i) wide += "9,";
  wide += "9\n3,4\n";
  try {
    CsvTable::parse(wide, "wide.csv");
    FAIL();
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_LE(what.size(), kMaxErrorMessage + 8) << what;
    EXPECT_NE(what.find("wide.csv:3"), std::string::npos) << what;
    EXPECT_EQ(what.find("3,4"), std::string::npos) << "quotes a line beyond the offending one: " << what;
  }
  // A binary file (an image given as a CSV) stays one short line too.
  std::string binary = "a,b\n";
  for (int i = 0; i < 5000; ++i) binary += static_cast<char>(i % 256);
  try {
    CsvTable::parse(binary, "img.png").numbers("a");
    FAIL();
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_LE(what.size(), kMaxErrorMessage + 8);
    EXPECT_EQ(what.find('\n'), std::string::npos);
  }
}
