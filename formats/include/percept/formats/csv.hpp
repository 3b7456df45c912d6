#pragma once
// The one CSV codec (docs/formats.md "CSV"): RFC 4180 cells and records. Lines end with "\n"
// (every table Percept writes always did); the reader takes LF or CRLF, a UTF-8 byte-order mark,
// and line breaks, commas and doubled quotes inside quoted cells.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace percept::formats::csv {

// formula: a cell that starts like a spreadsheet formula (= + - @, tab, carriage return) is
// prefixed with ' so that opening the file cannot run anything. For files a human opens in a
// spreadsheet (the responses export, the report's tables); none for files only programs read.
enum class Guard { none, formula };

// One cell: quoted (doubled inner quotes) when it holds a comma, a quote or a line break.
std::string cell(std::string_view value, Guard guard = Guard::none);

// Cells encoded and joined by commas, without the line end.
std::string join(const std::vector<std::string>& values, Guard guard = Guard::none);

struct Record {
  std::size_t line = 0;  // 1-based line of the file where the record starts
  std::vector<std::string> cells;
};

struct ReadOptions {
  bool trim = false;       // strip spaces, tabs and carriage returns around each cell
  bool skip_blank = true;  // leave out records that are only white space
};

// Every record of `text`. A quote that opens a cell (after white space, with trim) starts a
// quoted cell; elsewhere in an unquoted cell it is an ordinary character. Errors (a quoted cell
// that never closes, text after a closing quote) throw percept::RuntimeError naming `name` and
// the line.
std::vector<Record> parse(std::string_view text, const std::string& name, ReadOptions options = {});

}  // namespace percept::formats::csv
