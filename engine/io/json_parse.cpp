// riemlab::json, parsing: nlohmann-json reads the text (strict RFC 8259, UTF-8 checked) and
// reports it as SAX events; ValueBuilder builds the Value tree from them and adds the rules of
// json.hpp that nlohmann does not have: duplicate keys, numbers that underflow to 0, nesting
// deeper than kMaxDepth. The text is read through a counting iterator, so that every event knows
// where the lexer is: values get their line, and errors a line and a column (json_parse_error.cpp
// says what went wrong there).
#include <algorithm>
#include <cstdint>
#include <iterator>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <unordered_set>

#include "engine/io/json.hpp"
#include "engine/io/json_parse_error.hpp"
#include "engine/io/json_text.hpp"

namespace riemlab::json {

namespace {

constexpr int kMaxDepth = 512;
constexpr std::string_view kByteOrderMark = "\xEF\xBB\xBF";

// How far nlohmann's lexer has read, kept up to date by the iterator it reads through.
struct ReadPosition {
  const char* at = nullptr;
};

// A forward iterator over the text that records in a ReadPosition how far it has gone.
// It shows a NUL byte as 0x01: nlohmann takes a NUL for the end of the input, so "[1]\0x" would
// pass; 0x01 is as invalid as NUL everywhere in JSON, and messages quote the real text.
class CountingIterator {
 public:
  using iterator_category = std::forward_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = char;

  CountingIterator(const char* at, ReadPosition* position) : at_(at), position_(position) {}
  char operator*() const { return *at_ == '\0' ? '\x01' : *at_; }
  CountingIterator& operator++() {
    position_->at = ++at_;
    return *this;
  }
  CountingIterator operator++(int) {
    CountingIterator before = *this;
    ++*this;
    return before;
  }
  friend bool operator==(const CountingIterator& a, const CountingIterator& b) { return a.at_ == b.at_; }

 private:
  const char* at_;
  ReadPosition* position_;
};

}  // namespace

namespace detail {

// nlohmann's SAX interface: one call per token; returning false stops the parse.
class ValueBuilder {
 public:
  using number_integer_t = nlohmann::json::number_integer_t;
  using number_unsigned_t = nlohmann::json::number_unsigned_t;
  using number_float_t = nlohmann::json::number_float_t;
  using string_t = nlohmann::json::string_t;
  using binary_t = nlohmann::json::binary_t;

  ValueBuilder(std::string_view text, const ReadPosition& position) : text_(text), read_(position) {}

  bool null() { return add(Value(nullptr)); }
  bool boolean(bool b) { return add(Value(b)); }
  // nlohmann reads a literal without a sign as unsigned, so this is a negative integer and 0
  // means "-0", which is the double -0.
  bool number_integer(number_integer_t n) { return add_number(n == 0 ? -0.0 : static_cast<double>(n)); }
  bool number_unsigned(number_unsigned_t n) { return add_number(static_cast<double>(n)); }
  bool number_float(number_float_t x, const string_t& literal) {
    // nlohmann rejects a literal too large for a double, but reads one too small as 0.
    if (x == 0.0 && literal.find_first_of("123456789") < literal.find_first_of("eE"))
      return fail(number_end() - literal.size(), "number out of the range of a double: " +
                                                     literal.substr(0, 40));
    return add_number(x);
  }
  bool string(string_t& s) { return add(Value(std::move(s))); }
  bool binary(binary_t&) { return false; }  // only in binary formats, never in JSON text

  bool start_object(std::size_t) { return open(Value(Value::Object{})); }
  bool start_array(std::size_t) { return open(Value(Value::Array{})); }
  bool key(string_t& k) {
    Open& object = open_.back();
    if (is_duplicate(object, k))
      return fail(detail::token_start(text_, offset()), "duplicate key '" + k + "'");
    object.key = std::move(k);
    return true;
  }
  bool end_object() { return close(); }
  bool end_array() { return close(); }

  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& e) {
    fault_ = detail::explain_nlohmann_error(text_, position, e.what());
    return false;
  }

  Value& root() { return root_; }
  const std::optional<detail::ParseFault>& fault() const { return fault_; }

 private:
  // An array or object being filled, the key of its next member, and (for large objects) the
  // keys it has.
  struct Open {
    Value value;
    std::string key;
    std::unordered_set<std::string> keys;
  };

  std::size_t offset() const { return static_cast<std::size_t>(read_.at - text_.data()); }

  // The line of the last character read, from 1. The newlines are counted as the events come,
  // over the text read since the last one, rather than by the iterator one byte at a time.
  std::size_t line() {
    const std::size_t read = offset();
    newlines_ += static_cast<std::size_t>(
        std::count(text_.begin() + static_cast<std::ptrdiff_t>(counted_),
                   text_.begin() + static_cast<std::ptrdiff_t>(read), '\n'));
    counted_ = read;
    return newlines_ + 1;
  }

  // A number's end: the lexer read one character past it to see it end, unless the text ended.
  std::size_t number_end() const {
    const std::size_t read = offset();
    return (read == text_.size() && read > 0 && text::is_digit(text_[read - 1])) ? read : read - 1;
  }

  bool fail(std::size_t at, std::string message) {
    fault_ = detail::ParseFault{at, std::move(message)};
    return false;
  }

  bool add_number(double x) {
    // The character read past the number may be the newline that ends its line.
    const bool read_newline = number_end() < offset() && text_[number_end()] == '\n';
    return add(Value(x), line() - (read_newline ? 1 : 0));
  }

  bool add(Value v) { return add(std::move(v), line()); }

  bool add(Value v, std::size_t line) {
    v.line_ = static_cast<std::uint32_t>(line);
    if (open_.empty()) {
      root_ = std::move(v);
    } else if (Open& parent = open_.back(); parent.value.is_array()) {
      std::get<Value::Array>(parent.value.data_).push_back(std::move(v));
    } else {
      std::get<Value::Object>(parent.value.data_).emplace_back(std::move(parent.key), std::move(v));
    }
    return true;
  }

  bool open(Value container) {
    if (open_.size() >= static_cast<std::size_t>(kMaxDepth))
      return fail(offset() - 1, "nesting deeper than " + std::to_string(kMaxDepth) +
                                    " levels of arrays and objects");
    container.line_ = static_cast<std::uint32_t>(line());
    open_.push_back(Open{std::move(container), {}, {}});
    return true;
  }

  bool close() {
    Open done = std::move(open_.back());
    open_.pop_back();
    const std::uint32_t line = done.value.line_;
    return add(std::move(done.value), line);
  }

  // Duplicate keys are legal JSON but almost always a mistake in a hand-edited file. Small
  // objects are searched linearly; from 32 members on, the keys go into a hash set.
  static bool is_duplicate(Open& object, const std::string& key) {
    constexpr std::size_t kLinearSearchLimit = 32;
    const Value::Object& members = std::get<Value::Object>(object.value.data_);
    if (members.size() < kLinearSearchLimit)
      return std::any_of(members.begin(), members.end(),
                         [&](const auto& member) { return member.first == key; });
    if (object.keys.empty())
      for (const auto& member : members) object.keys.insert(member.first);
    return !object.keys.insert(key).second;
  }

  std::string_view text_;
  const ReadPosition& read_;
  std::size_t counted_ = 0, newlines_ = 0;  // newlines in text_[0, counted_)
  std::vector<Open> open_;
  Value root_;
  std::optional<detail::ParseFault> fault_;
};

}  // namespace detail

Value parse(std::string_view text, std::string source_name) {
  // RFC 8259 allows a byte order mark; nlohmann would skip it too, but also a second one.
  const std::size_t skipped = text.starts_with(kByteOrderMark) ? kByteOrderMark.size() : 0;
  const std::string_view body = text.substr(skipped);
  const auto fail = [&](const detail::ParseFault& fault) {
    const detail::LineColumn at = detail::line_and_column(text, skipped + fault.offset);
    return ParseError(source_name, at.line, at.column, fault.message);
  };
  if (body.starts_with('\xEF'))  // what nlohmann would take for (part of) a byte order mark
    throw fail(detail::explain_nlohmann_error(body, 1, "syntax error while parsing value - invalid literal"));

  ReadPosition read{body.data()};
  detail::ValueBuilder builder(body, read);
  const CountingIterator begin(body.data(), &read), end(body.data() + body.size(), &read);
  if (!nlohmann::json::sax_parse(begin, end, &builder, nlohmann::json::input_format_t::json,
                                 /*strict=*/true, /*ignore_comments=*/false))
    throw fail(builder.fault().value_or(detail::ParseFault{body.size(), "malformed JSON"}));
  Value root = std::move(builder.root());
  root.assign_paths(std::move(source_name), true);
  return root;
}

Value parse_file(const std::string& path) { return parse(read_text_file(path), path); }

}  // namespace riemlab::json
