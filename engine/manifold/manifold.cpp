// The run-time manifold: its layout, its name, and the maps of Table I factor by factor.
#include "engine/manifold/manifold.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>

#include "engine/errors.hpp"

namespace riemlab {
namespace {

// The factors a name lists: uppercase, without blanks and '^', split at 'x', '*' and U+00D7.
std::vector<FactorPtr> parse_factors(std::string_view text) {
  // (appended piece by piece: GCC 12 warns -Wstringop-overflow falsely on "'" + std::string)
  std::string quoted = "'";
  quoted += text.substr(0, 80);
  quoted += text.size() > 80 ? "...'" : "'";
  if (text.size() > kMaxNameLength)
    throw DimensionError("manifold name " + quoted + " has " + std::to_string(text.size()) +
                         " characters (at most " + std::to_string(kMaxNameLength) + ")");
  std::vector<std::string> tokens(1);
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = text[i];
    const bool times = c == 0xC3 && i + 1 < text.size() &&
                       static_cast<unsigned char>(text[i + 1]) == 0x97;
    if (times || c == '*' || c == 'x' || c == 'X') {
      if (times) ++i;
      if (tokens.size() == static_cast<std::size_t>(kMaxFactors))
        throw DimensionError("manifold name " + quoted + " has more than " +
                             std::to_string(kMaxFactors) + " factors");
      tokens.emplace_back();
    } else if (c != ' ' && c != '\t' && c != '^') {
      tokens.back() += static_cast<char>(std::toupper(c));
    }
  }
  std::vector<FactorPtr> factors;
  for (std::size_t k = 0; k < tokens.size(); ++k) {
    if (tokens[k].empty())
      throw DimensionError("manifold name " + quoted + ": factor " + std::to_string(k + 1) +
                           " of " + std::to_string(tokens.size()) + " is empty (factors: " +
                           factor_kinds_help() + ", joined by 'x')");
    FactorPtr f;
    try {
      f = parse_factor(tokens[k]);
    } catch (const DimensionError& e) {
      throw DimensionError("manifold name " + quoted + ": " + e.what());
    }
    if (!f)
      throw DimensionError("manifold name " + quoted + ": unknown factor '" + tokens[k] +
                           "' (factors: " + factor_kinds_help() + ", joined by 'x')");
    factors.push_back(std::move(f));
  }
  return factors;
}

// f() for factor i of a product; a DomainError is rethrown saying where in the product it is.
template <class F>
void in_factor(const Manifold& m, int i, F&& f) {
  if (m.factor_count() == 1) {
    f();
    return;
  }
  try {
    f();
  } catch (const DomainError& e) {
    throw DomainError(std::string(e.what()) + " (factor " + std::to_string(i) + ", " +
                      m.factor(i).name() + ", of " + m.name() + ")");
  }
}

}  // namespace

Manifold::Manifold(std::vector<FactorPtr> factors) {
  if (factors.empty()) throw DimensionError("a manifold needs at least one factor");
  if (factors.size() > static_cast<std::size_t>(kMaxFactors))
    throw DimensionError("a manifold has at most " + std::to_string(kMaxFactors) +
                         " factors, got " + std::to_string(factors.size()));
  auto layout = std::make_shared<Layout>();
  layout->point_offset.push_back(0);
  layout->tangent_offset.push_back(0);
  for (const FactorPtr& f : factors) {
    if (!f) throw DimensionError("a manifold's factor is null");
    if (layout->tangent_offset.back() + f->dim() > kMaxDim)
      throw DimensionError("a manifold has dimension at most " + std::to_string(kMaxDim) +
                           "; these factors have " +
                           std::to_string(layout->tangent_offset.back() + f->dim()) + " or more");
    layout->point_offset.push_back(layout->point_offset.back() + f->ambient_dim());
    layout->tangent_offset.push_back(layout->tangent_offset.back() + f->dim());
    layout->name += (layout->name.empty() ? "" : " x ") + f->name();
    layout->key += (layout->key.empty() ? "" : "x") + f->name();
  }
  layout->factors = std::move(factors);
  layout_ = std::move(layout);
}

Manifold Manifold::parse(std::string_view text) { return Manifold(parse_factors(text)); }
Manifold Manifold::euclidean(int n) { return Manifold({euclidean_factor(n)}); }
const Manifold& Manifold::sphere2() {
  static const Manifold m({sphere2_factor()});
  return m;
}
const Manifold& Manifold::sphere3() {
  static const Manifold m({sphere3_factor()});
  return m;
}

Manifold operator*(const Manifold& a, const Manifold& b) {
  std::vector<FactorPtr> factors = a.layout_->factors;
  factors.insert(factors.end(), b.layout_->factors.begin(), b.layout_->factors.end());
  return Manifold(std::move(factors));
}

Manifold Manifold::sub(std::span<const int> factors) const {
  std::vector<FactorPtr> out;
  std::vector<bool> seen(factor_count(), false);
  for (int i : factors) {
    if (i < 0 || i >= factor_count())
      throw DimensionError(name() + " has factors 0 to " + std::to_string(factor_count() - 1) +
                           "; there is no factor " + std::to_string(i));
    if (seen[i])
      throw DimensionError("factor " + std::to_string(i) + " of " + name() +
                           " is listed twice");
    seen[i] = true;
    out.push_back(layout_->factors[i]);
  }
  return Manifold(std::move(out));
}

void Manifold::check_point_size(Eigen::Index size, std::string_view what) const {
  if (size != ambient_dim())
    throw DimensionError(std::string(what) + ": a point of " + name() + " has " +
                         std::to_string(ambient_dim()) + " coordinates, got " +
                         std::to_string(size));
}
void Manifold::check_tangent_size(Eigen::Index size, std::string_view what) const {
  if (size != dim())
    throw DimensionError(std::string(what) + ": a tangent vector of " + name() + " has " +
                         std::to_string(dim()) + " coordinates, got " + std::to_string(size));
}
void Manifold::check_matrix_size(Eigen::Index rows, Eigen::Index cols,
                                 std::string_view what) const {
  if (rows != dim() || cols != dim())
    throw DimensionError(std::string(what) + ": a matrix on " + name() + " is " +
                         std::to_string(dim()) + " x " + std::to_string(dim()) + ", got " +
                         std::to_string(rows) + " x " + std::to_string(cols));
}

Eigen::VectorXd Manifold::origin() const {
  Eigen::VectorXd e(ambient_dim());
  for (int i = 0; i < factor_count(); ++i) factor(i).origin(e.data() + point_offset(i));
  return e;
}

void Manifold::exp(ConstVectorRef g, ConstVectorRef v, VectorRef x) const {
  check_point_size(g.size(), "Exp_g: base point g");
  check_tangent_size(v.size(), "Exp_g: tangent vector v");
  check_point_size(x.size(), "Exp_g: output");
  for (int i = 0; i < factor_count(); ++i)
    in_factor(*this, i, [&] {
      factor(i).exp(g.data() + point_offset(i), v.data() + tangent_offset(i),
                    x.data() + point_offset(i));
    });
}

void Manifold::log(ConstVectorRef g, ConstVectorRef x, VectorRef v) const {
  check_point_size(g.size(), "Log_g: base point g");
  check_point_size(x.size(), "Log_g: argument x");
  check_tangent_size(v.size(), "Log_g: output");
  for (int i = 0; i < factor_count(); ++i)
    in_factor(*this, i, [&] {
      factor(i).log(g.data() + point_offset(i), x.data() + point_offset(i),
                    v.data() + tangent_offset(i));
    });
}

void Manifold::action(ConstVectorRef g, ConstVectorRef h, ConstVectorRef p, VectorRef out) const {
  check_point_size(g.size(), "action: point g");
  check_point_size(h.size(), "action: point h");
  check_point_size(p.size(), "action: point p");
  check_point_size(out.size(), "action: output");
  for (int i = 0; i < factor_count(); ++i)
    in_factor(*this, i, [&] {
      const int o = point_offset(i);
      factor(i).action(g.data() + o, h.data() + o, p.data() + o, out.data() + o);
    });
}

void Manifold::transport(ConstVectorRef g, ConstVectorRef h, MatrixRef r) const {
  check_point_size(g.size(), "transport: point g");
  check_point_size(h.size(), "transport: point h");
  check_matrix_size(r.rows(), r.cols(), "transport: output");
  r.setZero();
  for (int i = 0; i < factor_count(); ++i)
    in_factor(*this, i, [&] {
      const int t = tangent_offset(i);
      factor(i).transport(g.data() + point_offset(i), h.data() + point_offset(i),
                          &r(t, t), r.outerStride());
    });
}

double Manifold::distance(ConstVectorRef g, ConstVectorRef h) const {
  check_point_size(g.size(), "distance: point g");
  check_point_size(h.size(), "distance: point h");
  if (factor_count() == 1) return factor(0).distance(g.data(), h.data());
  double d2 = 0.0;
  for (int i = 0; i < factor_count(); ++i) {
    const double d = factor(i).distance(g.data() + point_offset(i), h.data() + point_offset(i));
    d2 += d * d;
  }
  return std::sqrt(d2);
}

void Manifold::project(ConstVectorRef x, VectorRef out) const {
  check_point_size(x.size(), "project: point");
  check_point_size(out.size(), "project: output");
  for (int i = 0; i < factor_count(); ++i)
    factor(i).project(x.data() + point_offset(i), out.data() + point_offset(i));
}

void Manifold::check_point(ConstVectorRef x, std::string_view context) const {
  check_point_size(x.size(), context);
  for (int i = 0; i < factor_count(); ++i)
    in_factor(*this, i, [&] { factor(i).check_point(x.data() + point_offset(i), context); });
}

Eigen::VectorXd Manifold::exp(ConstVectorRef g, ConstVectorRef v) const {
  Eigen::VectorXd x(ambient_dim());
  exp(g, v, x);
  return x;
}
Eigen::VectorXd Manifold::log(ConstVectorRef g, ConstVectorRef x) const {
  Eigen::VectorXd v(dim());
  log(g, x, v);
  return v;
}
Eigen::VectorXd Manifold::action(ConstVectorRef g, ConstVectorRef h, ConstVectorRef p) const {
  Eigen::VectorXd out(ambient_dim());
  action(g, h, p, out);
  return out;
}
Eigen::MatrixXd Manifold::transport(ConstVectorRef g, ConstVectorRef h) const {
  Eigen::MatrixXd r(dim(), dim());
  transport(g, h, r);
  return r;
}
Eigen::VectorXd Manifold::project(ConstVectorRef x) const {
  Eigen::VectorXd out(ambient_dim());
  project(x, out);
  return out;
}

// ---- MapsAt<Manifold> --------------------------------------------------------------------------

MapsAt<Manifold>::MapsAt(const Manifold& manifold, ConstVectorRef g, std::string_view context)
    : manifold_(manifold), g_(g), state_offset_(manifold.factor_count() + 1) {
  if (g.size() != manifold_.ambient_dim())
    manifold_.check_point_size(g.size(), context.empty() ? "Log_g: base point g" : context);
  const int n = manifold_.factor_count();
  state_offset_[0] = 0;
  for (int i = 0; i < n; ++i)
    state_offset_[i + 1] = state_offset_[i] + manifold_.factor(i).prepared_size();
  state_ = SmallBuffer<double, 48>(state_offset_[n]);
  for (int i = 0; i < n; ++i)
    in_factor(manifold_, i, [&] {
      manifold_.factor(i).prepare(g_.data() + manifold_.point_offset(i),
                                  state_.data() + state_offset_[i], context);
    });
}

void MapsAt<Manifold>::log(ConstVectorRef x, VectorRef v) const {
  manifold_.check_point_size(x.size(), "Log_g: argument x");
  manifold_.check_tangent_size(v.size(), "Log_g: output");
  for (int i = 0; i < manifold_.factor_count(); ++i)
    in_factor(manifold_, i, [&] {
      manifold_.factor(i).log_at(state_.data() + state_offset_[i],
                                 x.data() + manifold_.point_offset(i),
                                 v.data() + manifold_.tangent_offset(i), true);
    });
}

void MapsAt<Manifold>::log_unchecked(const double* x, double* v) const {
  for (int i = 0; i < manifold_.factor_count(); ++i)
    manifold_.factor(i).log_at(state_.data() + state_offset_[i], x + manifold_.point_offset(i),
                               v + manifold_.tangent_offset(i), false);
}

void MapsAt<Manifold>::exp(ConstVectorRef v, VectorRef x) const {
  manifold_.check_tangent_size(v.size(), "Exp_g: tangent vector v");
  manifold_.check_point_size(x.size(), "Exp_g: output");
  for (int i = 0; i < manifold_.factor_count(); ++i)
    in_factor(manifold_, i, [&] {
      manifold_.factor(i).exp_at(state_.data() + state_offset_[i],
                                 v.data() + manifold_.tangent_offset(i),
                                 x.data() + manifold_.point_offset(i));
    });
}

Eigen::VectorXd MapsAt<Manifold>::log(ConstVectorRef x) const {
  Eigen::VectorXd v(manifold_.dim());
  log(x, v);
  return v;
}
Eigen::VectorXd MapsAt<Manifold>::exp(ConstVectorRef v) const {
  Eigen::VectorXd x(manifold_.ambient_dim());
  exp(v, x);
  return x;
}

void MapsAt<Manifold>::log_columns(ConstMatrixRef x, MatrixRef v, bool check,
                                   std::string_view operation, Eigen::Index first) const {
  if (x.rows() != manifold_.ambient_dim())
    manifold_.check_point_size(x.rows(), std::string(operation) + ": points");
  if (v.rows() != manifold_.dim())
    manifold_.check_tangent_size(v.rows(), std::string(operation) + ": output");
  if (x.cols() != v.cols())
    throw DimensionError(std::string(operation) + ": " + std::to_string(x.cols()) +
                         " points but " + std::to_string(v.cols()) + " outputs");
  const Eigen::Index n = x.cols();
  if (manifold_.factor_count() == 1 && x.outerStride() == x.rows() &&
      v.outerStride() == v.rows()) {
    manifold_.factor(0).log_at_many(state_.data(), x.data(), v.data(), n, check, operation, first);
    return;
  }
  for (Eigen::Index j = 0; j < n; ++j) {
    try {
      if (check) {
        log(x.col(j), v.col(j));
      } else {
        log_unchecked(x.data() + j * x.outerStride(), v.data() + j * v.outerStride());
      }
    } catch (const DomainError& e) {
      throw DomainError(std::string(operation) + ": point " + std::to_string(first + j) + ": " +
                        e.what());
    }
  }
}

void MapsAt<Manifold>::exp_columns(ConstMatrixRef v, MatrixRef x, std::string_view operation,
                                   Eigen::Index first) const {
  if (v.rows() != manifold_.dim())
    manifold_.check_tangent_size(v.rows(), std::string(operation) + ": tangent vectors");
  if (x.rows() != manifold_.ambient_dim())
    manifold_.check_point_size(x.rows(), std::string(operation) + ": output");
  if (x.cols() != v.cols())
    throw DimensionError(std::string(operation) + ": " + std::to_string(v.cols()) +
                         " tangent vectors but " + std::to_string(x.cols()) + " outputs");
  const Eigen::Index n = v.cols();
  if (manifold_.factor_count() == 1 && x.outerStride() == x.rows() &&
      v.outerStride() == v.rows()) {
    manifold_.factor(0).exp_at_many(state_.data(), v.data(), x.data(), n, operation, first);
    return;
  }
  for (Eigen::Index j = 0; j < n; ++j) {
    try {
      exp(v.col(j), x.col(j));
    } catch (const DomainError& e) {
      throw DomainError(std::string(operation) + ": point " + std::to_string(first + j) + ": " +
                        e.what());
    }
  }
}

}  // namespace riemlab
