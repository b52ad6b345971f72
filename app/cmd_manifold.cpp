// `riemlab manifold NAME [--json]`: describes a manifold given in the paper's notation
// ("R1xR3xS3"): its factors with their coordinates in points and tangent vectors, its sizes and
// its origin e; a name the engine refuses is a usage error naming what is wrong in it. The
// manifold every other command takes (--manifold) is read by the same Manifold::parse.
#include <cstdio>
#include <string>

#include "app/cli/arguments.hpp"
#include "app/commands.hpp"
#include "engine/errors.hpp"
#include "engine/io/json.hpp"
#include "engine/manifold/manifold.hpp"

namespace riemlab::app {

namespace {

constexpr const char* kManifoldUsage =
    "usage: riemlab manifold NAME [--json]\n"
    "\n"
    "Describes the manifold NAME: a product of factors R<n> (1 <= n <= 1024), S2, S3, SPD<n>\n"
    "(1 <= n <= 16) joined by 'x' (R1xR3xS3: time, a position and a unit quaternion w first;\n"
    "R1xSPD2: time and a 2 x 2 SPD matrix; also 'R1 x S2', 'r1*s2').\n"
    "At most 64 factors and dimension 1024; a name of at most 4096 characters.\n"
    "\n"
    "  --json   print the description as JSON\n";

struct ManifoldArguments {
  std::string name;
  bool json = false;
  bool help = false;
};

ManifoldArguments parse_manifold_arguments(Args all) {
  ManifoldArguments o;
  bool named = false;
  for (cli::ArgumentReader args(all); !args.done();) {
    const std::string_view a = args.next();
    if (a == "--help" || a == "-h") {
      o.help = true;
      return o;
    } else if (a == "--json") {
      o.json = true;
    } else if (!a.starts_with("--") && !named) {
      o.name = std::string(a);
      named = true;
    } else {
      throw cli::unknown_argument(a);
    }
  }
  if (!named) throw cli::UsageError("needs a manifold NAME, e.g. R1xR3xS3");
  try {
    (void)Manifold::parse(o.name);
  } catch (const DimensionError& e) {
    throw cli::UsageError(e.what());
  }
  return o;
}

json::Value describe(const Manifold& m) {
  json::Value factors = json::Value::Array{};
  for (int i = 0; i < m.factor_count(); ++i) {
    json::Value f = json::Value::Object{};
    f.set("factor", m.factor(i).name());
    f.set("point_coordinates", json::Value::Array{json::Value(m.point_offset(i)),
                                                  json::Value(m.point_offset(i + 1))});
    f.set("tangent_coordinates", json::Value::Array{json::Value(m.tangent_offset(i)),
                                                    json::Value(m.tangent_offset(i + 1))});
    factors.push_back(std::move(f));
  }
  json::Value out = json::Value::Object{};
  out.set("manifold", m.key());
  out.set("dim", m.dim());
  out.set("ambient_dim", m.ambient_dim());
  out.set("factors", std::move(factors));
  json::Value origin = json::Value::Array{};
  for (double x : m.origin()) origin.push_back(json::Value(x));
  out.set("origin", std::move(origin));
  return out;
}

void print_text(const Manifold& m) {
  std::printf("%s: dimension %d, a point has %d coordinates\n", m.name().c_str(), m.dim(),
              m.ambient_dim());
  for (int i = 0; i < m.factor_count(); ++i)
    std::printf("  factor %d  %-5s point [%d, %d)  tangent [%d, %d)\n", i,
                m.factor(i).name().c_str(), m.point_offset(i), m.point_offset(i + 1),
                m.tangent_offset(i), m.tangent_offset(i + 1));
  std::printf("  origin e = %s\n", format(m.origin()).c_str());
}

}  // namespace

void check_manifold_arguments(Args args) { (void)parse_manifold_arguments(args); }

int run_manifold(Args args) {
  const ManifoldArguments o = parse_manifold_arguments(args);
  if (o.help) {
    std::fputs(kManifoldUsage, stdout);
    return 0;
  }
  const Manifold m = Manifold::parse(o.name);
  if (o.json) {
    std::printf("%s\n", json::dump(describe(m)).c_str());
  } else {
    print_text(m);
  }
  return 0;
}

}  // namespace riemlab::app
