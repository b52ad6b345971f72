// The factor kinds a run-time manifold is made of, by name: the one list of them. A new kind is
// its own file (a Factor and a constructor) and one entry here.
#include <charconv>
#include <limits>
#include <string>

#include "engine/errors.hpp"
#include "engine/manifold/factor.hpp"
#include "engine/manifold/manifold.hpp"

namespace riemlab {
namespace {

// The n of "<prefix><n>" (n in decimal, no sign, no leading zero; INT_MAX when it does not fit
// an int), or -1 when the name has another form.
int size_after(std::string_view name, std::string_view prefix) {
  if (name.size() <= prefix.size() || !name.starts_with(prefix)) return -1;
  const std::string_view digits = name.substr(prefix.size());
  for (char c : digits)
    if (c < '0' || c > '9') return -1;
  if (digits.size() > 1 && digits[0] == '0') return -1;
  int n = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), n);
  return error != std::errc() || end != digits.data() + digits.size()
             ? std::numeric_limits<int>::max()
             : n;
}

// "R<n>": R^n.
FactorPtr parse_euclidean(std::string_view name) {
  const int n = size_after(name, "R");
  if (n < 0) return nullptr;
  if (n > kMaxFactorDim)
    throw DimensionError("factor '" + std::string(name) + "': R^n needs 1 <= n <= " +
                         std::to_string(kMaxFactorDim));
  return euclidean_factor(n);  // throws for R0
}

FactorPtr parse_sphere2(std::string_view name) { return name == "S2" ? sphere2_factor() : nullptr; }
FactorPtr parse_sphere3(std::string_view name) { return name == "S3" ? sphere3_factor() : nullptr; }

// "SPD<n>": the n x n symmetric positive definite matrices (spd_factor.cpp).
FactorPtr parse_spd(std::string_view name) {
  const int n = size_after(name, "SPD");
  if (n < 0) return nullptr;
  if (n < 1 || n > kMaxSpdSize) {
    std::string message = "factor '";  // appends: see spd_factor.cpp
    message += name;
    message += "': SPD(n) needs 1 <= n <= ";
    message += std::to_string(kMaxSpdSize);
    throw DimensionError(message);
  }
  return spd_factor(n);
}

struct Kind {
  FactorPtr (*parse)(std::string_view);
  const char* help;
};

const Kind kKinds[] = {
    {parse_euclidean, "R<n> (1 <= n <= " "1024" ")"},
    {parse_sphere2, "S2"},
    {parse_sphere3, "S3"},
    {parse_spd, "SPD<n> (1 <= n <= " "16" ")"},
};
static_assert(kMaxFactorDim == 1024, "the help text of R<n> states the limit");
static_assert(kMaxSpdSize == 16, "the help text of SPD<n> states the limit");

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
