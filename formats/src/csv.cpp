#include "percept/formats/csv.hpp"

#include "percept/core/errors.hpp"

namespace percept::formats::csv {

std::string cell(std::string_view value, Guard guard) {
  std::string v(value);
  if (guard == Guard::formula && !v.empty() &&
      (v[0] == '=' || v[0] == '+' || v[0] == '-' || v[0] == '@' || v[0] == '\t' || v[0] == '\r'))
    v.insert(v.begin(), '\'');
  if (v.find_first_of(",\"\r\n") == std::string::npos) return v;
  std::string quoted = "\"";
  for (char c : v) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + '"';
}

std::string join(const std::vector<std::string>& values, Guard guard) {
  std::string out;
  for (std::size_t i = 0; i < values.size(); ++i)
    out.append(i ? "," : "").append(cell(values[i], guard));
  return out;
}

namespace {

constexpr std::string_view blank = " \t\r";

std::string trimmed(const std::string& s) {
  const auto a = s.find_first_not_of(blank);
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(blank) - a + 1);
}

// The reader's state between characters: one record under construction.
class Reader {
 public:
  Reader(const std::string& name, ReadOptions options) : name_(name), options_(options) {}

  std::vector<Record> run(std::string_view text) {
    if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
    for (std::size_t i = 0; i < text.size(); ++i) {
      const char c = text[i];
      const bool crlf = c == '\r' && i + 1 < text.size() && text[i + 1] == '\n';
      if (state_ == State::quoted) {
        if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
          cell_ += '"';
          ++i;
        } else if (c == '"') {
          state_ = State::after_quote;
        } else {
          if (c == '\n') ++line_;
          cell_ += c;
        }
        continue;
      }
      if (crlf) continue;  // the '\n' ends the record
      if (c == ',' || c == '\n') {
        end_cell();
        if (c == '\n') {
          end_record();
          ++line_;
        }
        continue;
      }
      if (state_ == State::after_quote) {
        if (blank.find(c) != std::string_view::npos) continue;
        throw RuntimeError(name_ + ": line " + std::to_string(line_) +
                           ": text after the closing quote of a cell");
      }
      started_ = true;
      if (c == '"' && (state_ == State::start || (options_.trim && trimmed(cell_).empty()))) {
        cell_.clear();
        quoted_ = true;
        quote_line_ = line_;
        state_ = State::quoted;
        continue;
      }
      cell_ += c;
      state_ = State::unquoted;
    }
    if (state_ == State::quoted)
      throw RuntimeError(name_ + ": line " + std::to_string(quote_line_) +
                         ": a quoted cell never closes");
    if (started_ || state_ != State::start || !cells_.empty()) {
      end_cell();
      end_record();
    }
    return std::move(records_);
  }

 private:
  enum class State { start, unquoted, quoted, after_quote };

  void end_cell() {
    cells_.push_back(options_.trim ? trimmed(cell_) : cell_);
    cell_.clear();
    state_ = State::start;
  }
  void end_record() {
    const bool is_blank = !quoted_ && cells_.size() == 1 && trimmed(cells_[0]).empty();
    if (!(options_.skip_blank && is_blank)) records_.push_back({record_line_, std::move(cells_)});
    cells_.clear();
    quoted_ = started_ = false;
    record_line_ = line_ + 1;
  }

  const std::string& name_;
  ReadOptions options_;
  State state_ = State::start;
  std::string cell_;
  std::vector<std::string> cells_;
  std::vector<Record> records_;
  bool quoted_ = false;   // the record holds a quoted cell (so it is not blank)
  bool started_ = false;  // a character of the record was read
  std::size_t line_ = 1, record_line_ = 1, quote_line_ = 1;
};

}  // namespace

std::vector<Record> parse(std::string_view text, const std::string& name, ReadOptions options) {
  return Reader(name, options).run(text);
}

}  // namespace percept::formats::csv
