#include "app/gui/scene_fingerprint.hpp"

#include <array>
#include <cstring>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "render/scene_fields.hpp"

namespace riemlab::gui {
namespace {

template <class T>
concept HasFields = requires(const T& x) {
  render::for_each_field(x, [](const char*, const auto&, const render::FieldBound&) {});
};

// FNV-1a over every field of a scene, as render/scene_fields.hpp lists them: numbers and enums by
// their bytes, matrices entry by entry, strings, vectors and arrays with their sizes, optionals
// with whether they hold a value, and structs field by field.
class Fnv1a {
 public:
  void bytes(const void* data, std::size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) hash_ = (hash_ ^ p[i]) * 1099511628211ull;
  }
  template <class T>
    requires std::is_arithmetic_v<T> || std::is_enum_v<T>
  void add(T x) {
    bytes(&x, sizeof x);
  }
  template <class Derived>
  void add(const Eigen::DenseBase<Derived>& m) {
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      for (Eigen::Index i = 0; i < m.rows(); ++i) add(m(i, j));
  }
  void add(const std::string& s) {
    add(s.size());
    bytes(s.data(), s.size());
  }
  template <class T>
  void add(const std::vector<T>& v) {
    add(v.size());
    for (const T& x : v) add(x);
  }
  template <class T, std::size_t N>
  void add(const std::array<T, N>& v) {
    for (const T& x : v) add(x);
  }
  template <class T>
  void add(const std::optional<T>& v) {
    add(v.has_value());
    if (v) add(*v);
  }
  template <HasFields T>
  void add(const T& x) {
    render::for_each_field(x, [this](const char*, const auto& field, const render::FieldBound&) { add(field); });
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 14695981039346656037ull;
};

}  // namespace

std::uint64_t scene_fingerprint(const render::Scene& s) {
  Fnv1a h;
  h.add(s);
  return h.value();
}

}  // namespace riemlab::gui
