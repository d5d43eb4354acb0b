// python: the `starling._policy` extension (pybind11): a trained checkpoint's policy to act with
// (learn/policy.hpp). A module of its own because it links the learning layer and with it
// LibTorch: `import starling` stays free of LibTorch's load time, which only starling.Policy pays.
// Its errors are starling._core's InputError and SimulationError, so one `except` catches both.
#include "core/errors.hpp"
#include "learn/policy.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>

namespace py = pybind11;

PYBIND11_MODULE(_policy, m) {
  using namespace starling;
  m.doc() = "A trained Starling checkpoint's policy (learning layer, LibTorch); use starling.Policy";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(py::module_::import("starling._core").attr("InputError").ptr(), e.what());
    } catch (const SimulationError& e) {
      PyErr_SetString(py::module_::import("starling._core").attr("SimulationError").ptr(), e.what());
    }
  });

  py::class_<learn::Policy>(m, "Policy")
      .def(py::init([](const std::string& checkpoint, const std::string& precision, double obs_clip, std::uint64_t seed) {
             learn::PolicyDef def;
             def.precision = learn::resolve_precision(precision).precision;
             def.obs_clip = obs_clip;
             def.seed = seed;
             return std::make_unique<learn::Policy>(checkpoint, def);
           }),
           py::arg("checkpoint"), py::arg("precision"), py::arg("obs_clip"), py::arg("seed"))
      .def_property_readonly("algorithm", &learn::Policy::algorithm)
      .def_property_readonly("obs_dim", &learn::Policy::obs_dim)
      .def_property_readonly("seed", &learn::Policy::seed)
      .def_property_readonly("log_std", [](const learn::Policy& p) {
        const auto s = p.log_std();
        return py::make_tuple(s[0], s[1]);
      })
      .def(
          "act",
          [](learn::Policy& p, py::array_t<float, py::array::c_style | py::array::forcecast> obs, bool deterministic) {
            if (obs.ndim() != 2 || obs.shape(1) != p.obs_dim()) {
              throw InputError("Policy.act takes observations of shape [rows, " + std::to_string(p.obs_dim()) +
                               "] (one row per agent), got " + std::to_string(obs.ndim()) + " dimension(s)" +
                               (obs.ndim() >= 2 ? " of width " + std::to_string(obs.shape(1)) : std::string()));
            }
            const auto rows = static_cast<int>(obs.shape(0));
            py::array_t<float> out({static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(2)});
            p.act({obs.data(), static_cast<std::size_t>(obs.size())}, rows,
                  {out.mutable_data(), static_cast<std::size_t>(out.size())}, deterministic);
            return out;
          },
          py::arg("obs"), py::arg("deterministic") = true);
}
