// Reading a subcommand's command line: options with values, whole numbers in a range and WxH
// sizes. Shared by every `riemlab` subcommand, so that one mistake gets one kind of message
// ("--threads: expected an integer in [1, 256], got 'two'") and exit code 2 (app/main.cpp).
//
//   for (cli::ArgumentReader args(all); !args.done();) {
//     const std::string_view a = args.next();
//     if (a == "--out") out = args.value();
//     else if (a == "--threads") threads = cli::parse_integer<int>(a, args.value(), 1, 256);
//     else throw cli::unknown_argument(a);
//   }
#pragma once

#include <charconv>
#include <concepts>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

namespace riemlab::cli {

// A mistake on the command line. The message names the option and the value given.
struct UsageError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

inline UsageError unknown_argument(std::string_view argument) {
  return UsageError("unknown argument '" + std::string(argument) + "'");
}

// Walks the arguments in order; value() takes the one after the current option as its value.
class ArgumentReader {
 public:
  explicit ArgumentReader(std::span<const std::string_view> args) : args_(args) {}

  bool done() const { return next_ >= args_.size(); }

  // The next argument, which becomes the current one.
  std::string_view next() {
    if (done()) throw std::logic_error("ArgumentReader::next past the last argument");
    current_ = args_[next_++];
    return current_;
  }

  // The value of the current option: the next argument, whatever it looks like ("-1" is a value).
  std::string_view value() {
    if (done()) throw UsageError(std::string(current_) + " needs a value");
    return args_[next_++];
  }

  // Whether another argument follows and is not an option ("--..."): for options taking a list.
  bool value_follows() const { return !done() && !args_[next_].starts_with("--"); }

 private:
  std::span<const std::string_view> args_;
  std::size_t next_ = 0;
  std::string_view current_;
};

// The whole of `text` as a decimal integer in [min, max]; no sign other than a leading '-', no
// spaces, no trailing characters.
template <std::integral T>
T parse_integer(std::string_view option, std::string_view text, T min, T max) {
  T value{};
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc() || stop != end || value < min || value > max) {
    throw UsageError(std::string(option) + ": expected an integer in [" + std::to_string(min) +
                     ", " + std::to_string(max) + "], got '" + std::string(text) + "'");
  }
  return value;
}

// The whole of `text` as a finite number in [min, max] (decimal or scientific; no "nan", "inf",
// spaces or trailing characters).
inline double parse_number(std::string_view option, std::string_view text, double min,
                           double max) {
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (text.empty() || error != std::errc() || stop != end || !(value >= min && value <= max)) {
    char range[64];
    std::snprintf(range, sizeof range, "[%g, %g]", min, max);
    throw UsageError(std::string(option) + ": expected a number in " + range + ", got '" +
                     std::string(text) + "'");
  }
  return value;
}

// A picture or window size, "WxH".
struct Size {
  int width = 0, height = 0;
};

// "WxH" (or "WXH") with both sides whole numbers in [min_side, max_side].
inline Size parse_size(std::string_view option, std::string_view text, int min_side, int max_side) {
  const auto fail = [&]() {
    return UsageError(std::string(option) + ": expected WxH with sides in [" +
                      std::to_string(min_side) + ", " + std::to_string(max_side) +
                      "] (e.g. 1024x768), got '" + std::string(text) + "'");
  };
  const std::size_t x = text.find_first_of("xX");
  if (x == std::string_view::npos) throw fail();
  try {
    return {parse_integer(option, text.substr(0, x), min_side, max_side),
            parse_integer(option, text.substr(x + 1), min_side, max_side)};
  } catch (const UsageError&) {
    throw fail();
  }
}

}  // namespace riemlab::cli
