// riemlab.fit: what `riemlab fit` runs (learn::fit_gmm, learn::fit_tpgmm, engine/learn/fit.hpp):
// EM for every K of a range, the model of lowest BIC kept, as a riemlab.Model with the same
// provenance the program writes (docs/python.md, "Your own demonstrations").
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "engine/errors.hpp"
#include "python/src/learn_objects.hpp"

namespace riemlab::python {
namespace {

using namespace pybind11::literals;

// At most this many values of K in one fit, as `riemlab fit --components KMIN:KMAX`.
constexpr int kMaxKValues = 100;

// K, or (KMIN, KMAX) inclusive.
void read_components(py::handle k, learn::FitOptions& o) {
  const auto component_count = [](py::handle v) {
    return static_cast<int>(read_integer(v, "k", 1, learn::kMaxComponents));
  };
  if (py::isinstance<py::sequence>(k) && !py::isinstance<py::str>(k)) {
    const auto range = py::reinterpret_borrow<py::sequence>(k);
    if (range.size() != 2)
      throw py::type_error("k: expected K or a pair (KMIN, KMAX), got " +
                           py::repr(k).cast<std::string>());
    o.k_min = component_count(range[0]);
    o.k_max = component_count(range[1]);
    if (o.k_max < o.k_min)
      throw py::value_error("k: KMAX " + std::to_string(o.k_max) + " is below KMIN " +
                            std::to_string(o.k_min));
    if (o.k_max - o.k_min >= kMaxKValues)  // as `riemlab fit --components` (docs/commands.md)
      throw py::value_error(std::string("k: at most ") + std::to_string(kMaxKValues) +
                            " values of K at once, got " + py::repr(k).cast<std::string>());
  } else {
    o.k_min = o.k_max = component_count(k);
  }
}

learn::FitOptions fit_options(py::handle k, const std::string& init, py::handle seed,
                              py::handle regularization, py::handle max_steps,
                              py::handle time_factor) {
  learn::FitOptions o;
  read_components(k, o);
  if (init != "time" && init != "kmeans++")
    throw py::value_error("init: expected 'time' or 'kmeans++', got '" + init + "'");
  o.init = init == "time" ? learn::Init::Time : learn::Init::KMeans;
  // At most 2^53: the model file holds the seed as a JSON number (a double).
  o.seed = static_cast<std::uint64_t>(read_integer(seed, "seed", 0, std::int64_t{1} << 53));
  o.em.regularization = read_regularization(regularization, "regularization");
  o.em.max_steps = static_cast<int>(read_integer(max_steps, "max_steps", 1, 100000));
  o.time_factor = static_cast<int>(read_integer(time_factor, "time_factor", 0, kMaxFactors - 1));
  return o;
}

// progress(k, step, average_log_likelihood), called with the GIL; `callable` outlives the fit
// (the caller holds it), so the function copies a plain pointer, never a reference count.
learn::FitProgress progress_of(py::handle callable) {
  if (callable.is_none()) return {};
  if (!PyCallable_Check(callable.ptr()))
    throw py::type_error("progress: expected a callable (k, step, average_log_likelihood), got " +
                         py::repr(callable).cast<std::string>());
  PyObject* f = callable.ptr();
  return [f](int k, int step, double l) {
    py::gil_scoped_acquire gil;
    const py::handle function(f);
    function(k, step, l);
  };
}

learn::Model model_of_fits(const std::vector<learn::FitResult>& fits, bool task_parameterized,
                           const learn::FitOptions& o, const std::string& init) {
  learn::Model model{{}, task_parameterized, {}};
  for (const learn::FitResult& f : fits) {
    model.frames.push_back(f.gmm);
    if (task_parameterized) model.info.frame_em.push_back(f.report);
  }
  learn::ModelInfo& info = model.info;  // as `riemlab fit` writes it (app/cmd_fit.cpp)
  info.em = fits.front().report;
  info.init = init;
  info.seed = o.seed;
  info.regularization = o.em.regularization;
  for (const learn::KScore& s : fits.front().scores) info.bic.emplace_back(s.k, s.bic);
  return model;
}

PyModel fit_demonstrations(py::handle demonstrations, py::handle k, const std::string& init,
                           py::handle seed, py::handle regularization, py::handle max_steps,
                           py::handle frames, py::handle time_factor, py::handle progress,
                           const std::string& created_by) {
  const learn::DemonstrationSet& demos =
      *read_demonstrations_arg(demonstrations, "demonstrations").set;
  const learn::FitOptions o =
      fit_options(k, init, seed, regularization, max_steps, time_factor);
  const learn::FitProgress report = progress_of(progress);
  const bool task_parameterized = !frames.is_none();
  learn::DemonstrationFrames f;
  if (task_parameterized) f = read_demonstration_frames_arg(frames, demos, "frames");
  std::vector<learn::FitResult> fits;
  {
    py::gil_scoped_release release;
    if (task_parameterized)
      fits = learn::fit_tpgmm(demos, f, o, report);
    else
      fits.push_back(learn::fit_gmm(demos.manifold, demos.all_points(), o, report));
  }
  learn::Model model = model_of_fits(fits, task_parameterized, o, init);
  describe_data(model.info, demos);
  model.info.command = created_by;
  return {std::make_shared<const learn::Model>(std::move(model))};
}

constexpr const char* kFitModelDoc =
    R"doc(What `riemlab fit` runs: a GMM fitted to riemlab.Demonstrations by EM (Sec. III-C), or with frames a task-parameterized model (one GMM per frame, Sec. III-D); a riemlab.Model.

k: K, or (KMIN, KMAX): every K fitted, the one of lowest BIC = -2 N L + p ln N kept (N samples, L
their average log-likelihood, p = (K - 1) + K (d + d (d + 1) / 2)); model.info["fit"]["bic"]
lists each. init: "time" (K equal bins of the R1 factor time_factor) or "kmeans++" (from seed).
regularization, max_steps: EM's (its other settings are EM's defaults, as the program's).
frames: the demonstrations' frames, a frames file or per demonstration a list of
riemlab.TaskParameters. progress: called as progress(k, step, average_log_likelihood) after every
E step. The same arguments as `riemlab fit` give the same numbers, bit for bit.)doc";

}  // namespace

void bind_fit(py::module_& m) {
  m.def("fit", &fit_demonstrations, "demonstrations"_a, "k"_a, py::kw_only(), "init"_a = "time",
        "seed"_a = 1, "regularization"_a = Regularization::shrinkage(1e-3), "max_steps"_a = 100,
        "frames"_a = py::none(), "time_factor"_a = 0, "progress"_a = py::none(),
        "created_by"_a = "riemlab.fit (Python)", kFitModelDoc);
}

}  // namespace riemlab::python
