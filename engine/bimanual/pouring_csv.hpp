// Bimanual demonstrations as CSV: one row per sample, with a header,
//   demo,location,t,xL1,xL2,xL3,qLw,qLx,qLy,qLz,xR1,xR2,xR3,qRw,qRx,qRy,qRz
// demo and location are integers >= 0; t in seconds; positions in metres; quaternions w first.
// The rows of one demonstration are contiguous, in increasing t, at one location. Lines starting
// with '#' are comments (the generator records its seed there).
#pragma once

#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "engine/bimanual/bimanual.hpp"

namespace riemlab::bimanual {

// A quaternion whose norm is within this of 1 is normalised on reading (rounded data, a recorder
// that writes few digits); beyond it the row is rejected: it is not a rotation, the data are
// wrong. 1e-3 admits quaternions written with 4 or more decimals.
inline constexpr double kQuaternionNormTolerance = 1e-3;

// Every number of a row (t, positions, quaternion components) must be within +-1e6: a
// demonstration a kilometre long or a million seconds long is a unit or data error.
inline constexpr double kMaxMagnitude = 1e6;

const std::vector<std::string>& pouring_csv_header();

// The generated data set shipped with riemlab, bimanual/pouring.csv in its assets folder
// (engine/io/assets.hpp says where that is looked for). Throws FileError if none is found.
std::string bundled_pouring_csv_path();

// Parses demonstrations; every error is a csv::ParseError naming the source and the line: a
// wrong header, a wrong field count, a field that is not a number or is beyond +-kMaxMagnitude,
// a negative or non-integral
// demo/location, a quaternion off unit norm by more than kQuaternionNormTolerance, a
// demonstration whose rows are not contiguous, change location, or do not increase in t, and a
// table with no rows.
std::vector<Demonstration> parse_pouring_csv(std::string_view text,
                                             std::string source_name = "<string>");
std::vector<Demonstration> read_pouring_csv(const std::string& path);

// Writes the header (after `comment` lines, each prefixed with "# ") and one row per sample:
// t with 4 decimals, positions with 6 (micrometres), quaternions with 8.
void write_pouring_csv(std::ostream& out, const std::vector<Demonstration>& demos,
                       const std::vector<std::string>& comment = {});

}  // namespace riemlab::bimanual
