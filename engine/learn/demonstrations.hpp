// A user's demonstrations on a manifold chosen at run time, and their CSV file
// (docs/data-format.md).
//
//   # manifold: R1xR3xS3
//   demo,t,x,y,z,qw,qx,qy,qz
//   a,0.00,0.40,0.00,0.30,1,0,0,0
//   ...
//
// A header row; one row per sample; a column named `demo` (any label) groups the rows into
// demonstrations, in the order their labels first appear; the other columns, in order, are the
// manifold's ambient coordinates (quaternions w first). The manifold is given by the caller or by
// a `# manifold: NAME` comment on the first line (both: they must agree). Per demonstration, a
// unit quaternion that flips sign from one sample to the next (q and -q are one rotation, and
// sensors log either) is made continuous; a point of a sphere off unit norm by more than
// kSphereNormTolerance is an error naming the row, the column and the norm, below that it is
// normalised. Every error is a csv::ParseError "FILE:LINE: ..." naming the column where there
// is one.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/manifold/manifold.hpp"

namespace riemlab::learn {

// Beyond this the norm of a point of S^2 or S^3 is a data error, not rounding (1e-3 admits
// quaternions written with 4 decimals).
inline constexpr double kSphereNormTolerance = 1e-3;
// Every coordinate must be within +-kMaxMagnitude (a unit or data error beyond).
inline constexpr double kMaxMagnitude = 1e9;
// At most this many samples and demonstrations in one file (the CSV itself is at most 64 MiB).
inline constexpr std::size_t kMaxSamples = 2'000'000;
inline constexpr std::size_t kMaxDemonstrations = 100'000;

struct Demonstration {
  std::string label;              // the `demo` column
  Eigen::MatrixXd points;         // ambient_dim x samples, in file order
  std::vector<std::size_t> lines; // the source line of each sample
};

struct DemonstrationSet {
  Manifold manifold;
  std::vector<std::string> columns;  // the coordinate columns' names, in order
  std::vector<Demonstration> demos;
  std::string source;                // the file, for messages and provenance
  int sign_flips = 0;                // quaternions negated to make a demonstration continuous
  int normalised = 0;                // sphere points normalised (off by less than the tolerance)

  Eigen::Index samples() const;
  // Every sample of every demonstration, one after the other (demonstration order).
  Eigen::MatrixXd all_points() const;
  // The samples of the demonstrations whose index is (or is not) in `which`.
  Eigen::MatrixXd points_of(const std::vector<std::size_t>& which) const;
};

// Throws csv::ParseError (a DataError) naming the source and line, DimensionError for a bad
// manifold name, FileError (read) for a file that cannot be read.
DemonstrationSet parse_demonstrations_csv(std::string_view text, std::string source,
                                          const std::optional<Manifold>& manifold = {});
DemonstrationSet read_demonstrations_csv(const std::string& path,
                                         const std::optional<Manifold>& manifold = {});

// The `# manifold:` comment, the header (`columns`, or default names per factor when empty:
// R^n r1..rn, S2 x,y,z, S3 qw,qx,qy,qz, numbered when repeated) and one row per sample, every
// number in the shortest form that reads back to the same double.
void write_demonstrations_csv(std::ostream& out, const DemonstrationSet& set,
                              const std::vector<std::string>& comments = {});

// Default coordinate column names of a manifold (as write_demonstrations_csv uses them).
std::vector<std::string> default_columns(const Manifold& m);

}  // namespace riemlab::learn
