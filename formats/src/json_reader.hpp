#pragma once
// A JSON value and the JSON pointer it sits at, for readers whose errors must name the path
// ("results.json: /tasks/0/judges must be a non-negative integer, not a string") instead of
// nlohmann's own messages.
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "percept/core/errors.hpp"

namespace percept::formats::detail {

class JsonReader {
 public:
  JsonReader(const nlohmann::json& value, std::string_view source)
      : value_(&value), source_(source) {}

  [[noreturn]] void fail(std::string_view what) const {
    const std::string at = where_.to_string();
    throw RuntimeError(source_ + ": " + (at.empty() ? "the document" : at) + " " +
                       std::string(what));
  }

  const nlohmann::json& value() const { return *value_; }
  bool has(const char* key) const { return object().contains(key); }
  JsonReader operator[](const char* key) const {
    const auto& o = object();
    const auto it = o.find(key);
    if (it == o.end()) child(key).fail("is missing");
    return child(key, *it);
  }
  JsonReader at(std::size_t i) const {
    if (!value_->is_array()) fail("must be an array, not " + type());
    if (i >= value_->size()) child(i, *value_).fail("is missing");
    return child(i, (*value_)[i]);
  }
  std::optional<JsonReader> find(const char* key) const {
    const auto& o = object();
    const auto it = o.find(key);
    if (it == o.end()) return std::nullopt;
    return child(key, *it);
  }

  // A number; null reads as NaN (the writers write non-finite numbers as null).
  double number() const {
    if (value_->is_null()) return std::nan("");
    if (!value_->is_number()) fail("must be a number or null, not " + type());
    return value_->get<double>();
  }
  std::uint64_t count() const {
    if (!value_->is_number_unsigned() &&
        !(value_->is_number_integer() && value_->get<std::int64_t>() >= 0))
      fail("must be a non-negative integer, not " + type());
    return value_->get<std::uint64_t>();
  }
  int integer() const {
    if (!value_->is_number_integer()) fail("must be an integer, not " + type());
    return value_->get<int>();
  }
  bool boolean() const {
    if (!value_->is_boolean()) fail("must be true or false, not " + type());
    return value_->get<bool>();
  }
  std::string string() const {
    if (!value_->is_string()) fail("must be a string, not " + type());
    return value_->get<std::string>();
  }
  const nlohmann::json& object() const {
    if (!value_->is_object()) fail("must be an object, not " + type());
    return *value_;
  }

  // Each element of an array, read by `read`.
  template <typename F>
  auto array(F read) const {
    if (!value_->is_array()) fail("must be an array, not " + type());
    std::vector<decltype(read(*this))> out;
    for (std::size_t i = 0; i < value_->size(); ++i) out.push_back(read(child(i, (*value_)[i])));
    return out;
  }
  std::vector<double> numbers() const {
    return array([](const JsonReader& e) { return e.number(); });
  }
  std::vector<std::string> strings() const {
    return array([](const JsonReader& e) { return e.string(); });
  }
  // Each member of an object as (key, reader).
  template <typename F>
  void members(F visit) const {
    for (const auto& [key, v] : object().items()) visit(key, child(key, v));
  }

 private:
  JsonReader child(const std::string& key, const nlohmann::json& v) const {
    JsonReader r(v, source_);
    r.where_ = where_ / key;
    return r;
  }
  JsonReader child(std::size_t i, const nlohmann::json& v) const {
    JsonReader r(v, source_);
    r.where_ = where_ / i;
    return r;
  }
  JsonReader child(const std::string& key) const { return child(key, *value_); }
  // What the value is, for an error: "a string", "null", "the number -1", …
  std::string type() const {
    if (value_->is_number()) return "the number " + value_->dump();
    if (value_->is_null()) return "null";
    const std::string name = value_->type_name();
    return (name == "array" || name == "object" ? "an " : "a ") + name;
  }

  const nlohmann::json* value_;
  std::string source_;
  nlohmann::json::json_pointer where_;
};

}  // namespace percept::formats::detail
