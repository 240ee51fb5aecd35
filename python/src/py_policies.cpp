#include "py_policies.hpp"

#include <pybind11/stl.h>

#include <cmath>
#include <string>

#include "behavior/penalty_behavior.hpp"
#include "common/error.hpp"
#include "py_convert.hpp"
#include "sim/episode/policy_error.hpp"

namespace spotkick::python {

PyRef::~PyRef() {
  if (!Py_IsInitialized()) {
    object_.release();  // the interpreter is gone: nothing left to release it to
    return;
  }
  py::gil_scoped_acquire gil;
  object_ = py::object();
}

py::object policy_instance(const py::object& policy) {
  return py::isinstance<py::type>(policy) ? policy() : policy;
}

namespace {

// Calls CALLABLE(ARG) under the GIL the caller holds; a Python exception becomes a
// PolicyError with its type and message (its first line).
py::object call_policy(const py::object& callable, const py::object& arg) {
  try {
    return callable(arg);
  } catch (py::error_already_set& e) {
    std::string what = e.what();
    what = what.substr(0, what.find('\n'));
    throw sim::PolicyError("Python " + what);
  }
}

double attribute_or(const py::object& object, const char* name, double fallback) {
  if (!py::hasattr(object, name)) return fallback;
  return py::cast<double>(object.attr(name));
}

class PythonKeeper : public sim::KeeperPolicy {
 public:
  PythonKeeper(py::object callable, double start_y_m)
      : callable_(callable),
        start_y_m_(attribute_or(callable, "start_y_m", start_y_m)),
        period_s_(1.0 / attribute_or(callable, "rate_hz", 30.0)) {
    if (!(period_s_ > 0.0) || !std::isfinite(period_s_))
      throw InputError("a Python keeper's rate_hz must be a positive number");
  }
  double start_y_m() const override { return start_y_m_; }
  sim::KeeperCommand decide(const sim::KeeperObservation& obs) override {
    if (obs.time_s + 1e-9 < next_call_s_) return held_;
    while (next_call_s_ <= obs.time_s + 1e-9) next_call_s_ += period_s_;
    py::gil_scoped_acquire gil;
    const py::object action = call_policy(callable_.get(), keeper_observation_to_dict(obs));
    held_ = keeper_command_from(action, obs);
    return held_;
  }

 private:
  PyRef callable_;
  double start_y_m_, period_s_;
  double next_call_s_ = 0.0;
  sim::KeeperCommand held_;
};

class PythonKicker : public sim::KickerPolicy {
 public:
  PythonKicker(py::object callable, const sim::EpisodeModel& m)
      : callable_(callable),
        behavior_(m.automaton, sim::field_info_of(m.scenario), m.behavior_params) {}
  behavior::BehaviorOutput tick(const behavior::BehaviorInput& in) override {
    KickerAction action;
    {
      py::gil_scoped_acquire gil;
      action =
          kicker_action_from(call_policy(callable_.get(), kicker_input_to_dict(in, state_path_)));
    }
    if (action.aim_y_m) behavior_.set_aim(action.aim_y_m);
    behavior::BehaviorOutput out = behavior_.tick(in);
    state_path_ = out.trace.state_path;
    if (action.motion) out.motion = out.trace.motion = *action.motion;
    if (action.head) out.head = out.trace.head = *action.head;
    return out;
  }

 private:
  PyRef callable_;
  behavior::PenaltyBehavior behavior_;
  std::string state_path_;
};

}  // namespace

std::shared_ptr<sim::KeeperPolicy> make_python_keeper(py::object callable, double start_y_m) {
  return std::make_shared<PythonKeeper>(std::move(callable), start_y_m);
}

std::shared_ptr<sim::KickerPolicy> make_python_kicker(py::object callable,
                                                      const sim::EpisodeModel& model) {
  return std::make_shared<PythonKicker>(std::move(callable), model);
}

void register_python_keeper(const std::string& name, py::object policy) {
  auto held = std::make_shared<PyRef>(std::move(policy));
  sim::register_keeper_policy(name, [held](const sim::KeeperDef& def, Rng) {
    py::gil_scoped_acquire gil;
    return std::make_unique<PythonKeeper>(policy_instance(held->get()), def.y_m);
  });
}

void register_python_kicker(const std::string& name, py::object policy) {
  auto held = std::make_shared<PyRef>(std::move(policy));
  sim::register_kicker_policy(name, [held](const sim::EpisodeModel& model, std::uint64_t) {
    py::gil_scoped_acquire gil;
    return std::make_unique<PythonKicker>(policy_instance(held->get()), model);
  });
}

void bind_policies(py::module_& m) {
  m.def("register_keeper_policy", &register_python_keeper, py::arg("name"), py::arg("policy"),
        "Registers POLICY (a class: one instance per episode; or a callable) as keeper policy "
        "NAME for scenarios loaded afterwards (keeper: {policy: NAME}), episodes and batches.");
  m.def("register_kicker_policy", &register_python_kicker, py::arg("name"), py::arg("policy"),
        "Registers POLICY (a class: one instance per episode; or a callable) as kicker policy "
        "NAME for scenarios loaded afterwards (kicker: {policy: NAME}).");
  m.def("keeper_policy_names", &sim::keeper_policy_names, "Registered keeper policies.");
  m.def("kicker_policy_names", &sim::kicker_policy_names, "Registered kicker policies.");
}

}  // namespace spotkick::python
