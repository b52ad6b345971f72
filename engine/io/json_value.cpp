// riemlab::json, values: the typed accessors, whose errors name the value's path in its document
// and what it held instead ("PATH: expected a number, found a string"), and the building of
// documents (set, push_back), which keeps every value's path up to date.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>
#include <utility>

#include "engine/io/json.hpp"
#include "engine/io/json_text.hpp"

namespace riemlab::json {

namespace {

using text::format_number;
using text::is_alpha;
using text::is_digit;

const char* type_name(Value::Type t) {
  switch (t) {
    case Value::Type::Null: return "null";
    case Value::Type::Bool: return "a boolean";
    case Value::Type::Number: return "a number";
    case Value::Type::String: return "a string";
    case Value::Type::Array: return "an array";
    case Value::Type::Object: return "an object";
  }
  return "?";
}

// "1 element", "3 elements".
std::string count(std::size_t n, const char* noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

// A key that can be written in a path as ".key": letters, digits, '_' and '-'.
bool is_plain_key(std::string_view key) {
  return !key.empty() && std::all_of(key.begin(), key.end(), [](char c) {
    return is_alpha(c) || is_digit(c) || c == '_' || c == '-';
  });
}

}  // namespace

ParseError::ParseError(const std::string& source, std::size_t at_line, std::size_t at_column,
                       const std::string& message)
    : Error(source + ":" + std::to_string(at_line) + ":" + std::to_string(at_column) + ": " +
            message),
      line(at_line),
      column(at_column) {}

Value::Value(Array a) : data_(std::move(a)) { assign_paths("<root>", true); }
Value::Value(Object o) : data_(std::move(o)) { assign_paths("<root>", true); }

template <class T>
const T& Value::get(const char* expected) const {
  if (const T* p = std::get_if<T>(&data_)) return *p;
  type_error(expected);
}

void Value::type_error(const std::string& expected) const {
  throw error("expected " + expected + ", found " + type_name(type()));
}

// Paths are built with one allocation each: a parsed document has one per value.
std::string Value::child_path(std::string_view key) const {
  const std::string_view parent = is_root_ ? std::string_view() : std::string_view(path_);
  std::string p;
  if (is_plain_key(key)) {
    p.reserve(parent.size() + 1 + key.size());
    p += parent;
    if (!is_root_) p += '.';
    p += key;
  } else {
    p += parent;
    p += '[';
    p += text::quoted(key);
    p += ']';
  }
  return p;
}

std::string Value::child_path(std::size_t index) const {
  char digits[24];
  char* const end = std::to_chars(digits, digits + sizeof digits, index).ptr;
  std::string p;
  p.reserve((is_root_ ? 0 : path_.size()) + static_cast<std::size_t>(end - digits) + 2);
  if (!is_root_) p += path_;
  p += '[';
  p.append(digits, static_cast<std::size_t>(end - digits));
  p += ']';
  return p;
}

void Value::assign_paths(std::string path, bool is_root, bool forget_lines) {
  path_ = std::move(path);
  is_root_ = is_root;
  if (forget_lines) line_ = 0;
  if (auto* items = std::get_if<Array>(&data_)) {
    for (std::size_t i = 0; i < items->size(); ++i)
      (*items)[i].assign_paths(child_path(i), false, forget_lines);
  } else if (auto* members = std::get_if<Object>(&data_)) {
    for (auto& [key, member] : *members) member.assign_paths(child_path(key), false, forget_lines);
  }
}

Value& Value::operator=(const Value& other) {
  Value copy(other);
  return *this = std::move(copy);
}

Value& Value::operator=(Value&& other) {
  if (this == &other) return *this;
  // Moved out first: `other` may be a member of this value.
  auto data = std::move(other.data_);
  if (is_root_) {
    path_ = std::move(other.path_);
    is_root_ = other.is_root_;
    line_ = other.line_;
    data_ = std::move(data);
    return *this;
  }
  data_ = std::move(data);
  assign_paths(path_, false, /*forget_lines=*/true);
  return *this;
}

bool Value::as_bool() const { return get<bool>("a boolean"); }
double Value::as_number() const { return get<double>("a number"); }
const std::string& Value::as_string() const { return get<std::string>("a string"); }
const Value::Array& Value::as_array() const { return get<Array>("an array"); }
const Value::Object& Value::as_object() const { return get<Object>("an object"); }
Value::Array& Value::as_array() { return const_cast<Array&>(std::as_const(*this).as_array()); }
Value::Object& Value::as_object() { return const_cast<Object&>(std::as_const(*this).as_object()); }

namespace {
thread_local LookupObserver* lookup_observer = nullptr;
}  // namespace

LookupObserver* observe_lookups(LookupObserver* observer) {
  return std::exchange(lookup_observer, observer);
}

const Value* Value::find(std::string_view key) const {
  const Value* found = nullptr;
  for (const auto& [k, v] : as_object()) {
    if (k == key) {
      found = &v;
      break;
    }
  }
  if (lookup_observer != nullptr) lookup_observer->looked_up(*this, key, found != nullptr);
  return found;
}

const Value& Value::operator[](std::string_view key) const {
  const Value* v = find(key);
  if (v == nullptr) throw error("missing key '" + std::string(key) + "'");
  return *v;
}

Value& Value::operator[](std::string_view key) {
  return const_cast<Value&>(std::as_const(*this)[key]);
}

const Value& Value::at(std::size_t i) const {
  const Array& items = as_array();
  if (i >= items.size())
    throw error("index " + std::to_string(i) + " is out of range for an array of " +
                count(items.size(), "element"));
  return items[i];
}

Value& Value::at(std::size_t i) { return const_cast<Value&>(std::as_const(*this).at(i)); }

std::size_t Value::size() const {
  if (const auto* items = std::get_if<Array>(&data_)) return items->size();
  if (const auto* members = std::get_if<Object>(&data_)) return members->size();
  type_error("an array or an object");
}

Value& Value::set(std::string key, Value v) {
  if (is_null()) data_ = Object{};
  Object& members = as_object();
  v.assign_paths(child_path(key), false);
  for (auto& [k, member] : members) {
    if (k == key) {
      member = std::move(v);
      return *this;
    }
  }
  members.emplace_back(std::move(key), std::move(v));
  return *this;
}

Value& Value::push_back(Value v) {
  if (is_null()) data_ = Array{};
  Array& items = as_array();
  v.assign_paths(child_path(items.size()), false);
  items.push_back(std::move(v));
  return *this;
}

double Value::number() const { return as_number(); }

int Value::integer() const {
  const double x = number();
  constexpr double lowest = std::numeric_limits<int>::min();
  constexpr double highest = std::numeric_limits<int>::max();
  const bool integral = x == std::trunc(x);
  if (!integral || x < lowest || x > highest)
    throw error(std::string("expected an integer") + (integral ? " that fits an int" : "") +
                ", found " + format_number(x));
  return static_cast<int>(x);
}

std::string Value::string() const { return as_string(); }

std::vector<double> Value::numbers() const {
  const Array& items = get<Array>("an array of numbers");
  std::vector<double> xs;
  xs.reserve(items.size());
  for (const Value& item : items) xs.push_back(item.number());
  return xs;
}

std::vector<double> Value::numbers(std::size_t expected_size) const {
  const std::size_t n = get<Array>("an array of numbers").size();
  if (n != expected_size)
    throw error("expected an array of " + count(expected_size, "number") + ", found " +
                count(n, "element"));
  return numbers();
}

std::vector<std::vector<double>> Value::matrix() const {
  const Array& rows = get<Array>("an array of rows of numbers");
  std::vector<std::vector<double>> m;
  m.reserve(rows.size());
  for (const Value& row : rows) {
    m.push_back(row.numbers());
    if (m.back().size() != m.front().size())
      throw row.error("expected a row of " + count(m.front().size(), "number") +
                      " like row 0, found " + std::to_string(m.back().size()));
  }
  return m;
}

double Value::number_or(std::string_view key, double fallback) const {
  const Value* v = find(key);
  return v != nullptr ? v->number() : fallback;
}

std::string Value::string_or(std::string_view key, std::string fallback) const {
  const Value* v = find(key);
  return v != nullptr ? v->string() : std::move(fallback);
}

bool Value::bool_or(std::string_view key, bool fallback) const {
  const Value* v = find(key);
  return v != nullptr ? v->as_bool() : fallback;
}

bool operator==(const Value& a, const Value& b) { return a.data_ == b.data_; }

}  // namespace riemlab::json
