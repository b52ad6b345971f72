// A scene struct read from a JSON object by walking its field list (render/scene_fields.hpp):
// each member is read by its field's type and checked against the field's bound as it is read,
// and a member the list does not name is an error. So a field added to a struct and listed is
// read from files with no other edit. What the list cannot say (a member written in another
// shape than the field's, a condition between members, a limit over several lists) the caller
// reads or checks itself: those members are named in FieldReading. Used by chart_json.cpp.
#pragma once

#include <algorithm>
#include <climits>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "engine/io/json.hpp"
#include "render/colormap.hpp"
#include "render/scene_fields.hpp"
#include "scenes/json_fields.hpp"

namespace riemlab::scenes {

struct FieldReading {
  std::initializer_list<std::string_view> required = {};  // members a file must write
  std::initializer_list<std::string_view> by_hand = {};   // members the caller reads itself
  std::initializer_list<std::string_view> not_read = {};  // fields a file does not write
};

namespace field_reader {

inline bool named(std::initializer_list<std::string_view> names, std::string_view name) {
  for (std::string_view n : names)
    if (n == name) return true;
  return false;
}

// A number within the field's bound (any finite float without one).
inline double number(const json::Value& v, const render::FieldBound& b) {
  using Kind = render::FieldBound::Kind;
  if (b.kind == Kind::within) return read_number_in(v, b.low, b.high);
  if (b.kind == Kind::positive_at_most) return read_positive_at_most(v, b.high);
  const double most = b.kind == Kind::magnitude ? b.high : render::kMaxRangeMagnitude;
  return read_number_in(v, -most, most);
}

inline void read_enum(const json::Value& v, render::Colormap& x) {
  constexpr render::Colormap kMaps[] = {render::Colormap::paper, render::Colormap::viridis,
                                        render::Colormap::diverging};
  x = kMaps[read_choice(v, {"paper", "viridis", "diverging"})];
}

template <class T>
void read_fields(const json::Value& object, T& x, const FieldReading& how);

template <class T>
void read_value(const json::Value& v, T& x, const render::FieldBound& b) {
  if constexpr (std::is_same_v<T, bool>) {
    x = v.as_bool();
  } else if constexpr (std::is_enum_v<T>) {
    read_enum(v, x);
  } else if constexpr (std::is_same_v<T, std::string>) {
    x = read_text(v);
  } else if constexpr (std::is_same_v<T, render::Color>) {
    x = read_color(v);
  } else if constexpr (std::is_integral_v<T>) {
    const bool bounded = b.kind == render::FieldBound::Kind::within;
    x = read_integer_in(v, bounded ? static_cast<int>(b.low) : INT_MIN / 2, bounded ? static_cast<int>(b.high) : INT_MAX / 2);
  } else if constexpr (std::is_floating_point_v<T>) {
    x = static_cast<T>(number(v, b));
  } else if constexpr (std::is_base_of_v<Eigen::DenseBase<T>, T>) {
    static_assert(T::SizeAtCompileTime > 0, "a fixed-size vector");
    v.numbers(T::SizeAtCompileTime);  // that many numbers, or an error saying so
    for (Eigen::Index i = 0; i < x.size(); ++i)
      x(i) = static_cast<typename T::Scalar>(number(v.at(static_cast<std::size_t>(i)), b));
  } else if constexpr (render::IsFieldList<T>::value) {
    const json::Value::Array& items = read_array(v, b.max_count);  // the length, before any is read
    render::FieldBound each = b;
    each.max_count = render::kFree.max_count;
    x.assign(items.size(), typename T::value_type{});
    for (std::size_t i = 0; i < items.size(); ++i) read_value(items[i], x[i], each);
  } else if constexpr (requires { x.emplace(); }) {
    read_fields(v, x.emplace(), {});
  } else {
    read_fields(v, x, {});
  }
}

// The members of `object` into x: the walked fields (all listed but by_hand and not_read), each
// read where the object has it (else x keeps its value).
template <class T>
void read_fields(const json::Value& object, T& x, const FieldReading& how) {
  if (!object.is_object()) fail(object, "expected an object");
  std::vector<std::string_view> allowed;  // in the list's order, then what only the caller reads
  for_each_field(x, [&](const char* name, const auto& field, const render::FieldBound& bound) {
    if (named(how.by_hand, name)) allowed.push_back(name);
    if (named(how.by_hand, name) || named(how.not_read, name)) return;
    allowed.push_back(name);
    const json::Value* v = object.find(name);
    if (v == nullptr) {
      if (named(how.required, name)) (void)object[name];  // throws json's "missing key" error
      return;
    }
    // for_each_field lends const references of x's fields, and x is not const here.
    read_value(*v, const_cast<std::remove_cvref_t<decltype(field)>&>(field), bound);
  });
  for (std::string_view extra : how.by_hand)
    if (std::find(allowed.begin(), allowed.end(), extra) == allowed.end()) allowed.push_back(extra);
  check_members(object, allowed);
}

}  // namespace field_reader

using field_reader::read_fields;

}  // namespace riemlab::scenes
