// Fuzz target: the JSON reader (engine/io/json.hpp) on any text. Promises: malformed text is a
// json::ParseError naming the place; a parsed document is written back (dump) and read again to
// an equal value, and writing that gives the same text.
#include <string>

#include "engine/io/json.hpp"
#include "tests/fuzz/fuzz_target.hpp"

namespace riemlab::fuzz {

std::string fuzz_outcome(std::string_view input) {
  json::Value value;
  try {
    value = json::parse(input, "fuzz.json");
  } catch (const json::ParseError& e) {
    if (std::string(e.what()).rfind("fuzz.json:", 0) != 0) {
      broken_promise(std::string("a parse error that does not name the place: ") + e.what());
    }
    return error_outcome(e.what());
  }
  const std::string compact = json::dump(value, -1);
  const std::string indented = json::dump(value, 2);
  const json::Value again = json::parse(compact, "again");
  if (!(again == value)) broken_promise("dump then parse changed the value: " + compact);
  if (json::dump(again, -1) != compact) broken_promise("dump is not stable: " + compact);
  if (!(json::parse(indented, "indented") == value)) broken_promise("indented dump differs: " + indented);
  return "ok: " + std::to_string(compact.size()) + " bytes compact";
}

}  // namespace riemlab::fuzz

RIEMLAB_FUZZ_ENTRY_POINT
