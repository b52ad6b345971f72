// riemlab::json: a strict JSON (RFC 8259) reader and writer for scenes, models and the reference
// data, on nlohmann-json (json_parse.cpp, json_write.cpp). Numbers are doubles and round trip
// exactly. A value remembers the path it was reached by ("gaussians[2].mean") and the line it
// was read from, so that a missing or mistyped field is reported by name and place.
#pragma once

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "engine/errors.hpp"
#include "engine/io/file_error.hpp"
#include "engine/io/input_file.hpp"

namespace riemlab::json {

// Malformed text. what() is "<source>:<line>:<column>: <message>"; line and column count from 1,
// the column in characters (UTF-8 code points).
struct ParseError : Error {
  ParseError(const std::string& source, std::size_t line, std::size_t column,
             const std::string& message);
  std::size_t line;
  std::size_t column;
};

// A value of the wrong type or length, or a missing member. what() starts with the value's path;
// `line` is the line of the value in its source (0 if unknown, e.g. for a value built in code).
struct TypeError : Error {
  explicit TypeError(const std::string& message, std::size_t at_line = 0)
      : Error(message), line(at_line) {}
  std::size_t line;
};

// A file that cannot be read or written. what() names the file and the reason given by the OS.
using IoError = FileError;

class Value;
namespace detail {
class ValueBuilder;
}

// Parses a whole document: strict RFC 8259 (no comments, no trailing commas, no NaN, UTF-8
// only). Also rejected: duplicate keys, numbers a double cannot hold (1e400, and 1e-400 rather
// than silently 0), nesting deeper than 512 levels. A leading byte order mark is skipped.
// Throws ParseError.
Value parse(std::string_view text, std::string source_name = "<string>");

// A JSON value: null, bool, number, string, array or object. Objects keep insertion order.
// Every accessor checks the type and throws TypeError naming the path on a mismatch.
//
// Paths: the root of a parsed document has the source name as its path ("<root>" for a value
// built in code); its members are named from there without a prefix ("camera.azimuth",
// "gaussians[2]", or ["odd key"] for a key that is not a plain word). parse(), set(),
// push_back(), assignment to a member and the Array/Object constructors assign them; elements
// added by editing as_array()/as_object() directly keep the path they had.
class Value {
 public:
  enum class Type { Null, Bool, Number, String, Array, Object };
  using Array = std::vector<Value>;
  using Object = std::vector<std::pair<std::string, Value>>;

  Value() = default;
  Value(std::nullptr_t) {}
  Value(bool b) : data_(b) {}
  Value(double x) : data_(x) {}
  Value(int n) : data_(static_cast<double>(n)) {}
  // Other integer types (std::size_t, long, ...), which would otherwise be ambiguous.
  template <std::integral T>
    requires(!std::same_as<T, bool> && !std::same_as<T, int>)
  Value(T n) : data_(static_cast<double>(n)) {}
  Value(std::string s) : data_(std::move(s)) {}
  Value(const char* s) : data_(std::string(s)) {}
  Value(Array a);
  Value(Object o);

  Value(const Value&) = default;
  Value(Value&&) noexcept = default;
  // Assigning to a value inside a document (one reached from a root) replaces its contents and
  // keeps its place: it keeps its path, its new members get paths below it, and its line and
  // theirs become 0 (they were not read there). Assigning to a root takes the other value's path,
  // as a copy does.
  Value& operator=(const Value& other);
  Value& operator=(Value&& other);

  Type type() const { return static_cast<Type>(data_.index()); }
  bool is_null() const { return type() == Type::Null; }
  bool is_bool() const { return type() == Type::Bool; }
  bool is_number() const { return type() == Type::Number; }
  bool is_string() const { return type() == Type::String; }
  bool is_array() const { return type() == Type::Array; }
  bool is_object() const { return type() == Type::Object; }

  bool as_bool() const;
  double as_number() const;
  const std::string& as_string() const;
  const Array& as_array() const;
  const Object& as_object() const;
  Array& as_array();
  Object& as_object();

  // Members and elements. operator[] throws "<path>: missing key 'key'" if the key is absent;
  // at() throws if the index is out of range. Both throw if this is not an object / array.
  const Value& operator[](std::string_view key) const;
  Value& operator[](std::string_view key);
  const Value& at(std::size_t i) const;
  Value& at(std::size_t i);
  const Value* find(std::string_view key) const;  // nullptr if absent
  bool contains(std::string_view key) const { return find(key) != nullptr; }
  std::size_t size() const;  // elements of an array or members of an object
  const std::string& path() const { return path_; }
  // The line of the source document the value starts on, counting from 1; 0 for a value built
  // in code or assigned to a member (see operator=).
  std::size_t line() const { return line_; }

  // A TypeError "<path>: <message>" that carries this value's line: for the checks callers make
  // on top of the typed readers (a range, a length), so that they name the place like these do.
  TypeError error(const std::string& message) const {
    return TypeError(path_ + ": " + message, line_);
  }

  // Building. A null value becomes an empty object (set) or array (push_back) first.
  Value& set(std::string key, Value v);  // insert, or replace keeping the position
  Value& push_back(Value v);

  // Convenience readers; each throws TypeError naming the path on a wrong type or length.
  double number() const;
  int integer() const;  // the number must be integral and fit an int
  std::string string() const;
  std::vector<double> numbers() const;
  std::vector<double> numbers(std::size_t expected_size) const;
  std::vector<std::vector<double>> matrix() const;  // rows of equal length
  double number_or(std::string_view key, double fallback) const;
  std::string string_or(std::string_view key, std::string fallback) const;
  bool bool_or(std::string_view key, bool fallback) const;

  // Structural equality: same types and contents, object members in the same order. Paths are
  // ignored; numbers compare as doubles (so 0.0 == -0.0).
  friend bool operator==(const Value& a, const Value& b);

 private:
  friend Value parse(std::string_view text, std::string source_name);
  friend class detail::ValueBuilder;

  template <class T>
  const T& get(const char* expected) const;
  [[noreturn]] void type_error(const std::string& expected) const;
  void assign_paths(std::string path, bool is_root, bool forget_lines = false);
  std::string child_path(std::string_view key) const;
  std::string child_path(std::size_t index) const;

  std::variant<std::nullptr_t, bool, double, std::string, Array, Object> data_;
  std::string path_ = "<root>";
  bool is_root_ = true;
  std::uint32_t line_ = 0;
};

// Sees the member lookups made on one thread: while installed, every find() on that thread (and
// so operator[], contains() and the *_or readers, which go through it) reports the object looked
// into and the key, found or not. For readers that must tell which members a builder used, e.g.
// to reject unknown keys in figure configurations (scenes/figures/figure_config.cpp).
class LookupObserver {
 public:
  virtual void looked_up(const Value& object, std::string_view key, bool found) = 0;

 protected:
  ~LookupObserver() = default;
};

// Installs `observer` for the calling thread (nullptr: none); returns the one it replaces.
LookupObserver* observe_lookups(LookupObserver* observer);

// Reads (at most io::kMaxJsonBytes, engine/io/input_file.hpp) and parses a file; ParseError
// messages use the path as the source name. Throws IoError or ParseError.
Value parse_file(const std::string& path);

// Formats a value: indent >= 0 spaces per level, one member per line; indent < 0 gives one
// compact line. Numbers are written in the shortest form that reads back to the same double.
// Throws std::domain_error naming the path for a NaN or an infinity, which JSON cannot hold, and
// for a string that is not UTF-8.
std::string dump(const Value& v, int indent = 2);

// Writes a file through a unique temporary file beside it, flushed to disk and renamed over
// path, so that the file under the final name is either the old one or the complete new one
// (io::write_file_atomically, engine/io/output_file.hpp). Refuses a path that is a symbolic link,
// a device, a FIFO or a folder. Throws IoError naming path and the system's reason.
void write_file_atomically(const std::string& path, std::string_view contents);

// The whole contents of a regular file of at most max_bytes. Throws IoError.
std::string read_text_file(const std::string& path, std::size_t max_bytes = io::kMaxJsonBytes);

// An error's message placed in its file: "<source>:<line>: <message>" for a TypeError that
// knows its line, "<source>: <message>" otherwise; a message that already starts with
// "<source>:" (a ParseError, an IoError naming the file) is returned as it is.
std::string located(const std::string& source, const std::exception& error);

}  // namespace riemlab::json
