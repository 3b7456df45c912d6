// The CSV codec (docs/formats.md "CSV"): RFC 4180 cells, the formula guard, and a reader that a
// line-by-line comma splitter would get wrong (line breaks and commas inside quoted cells).
#include <gtest/gtest.h>

#include "percept/core/errors.hpp"
#include "percept/formats/csv.hpp"

namespace csv = percept::formats::csv;

namespace {

std::vector<std::vector<std::string>> cells_of(const std::string& text, csv::ReadOptions o = {}) {
  std::vector<std::vector<std::string>> out;
  for (auto& r : csv::parse(text, "t.csv", o)) out.push_back(r.cells);
  return out;
}

using Rows = std::vector<std::vector<std::string>>;

}  // namespace

TEST(CsvWrite, QuotesOnlyWhenNeeded) {
  EXPECT_EQ(csv::cell("plain"), "plain");
  EXPECT_EQ(csv::cell(""), "");
  EXPECT_EQ(csv::cell("a,b"), "\"a,b\"");
  EXPECT_EQ(csv::cell("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv::cell("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csv::cell("cr\r"), "\"cr\r\"");
  EXPECT_EQ(csv::cell("-2"), "-2");  // no guard: files only programs read keep numbers as written
  EXPECT_EQ(csv::join({"a", "", "b,c"}), "a,,\"b,c\"");
}

// The responses export pins these (formerly server::csv_cell).
TEST(CsvWrite, FormulaGuardDefusesSpreadsheetFormulas) {
  const auto g = csv::Guard::formula;
  EXPECT_EQ(csv::cell("plain", g), "plain");
  EXPECT_EQ(csv::cell("=1+2", g), "'=1+2");
  EXPECT_EQ(csv::cell("+cmd", g), "'+cmd");
  EXPECT_EQ(csv::cell("-2", g), "'-2");
  EXPECT_EQ(csv::cell("@SUM(A1)", g), "'@SUM(A1)");
  EXPECT_EQ(csv::cell("\tx", g), "'\tx");
  EXPECT_EQ(csv::cell("\rx", g), "\"'\rx\"");
  EXPECT_EQ(csv::cell("a,b", g), "\"a,b\"");
  EXPECT_EQ(csv::cell("=HYPERLINK(\"x\")", g), "\"'=HYPERLINK(\"\"x\"\")\"");
  EXPECT_EQ(csv::join({"=a", "b"}, g), "'=a,b");
}

TEST(CsvRead, QuotedCellsMayHoldCommasQuotesAndLineBreaks) {
  const std::string text =
      "id,note\n\"a,1\",\"line one\nline two\"\n\"say \"\"hi\"\"\",x\r\ny,\"\r\n\"\n";
  const auto records = csv::parse(text, "t.csv");
  ASSERT_EQ(records.size(), 4u);
  EXPECT_EQ(records[1].cells, (std::vector<std::string>{"a,1", "line one\nline two"}));
  EXPECT_EQ(records[2].cells, (std::vector<std::string>{"say \"hi\"", "x"}));
  EXPECT_EQ(records[3].cells, (std::vector<std::string>{"y", "\r\n"}));
  // Lines of the file where each record starts (the second record spans lines 2 and 3).
  EXPECT_EQ(records[0].line, 1u);
  EXPECT_EQ(records[1].line, 2u);
  EXPECT_EQ(records[2].line, 4u);
  EXPECT_EQ(records[3].line, 5u);
}

TEST(CsvRead, EmptyFieldsAndLineEnds) {
  EXPECT_EQ(cells_of("a,,c\n,,\n"), (Rows{{"a", "", "c"}, {"", "", ""}}));
  EXPECT_EQ(cells_of("a,b\r\nc,d"), (Rows{{"a", "b"}, {"c", "d"}}));  // CRLF, no final line end
  EXPECT_EQ(cells_of("a,\n"), (Rows{{"a", ""}}));
  EXPECT_EQ(cells_of("\"\"\n"), (Rows{{""}}));  // a quoted empty cell is a record, not a blank line
  EXPECT_EQ(cells_of(""), Rows{});
  EXPECT_EQ(cells_of("a\n\n  \nb\n"), (Rows{{"a"}, {"b"}}));  // blank lines are skipped
  EXPECT_EQ(cells_of("a\n\nb\n", {.trim = false, .skip_blank = false}), (Rows{{"a"}, {""}, {"b"}}));
}

TEST(CsvRead, ByteOrderMarkIsNotPartOfTheFirstCell) {
  EXPECT_EQ(cells_of("\xEF\xBB\xBFid,x\n1,2\n"), (Rows{{"id", "x"}, {"1", "2"}}));
}

TEST(CsvRead, TrimAndQuotesAfterWhiteSpace) {
  EXPECT_EQ(cells_of(" a , \"b,c\" ,d\t\r\n", {.trim = true}), (Rows{{"a", "b,c", "d"}}));
  EXPECT_EQ(cells_of(" a ,b\n"), (Rows{{" a ", "b"}}));
  EXPECT_EQ(cells_of("ab\"c,d\n"), (Rows{{"ab\"c", "d"}}));  // a quote inside a cell is a character
}

TEST(CsvRead, RoundTrip) {
  const std::vector<std::string> values = {"plain",      "",         "a,b",      "q\"uote",
                                           "two\nlines", "cr\r\nlf", " spaced ", "=f()"};
  const std::string text = csv::join(values) + "\n" + csv::join({"x", "y"}) + "\n";
  const auto records = csv::parse(text, "t.csv");
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0].cells, values);
  EXPECT_EQ(records[1].cells, (std::vector<std::string>{"x", "y"}));
}

TEST(CsvRead, ErrorsNameTheFileAndLine) {
  try {
    csv::parse("a,b\nc,\"open\nstill open\n", "data.csv");
    FAIL() << "no error";
  } catch (const percept::RuntimeError& e) {
    EXPECT_STREQ(e.what(), "data.csv: line 2: a quoted cell never closes");
  }
  try {
    csv::parse("a,\"b\"c\n", "data.csv");
    FAIL() << "no error";
  } catch (const percept::RuntimeError& e) {
    EXPECT_STREQ(e.what(), "data.csv: line 1: text after the closing quote of a cell");
  }
}
