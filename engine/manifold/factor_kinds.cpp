// The factor kinds a run-time manifold is made of, by name: the one list of them. A new kind is
// its own file (a Factor and a constructor) and one entry here.
#include <charconv>
#include <string>

#include "engine/errors.hpp"
#include "engine/manifold/factor.hpp"
#include "engine/manifold/manifold.hpp"

namespace riemlab {
namespace {

// "R<n>": R^n with n written in decimal, no sign, no leading zero.
FactorPtr parse_euclidean(std::string_view name) {
  if (name.size() < 2 || name[0] != 'R') return nullptr;
  const std::string_view digits = name.substr(1);
  for (char c : digits)
    if (c < '0' || c > '9') return nullptr;
  if (digits.size() > 1 && digits[0] == '0') return nullptr;
  int n = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), n);
  if (error != std::errc() || end != digits.data() + digits.size() || n > kMaxFactorDim)
    throw DimensionError("factor '" + std::string(name) + "': R^n needs 1 <= n <= " +
                         std::to_string(kMaxFactorDim));
  return euclidean_factor(n);  // throws for R0
}

FactorPtr parse_sphere2(std::string_view name) { return name == "S2" ? sphere2_factor() : nullptr; }
FactorPtr parse_sphere3(std::string_view name) { return name == "S3" ? sphere3_factor() : nullptr; }

struct Kind {
  FactorPtr (*parse)(std::string_view);
  const char* help;
};

const Kind kKinds[] = {
    {parse_euclidean, "R<n> (1 <= n <= " "1024" ")"},
    {parse_sphere2, "S2"},
    {parse_sphere3, "S3"},
};
static_assert(kMaxFactorDim == 1024, "the help text of R<n> states the limit");

}  // namespace

FactorPtr parse_factor(std::string_view name) {
  for (const Kind& kind : kKinds)
    if (FactorPtr f = kind.parse(name)) return f;
  return nullptr;
}

std::string factor_kinds_help() {
  std::string out;
  for (const Kind& kind : kKinds) out += (out.empty() ? "" : ", ") + std::string(kind.help);
  return out;
}

}  // namespace riemlab
