// The batch maps of Table I (batch.hpp).
#include "engine/manifold/batch.hpp"

#include <thread>

namespace riemlab {
namespace detail {

int batch_threads(std::size_t n, const BatchOptions& options) {
  if (options.threads < 0)
    throw Error("batch: threads must be >= 0 (0 = automatic), got " +
                std::to_string(options.threads));
  if (options.threads > 0)
    return static_cast<int>(std::min<std::size_t>(options.threads, std::max<std::size_t>(n, 1)));
  const std::size_t hardware = std::max(1u, std::thread::hardware_concurrency());
  return static_cast<int>(std::max<std::size_t>(
      1, std::min(hardware, n / BatchOptions::kMinPointsPerThread)));
}

void check_batch_sizes(std::size_t in, std::size_t out, std::string_view operation) {
  if (in != out)
    throw DimensionError(std::string(operation) + ": " + std::to_string(in) + " inputs but " +
                         std::to_string(out) + " outputs");
}

}  // namespace detail

void log_many(const Manifold& m, ConstVectorRef g, ConstMatrixRef x, MatrixRef out,
              const BatchOptions& options) {
  constexpr std::string_view op = "log_many";
  detail::check_batch_sizes(x.cols(), out.cols(), op);
  m.check_point_size(x.rows(), "log_many: points");
  m.check_tangent_size(out.rows(), "log_many: output");
  const MapsAt<Manifold> at(m, g);
  detail::for_chunks(x.cols(), options, [&](std::size_t begin, std::size_t end) {
    at.log_columns(x.middleCols(begin, end - begin), out.middleCols(begin, end - begin), true, op,
                   begin);
  });
}

void exp_many(const Manifold& m, ConstVectorRef g, ConstMatrixRef v, MatrixRef out,
              const BatchOptions& options) {
  constexpr std::string_view op = "exp_many";
  detail::check_batch_sizes(v.cols(), out.cols(), op);
  m.check_tangent_size(v.rows(), "exp_many: tangent vectors");
  m.check_point_size(out.rows(), "exp_many: output");
  const MapsAt<Manifold> at(m, g, m.name() + " Exp_g: base point g");
  detail::for_chunks(v.cols(), options, [&](std::size_t begin, std::size_t end) {
    at.exp_columns(v.middleCols(begin, end - begin), out.middleCols(begin, end - begin), op,
                   begin);
  });
}

}  // namespace riemlab
