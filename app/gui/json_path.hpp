// Addresses of values inside a scene file, written as json::Value names them
// ("parameters.gaussians[1].mean"), so a handle or an edit event can point at the parameter it
// changes.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "engine/io/json.hpp"

namespace riemlab::gui {

struct JsonPath {
  std::vector<std::variant<std::string, std::size_t>> steps;
  std::string text() const;  // "parameters.gaussians[1].mean"
};

// Parses "a.b[2].c". Throws json::TypeError for a malformed path.
JsonPath parse_json_path(const std::string& text);

// The value at the path; throws json::TypeError naming the first step that does not exist.
json::Value& value_at(json::Value& root, const JsonPath& path);
const json::Value& value_at(const json::Value& root, const JsonPath& path);

}  // namespace riemlab::gui
