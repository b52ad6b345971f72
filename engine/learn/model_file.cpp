// The model file (model_file.hpp, docs/model-format.md).
#include "engine/learn/model_file.hpp"

#include <string>

#include "engine/errors.hpp"
#include "engine/learn/number_output.hpp"

namespace riemlab::learn {
namespace {

const char* stop_name(EmStop s) {
  switch (s) {
    case EmStop::Converged: return "converged";
    case EmStop::StepCap: return "step cap";
    case EmStop::LikelihoodDecreased: return "likelihood decreased";
  }
  return "?";
}

json::Value em_json(const EmReport& r) {
  json::Value e = json::Value::Object{};
  e.set("steps", r.steps);
  e.set("stop", stop_name(r.stop));
  json::Value trace = json::Value::Array{};
  for (double l : r.average_log_likelihood) trace.push_back(l);
  e.set("average_log_likelihood", std::move(trace));
  e.set("rejected_decrease", r.rejected_decrease);
  return e;
}

EmReport em_from_json(const json::Value& e) {
  EmReport r;
  r.steps = e["steps"].integer();
  const std::string stop = e["stop"].string();
  if (stop == "converged") r.stop = EmStop::Converged;
  else if (stop == "step cap") r.stop = EmStop::StepCap;
  else if (stop == "likelihood decreased") r.stop = EmStop::LikelihoodDecreased;
  else throw e["stop"].error("'" + stop + "' is not an EM stop ('converged', 'step cap', "
                             "'likelihood decreased')");
  r.average_log_likelihood = e["average_log_likelihood"].numbers();
  r.rejected_decrease = e.number_or("rejected_decrease", 0.0);
  return r;
}

json::Value regularization_json(const Regularization& r) {
  json::Value v = json::Value::Object{};
  v.set("kind", r.kind == Regularization::Kind::Shrinkage       ? "shrinkage"
                : r.kind == Regularization::Kind::MinEigenvalue ? "min_eigenvalue"
                                                                 : "none");
  v.set("lambda", r.lambda);
  return v;
}

Regularization regularization_from_json(const json::Value& v) {
  const std::string kind = v["kind"].string();
  const double lambda = v["lambda"].number();
  if (kind == "shrinkage") return Regularization::shrinkage(lambda);
  if (kind == "min_eigenvalue") return Regularization::min_eigenvalue(lambda);
  if (kind == "none") return Regularization::none();
  throw v["kind"].error("'" + kind + "' is not a regularization ('none', 'shrinkage', "
                        "'min_eigenvalue')");
}

json::Value gmm_json(const Gmm<Manifold>& gmm, json::Value out) {
  json::Value priors = json::Value::Array{}, means = json::Value::Array{},
              covariances = json::Value::Array{};
  for (std::size_t k = 0; k < gmm.size(); ++k) {
    priors.push_back(gmm.prior(k));
    means.push_back(array_of(gmm.component(k).mean()));
    covariances.push_back(rows_of(gmm.component(k).covariance()));
  }
  out.set("priors", std::move(priors));
  out.set("means", std::move(means));
  out.set("covariances", std::move(covariances));
  return out;
}

Eigen::VectorXd vector_of(const json::Value& v, Eigen::Index size, const char* what) {
  if (!v.is_array() || static_cast<Eigen::Index>(v.size()) != size)
    throw v.error("expected " + std::string(what) + " of " + std::to_string(size) + " numbers");
  const std::vector<double> x = v.numbers();
  return Eigen::Map<const Eigen::VectorXd>(x.data(), size);
}

Eigen::MatrixXd matrix_of(const json::Value& v, int d) {
  if (!v.is_array() || static_cast<int>(v.size()) != d)
    throw v.error("expected a " + std::to_string(d) + " x " + std::to_string(d) +
                  " matrix (rows of numbers)");
  Eigen::MatrixXd m(d, d);
  for (int i = 0; i < d; ++i) m.row(i) = vector_of(v.at(i), d, "a row").transpose();
  return m;
}

// An engine error about a value, placed at that value's path.
template <class F>
auto at_value(const json::Value& v, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const json::TypeError&) {
    throw;
  } catch (const Error& e) {
    throw v.error(e.what());
  }
}

Gmm<Manifold> gmm_from_json(const Manifold& m, const json::Value& v) {
  const json::Value& priors = v["priors"];
  const json::Value& means = v["means"];
  const json::Value& covariances = v["covariances"];
  if (!priors.is_array() || priors.size() == 0 || priors.size() > kMaxComponents)
    throw priors.error("expected 1 to " + std::to_string(kMaxComponents) + " priors");
  const std::size_t k = priors.size();
  if (!means.is_array() || means.size() != k)
    throw means.error("expected " + std::to_string(k) + " means, one per prior");
  if (!covariances.is_array() || covariances.size() != k)
    throw covariances.error("expected " + std::to_string(k) + " covariances, one per prior");
  std::vector<Gaussian<Manifold>> components;
  for (std::size_t i = 0; i < k; ++i) {
    const Eigen::VectorXd mean = vector_of(means.at(i), m.ambient_dim(), "a point");
    const Eigen::MatrixXd cov = matrix_of(covariances.at(i), m.dim());
    components.push_back(at_value(means.at(i), [&] { return Gaussian<Manifold>(m, mean, cov); }));
  }
  return at_value(priors, [&] { return Gmm<Manifold>(priors.numbers(), std::move(components)); });
}

}  // namespace

json::Value to_json(const Model& model) {
  json::Value out = json::Value::Object{};
  out.set("format", model.task_parameterized ? "riemlab-tpgmm" : "riemlab-gmm");
  out.set("version", kModelVersion);
  out.set("manifold", model.manifold().key());
  if (model.task_parameterized) {
    json::Value frames = json::Value::Array{};
    for (const Gmm<Manifold>& g : model.frames) frames.push_back(gmm_json(g, json::Value::Object{}));
    out.set("frames", std::move(frames));
  } else {
    out = gmm_json(model.gmm(), std::move(out));
  }
  const ModelInfo& info = model.info;
  if (info.em) out.set("em", em_json(*info.em));
  if (!info.frame_em.empty()) {
    json::Value frames = json::Value::Array{};
    for (const EmReport& r : info.frame_em) frames.push_back(em_json(r));
    out.set("frame_em", std::move(frames));
  }
  json::Value fit = json::Value::Object{};
  fit.set("components", static_cast<int>(model.gmm().size()));
  if (!info.init.empty()) fit.set("init", info.init);
  fit.set("seed", static_cast<double>(info.seed));
  if (info.regularization) fit.set("regularization", regularization_json(*info.regularization));
  json::Value bic = json::Value::Array{};
  for (const auto& [k, b] : info.bic) {
    json::Value e = json::Value::Object{};
    e.set("components", k);
    e.set("bic", b);
    bic.push_back(std::move(e));
  }
  fit.set("bic", std::move(bic));
  out.set("fit", std::move(fit));
  json::Value data = json::Value::Object{};
  data.set("file", info.data_file);
  data.set("demonstrations", info.demonstrations);
  data.set("samples", static_cast<double>(info.samples));
  data.set("sign_flips", info.sign_flips);
  out.set("data", std::move(data));
  if (!info.command.empty()) out.set("created_by", info.command);
  return out;
}

Model model_from_json(const json::Value& v) {
  const json::Value& format = v["format"];
  const std::string kind = format.string();
  if (kind != "riemlab-gmm" && kind != "riemlab-tpgmm")
    throw format.error("'" + kind + "' is not a riemlab model ('riemlab-gmm' or "
                       "'riemlab-tpgmm')");
  const json::Value& version = v["version"];
  if (version.integer() != kModelVersion)
    throw version.error(std::to_string(version.integer()) + " is a model version this riemlab "
                        "does not read (it reads version " + std::to_string(kModelVersion) + ")");
  const json::Value& name = v["manifold"];
  const Manifold m = at_value(name, [&] { return Manifold::parse(name.string()); });
  Model model{{}, kind == "riemlab-tpgmm", {}};
  if (model.task_parameterized) {
    const json::Value& frames = v["frames"];
    if (!frames.is_array() || frames.size() == 0 || frames.size() > kMaxFrames)
      throw frames.error("expected 1 to " + std::to_string(kMaxFrames) + " frames");
    for (const json::Value& f : frames.as_array()) model.frames.push_back(gmm_from_json(m, f));
  } else {
    model.frames.push_back(gmm_from_json(m, v));
  }
  ModelInfo& info = model.info;
  if (const json::Value* em = v.find("em")) info.em = em_from_json(*em);
  if (const json::Value* frame_em = v.find("frame_em"))
    for (const json::Value& r : frame_em->as_array()) info.frame_em.push_back(em_from_json(r));
  if (const json::Value* fit = v.find("fit")) {
    info.init = fit->string_or("init", "");
    info.seed = static_cast<std::uint64_t>(fit->number_or("seed", 0.0));
    if (const json::Value* r = fit->find("regularization"))
      info.regularization = regularization_from_json(*r);
    if (const json::Value* bic = fit->find("bic"))
      for (const json::Value& e : bic->as_array())
        info.bic.emplace_back(e["components"].integer(), e["bic"].number());
  }
  if (const json::Value* data = v.find("data")) {
    info.data_file = data->string_or("file", "");
    info.demonstrations = static_cast<int>(data->number_or("demonstrations", 0));
    info.samples = static_cast<long long>(data->number_or("samples", 0));
    info.sign_flips = static_cast<int>(data->number_or("sign_flips", 0));
  }
  info.command = v.string_or("created_by", "");
  return model;
}

void write_model(const std::string& path, const Model& model) {
  json::write_file_atomically(path, json::dump(to_json(model)) + "\n");
}

Model read_model(const std::string& path) {
  const json::Value v = json::parse_file(path);
  try {
    return model_from_json(v);
  } catch (const json::TypeError& e) {
    throw json::TypeError(json::located(path, e), e.line);
  }
}

}  // namespace riemlab::learn
