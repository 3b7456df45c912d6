#include "json_locate.hpp"

#include <nlohmann/json.hpp>

namespace percept::config::detail {
namespace {

// A minimal scanner over valid JSON: it only skips values and reads keys.
class Scanner {
 public:
  explicit Scanner(std::string_view text) : text_(text) {}

  std::size_t pos() const { return pos_; }

  void skip_space() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\n' ||
                                   text_[pos_] == '\r' || text_[pos_] == '\t'))
      ++pos_;
  }

  char peek() {
    skip_space();
    return pos_ < text_.size() ? text_[pos_] : '\0';
  }

  bool consume(char c) {
    if (peek() != c) return false;
    ++pos_;
    return true;
  }

  // Reads a string token (at '"') and returns its decoded value.
  std::string read_string() {
    const std::size_t start = pos_;
    ++pos_;
    while (pos_ < text_.size() && text_[pos_] != '"') pos_ += text_[pos_] == '\\' ? 2 : 1;
    ++pos_;
    return nlohmann::json::parse(text_.substr(start, pos_ - start)).get<std::string>();
  }

  void skip_value() {
    const char c = peek();
    if (c == '"') {
      read_string();
    } else if (c == '{' || c == '[') {
      const char close = c == '{' ? '}' : ']';
      ++pos_;
      if (consume(close)) return;
      do {
        if (c == '{') {
          peek();
          read_string();
          consume(':');
        }
        skip_value();
      } while (consume(','));
      consume(close);
    } else {
      while (pos_ < text_.size() && text_[pos_] != ',' && text_[pos_] != '}' &&
             text_[pos_] != ']' && text_[pos_] != ' ' && text_[pos_] != '\n' &&
             text_[pos_] != '\r' && text_[pos_] != '\t')
        ++pos_;
    }
  }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
};

}  // namespace

std::optional<std::size_t> locate(std::string_view text, const std::vector<std::string>& tokens) {
  Scanner s(text);
  for (const auto& token : tokens) {
    const char c = s.peek();
    if (c == '{') {
      s.consume('{');
      bool found = false;
      if (s.peek() != '}') {
        do {
          s.peek();
          const std::string key = s.read_string();
          s.consume(':');
          if (key == token) {
            found = true;
            break;
          }
          s.skip_value();
        } while (s.consume(','));
      }
      if (!found) return std::nullopt;
    } else if (c == '[') {
      s.consume('[');
      std::size_t index = 0;
      try {
        index = std::stoul(token);
      } catch (...) {
        return std::nullopt;
      }
      for (std::size_t i = 0; i < index; ++i) {
        if (s.peek() == ']') return std::nullopt;
        s.skip_value();
        if (!s.consume(',')) return std::nullopt;
      }
      if (s.peek() == ']') return std::nullopt;
    } else {
      return std::nullopt;
    }
  }
  s.skip_space();
  return s.pos();
}

std::pair<std::size_t, std::size_t> line_column(std::string_view text, std::size_t offset) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

}  // namespace percept::config::detail
