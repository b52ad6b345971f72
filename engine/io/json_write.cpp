// riemlab::json, writing: a Value is copied into an nlohmann::ordered_json (which keeps the
// members' order) and nlohmann writes the text. Numbers come out in the shortest form that reads
// back to the same double; integers that a double holds exactly are written without a fraction
// ("3", not nlohmann's "3.0"). A NaN or an infinity, which JSON cannot hold, and a string that is
// not UTF-8 are errors naming the value's path.
#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "engine/io/json.hpp"
#include "engine/io/json_text.hpp"

namespace riemlab::json {

namespace {

using Ordered = nlohmann::ordered_json;

// Integers up to 2^53 are exact in a double; beyond, the shortest form may be shorter.
constexpr double kLargestExactInteger = 9007199254740992.0;

Ordered number_json(const Value& v) {
  const double x = v.as_number();
  if (!std::isfinite(x))
    throw std::domain_error(v.path() + ": JSON cannot hold the non-finite number " +
                            text::format_number(x));
  const bool negative_zero = x == 0.0 && std::signbit(x);
  if (x == std::trunc(x) && std::abs(x) <= kLargestExactInteger && !negative_zero)
    return static_cast<std::int64_t>(x);
  return x;  // a fraction, -0, or an integer beyond 2^53
}

Ordered to_ordered(const Value& v) {
  switch (v.type()) {
    case Value::Type::Null: return nullptr;
    case Value::Type::Bool: return v.as_bool();
    case Value::Type::Number: return number_json(v);
    case Value::Type::String: return v.as_string();
    case Value::Type::Array: {
      Ordered out = Ordered::array();
      for (const Value& item : v.as_array()) out.push_back(to_ordered(item));
      return out;
    }
    case Value::Type::Object: {
      Ordered out = Ordered::object();
      // Members are appended, not looked up: a Value built in code may repeat a key, and
      // ordered_json's operator[] would merge the two.
      auto& members = out.get_ref<Ordered::object_t&>();
      for (const auto& [key, member] : v.as_object()) members.emplace_back(key, to_ordered(member));
      return out;
    }
  }
  return nullptr;
}

bool is_utf8(std::string_view s) {
  for (std::size_t i = 0; i < s.size();) {
    if (text::byte(s[i]) < 0x80) {
      ++i;
    } else {
      const std::size_t n = text::utf8_sequence_length(s, i);
      if (n == 0) return false;
      i += n;
    }
  }
  return true;
}

// The path of the first string (or key) of `v` that is not UTF-8, for the error nlohmann gives
// without one.
std::string path_of_bad_string(const Value& v) {
  if (v.is_string()) return is_utf8(v.as_string()) ? "" : v.path();
  if (v.is_array()) {
    for (const Value& item : v.as_array())
      if (std::string p = path_of_bad_string(item); !p.empty()) return p;
  } else if (v.is_object()) {
    for (const auto& [key, member] : v.as_object()) {
      if (!is_utf8(key)) return member.path();
      if (std::string p = path_of_bad_string(member); !p.empty()) return p;
    }
  }
  return "";
}

}  // namespace

std::string dump(const Value& v, int indent) {
  const Ordered document = to_ordered(v);
  try {
    return document.dump(indent < 0 ? -1 : indent, ' ', false, Ordered::error_handler_t::strict);
  } catch (const nlohmann::json::type_error&) {  // a string that is not UTF-8
    const std::string path = path_of_bad_string(v);
    throw std::domain_error((path.empty() ? v.path() : path) +
                            ": a string that is not valid UTF-8 cannot be written as JSON");
  }
}

}  // namespace riemlab::json
