// Catch2 matchers for Eigen vectors and matrices, and an exception check naming type and message.
//
//   CHECK_THAT(actual, IsNear(expected, 1e-12));            largest entry of |actual - expected|
//   CHECK_THAT(q, IsNearUpToSign(expected, 1e-8));          the same for q or -q (quaternions)
//   CHECK_RAISES(expr, DomainError, Contains("antipode"));  type and message of the exception
//
// A failure prints both values in full precision and the largest difference found.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <catch2/catch.hpp>
#include <sstream>
#include <string>
#include <utility>

#include "engine/errors.hpp"

namespace riemlab::test {

// Largest entry of |a - b|; infinity when the shapes differ or an entry is not finite.
inline double max_abs_difference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return std::numeric_limits<double>::infinity();
  if (a.size() == 0) return 0.0;
  const double d = (a - b).cwiseAbs().maxCoeff();
  return std::isfinite(d) ? d : std::numeric_limits<double>::infinity();
}

class NearMatcher : public Catch::MatcherBase<Eigen::MatrixXd> {
 public:
  NearMatcher(Eigen::MatrixXd expected, double tolerance, bool up_to_sign)
      : expected_(std::move(expected)), tolerance_(tolerance), up_to_sign_(up_to_sign) {}

  bool match(const Eigen::MatrixXd& actual) const override {
    difference_ = max_abs_difference(actual, expected_);
    if (up_to_sign_) difference_ = std::min(difference_, max_abs_difference(-actual, expected_));
    return difference_ <= tolerance_;
  }

  std::string describe() const override {
    std::ostringstream out;
    out << "is within " << format(tolerance_) << (up_to_sign_ ? " (up to sign)" : "") << " of "
        << format(expected_) << " (largest difference " << format(difference_) << ")";
    return out.str();
  }

 private:
  Eigen::MatrixXd expected_;
  double tolerance_;
  bool up_to_sign_;
  mutable double difference_ = 0.0;
};

template <class Derived>
NearMatcher IsNear(const Eigen::MatrixBase<Derived>& expected, double tolerance) {
  return NearMatcher(expected.template cast<double>().eval(), tolerance, false);
}

// For unit quaternions, where q and -q are the same rotation.
template <class Derived>
NearMatcher IsNearUpToSign(const Eigen::MatrixBase<Derived>& expected, double tolerance) {
  return NearMatcher(expected.template cast<double>().eval(), tolerance, true);
}

// Converts any Eigen expression to the matcher's argument type (CHECK_THAT needs one type).
template <class Derived>
Eigen::MatrixXd dense(const Eigen::MatrixBase<Derived>& m) {
  return m.template cast<double>().eval();
}

}  // namespace riemlab::test

// Checks that expr throws an exception of type `type` whose what() satisfies `matcher`.
#define CHECK_RAISES(expr, type, matcher) \
  do {                                    \
    CHECK_THROWS_AS(expr, type);          \
    CHECK_THROWS_WITH(expr, matcher);     \
  } while (false)
