// The extension module spotkick._spotkick; the package python/spotkick wraps it.
#include <pybind11/pybind11.h>

#include "common/error.hpp"
#include "common/version.hpp"
#include "sim/episode/asset_dir.hpp"

namespace spotkick::python {
namespace py = pybind11;
void bind_episode(py::module_& m);
void bind_policies(py::module_& m);
void bind_batch(py::module_& m);
}  // namespace spotkick::python

PYBIND11_MODULE(_spotkick, m) {
  namespace py = pybind11;
  m.doc() = "spotkick's C++ core: scenarios, episodes, policies, batches.";
  // Bad input (a scenario, an override, a policy's set-up): the message names file, line,
  // key and value, as the CLI's exit status 2 does.
  py::register_exception<spotkick::InputError>(m, "InputError", PyExc_ValueError);
  m.def("asset_dir", &spotkick::sim::asset_dir, "The folder of the shipped assets.");
  m.attr("__version__") = spotkick::spotkick_version();
  m.attr("git_describe") = spotkick::spotkick_git_describe();
  spotkick::python::bind_episode(m);
  spotkick::python::bind_policies(m);
  spotkick::python::bind_batch(m);
}
