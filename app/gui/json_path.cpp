#include "app/gui/json_path.hpp"

#include <cctype>

namespace riemlab::gui {

std::string JsonPath::text() const {
  std::string out;
  for (const auto& step : steps) {
    if (const std::string* key = std::get_if<std::string>(&step)) {
      out += (out.empty() ? "" : ".") + *key;
    } else {
      out += '[';  // (appending in steps: GCC 12 warns -Wrestrict on "[" + to_string)
      out += std::to_string(std::get<std::size_t>(step));
      out += ']';
    }
  }
  return out;
}

JsonPath parse_json_path(const std::string& text) {
  JsonPath path;
  std::size_t i = 0;
  const auto fail = [&](const std::string& why) {
    throw json::TypeError("path '" + text + "': " + why + " at character " + std::to_string(i + 1));
  };
  while (i < text.size()) {
    if (text[i] == '[') {
      std::size_t j = i + 1, n = 0;
      if (j >= text.size() || !std::isdigit(static_cast<unsigned char>(text[j]))) fail("expected an index");
      while (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j]))) n = 10 * n + (text[j++] - '0');
      if (j >= text.size() || text[j] != ']') fail("expected ']'");
      path.steps.emplace_back(n);
      i = j + 1;
      if (i < text.size() && text[i] == '.') ++i;
    } else {
      std::size_t j = i;
      while (j < text.size() && text[j] != '.' && text[j] != '[') ++j;
      if (j == i) fail("empty key");
      path.steps.emplace_back(text.substr(i, j - i));
      i = j;
      if (i < text.size() && text[i] == '.') ++i;
    }
  }
  if (path.steps.empty()) throw json::TypeError("an empty path names no value");
  return path;
}

const json::Value& value_at(const json::Value& root, const JsonPath& path) {
  const json::Value* v = &root;
  for (const auto& step : path.steps) {
    if (const std::string* key = std::get_if<std::string>(&step)) {
      v = &(*v)[*key];
    } else {
      v = &v->at(std::get<std::size_t>(step));
    }
  }
  return *v;
}

json::Value& value_at(json::Value& root, const JsonPath& path) {
  return const_cast<json::Value&>(value_at(static_cast<const json::Value&>(root), path));
}

}  // namespace riemlab::gui
