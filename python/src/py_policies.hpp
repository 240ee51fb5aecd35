// Kicker and keeper policies written in Python: any callable taking an observation dict and
// returning an action dict (or None). They run inside C++ episodes on any thread; each call
// takes the GIL, and an exception raised in Python ends that episode with outcome `error`
// naming it (sim::PolicyError), never the process.
//
// A keeper callable is asked RATE_HZ times a second of simulated time (its attribute
// `rate_hz`, default 30, the shipped camera rate), its action holding in between; it sees
// the true ball, as the scripted references do (docs/python.md). A kicker callable is
// asked every control tick, before the shipped behaviour (the paper's automaton) ticks:
// {"aim_y"} steers that behaviour's aim, motion or head requests replace its own.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>

#include "sim/episode/episode.hpp"
#include "sim/episode/keeper_policy.hpp"
#include "sim/episode/kicker_policy.hpp"

namespace spotkick::python {

namespace py = pybind11;

/// A Python object held from C++: released under the GIL, or dropped unreleased when the
/// interpreter has already gone (objects in C++ registries outlive it).
class PyRef {
 public:
  explicit PyRef(py::object object) : object_(std::move(object)) {}
  ~PyRef();
  PyRef(const PyRef&) = delete;
  PyRef& operator=(const PyRef&) = delete;
  const py::object& get() const { return object_; }

 private:
  py::object object_;
};

/// The callable that decides for one episode: a fresh instance when POLICY is a class (so
/// state never leaks between episodes), else POLICY itself. Needs the GIL.
py::object policy_instance(const py::object& policy);

/// A keeper driven by CALLABLE; START_Y_M: where it stands at the start (the object's
/// `start_y_m` attribute when it has one).
std::shared_ptr<sim::KeeperPolicy> make_python_keeper(py::object callable, double start_y_m);

/// A kicker driven by CALLABLE on top of MODEL's shipped behaviour.
std::shared_ptr<sim::KickerPolicy> make_python_kicker(py::object callable,
                                                      const sim::EpisodeModel& model);

/// Registers POLICY (a class or a callable) as keeper / kicker policy NAME, for scenarios
/// (keeper: {policy: NAME}, kicker: {policy: NAME}) loaded afterwards, episodes and batches.
void register_python_keeper(const std::string& name, py::object policy);
void register_python_kicker(const std::string& name, py::object policy);

void bind_policies(py::module_& m);

}  // namespace spotkick::python
