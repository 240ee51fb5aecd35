// spotkick.Scenario (a loaded episode model, shared by any number of episodes) and
// spotkick.Episode (one episode stepped a control tick at a time).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <memory>
#include <string>

#include "common/error.hpp"
#include "common/input_file.hpp"
#include "common/yaml_reader.hpp"
#include "py_convert.hpp"
#include "py_policies.hpp"
#include "sim/episode/episode.hpp"
#include "sim/episode/result_json.hpp"
#include "sim/episode/scenario.hpp"

namespace spotkick::python {

namespace {

using Model = std::shared_ptr<sim::EpisodeModel>;  // pybind11 holds no const T

// Folds OVER into BASE: mappings key by key, anything else replaced. A keeper's `policy:`
// replaces the file's `script:` (its older name) and the other way round.
void merge_into(YAML::Node base, const YAML::Node& over, const std::string& path = "") {
  if (path == "keeper")
    for (const auto& [key, alias] : {std::pair{"policy", "script"}, std::pair{"script", "policy"}})
      if (over[key] && base[alias]) base.remove(alias);
  for (const auto& entry : over) {
    const std::string key = entry.first.as<std::string>();
    YAML::Node target = base[key];
    if (target.IsMap() && entry.second.IsMap()) {
      merge_into(target, entry.second, path.empty() ? key : path + "." + key);
    } else {
      base[key] = entry.second;
    }
  }
}

// The scenario at PATH with OVERRIDES_JSON (a JSON object of scenario keys) folded in. The
// merged text is read as "PATH with overrides", so an error names the override.
Model load_model(const std::string& path, const std::string& overrides_json) {
  py::gil_scoped_release nogil;
  if (overrides_json.empty() || overrides_json == "{}")
    return std::make_shared<sim::EpisodeModel>(sim::EpisodeModel::load(path));
  // Both read as every input is (syntax, duplicate keys, size); JSON is YAML.
  const YamlDocument doc = YamlDocument::load(path);
  if (doc.node().IsDefined() && !doc.node().IsNull()) doc.root_map();  // a mapping, or throws
  YAML::Node base = doc.node().IsMap() ? YAML::Clone(doc.node()) : YAML::Node(YAML::NodeType::Map);
  const YAML::Node over = YamlDocument::parse(overrides_json, "overrides").node();
  if (!over["name"] && !base["name"]) base["name"] = file_stem(path);
  merge_into(base, over);
  YAML::Emitter text;
  text << base;
  const std::string dir = std::filesystem::path(path).parent_path().string();
  sim::Scenario s = sim::parse_scenario(text.c_str(), path + " with overrides " + overrides_json,
                                        dir.empty() ? "." : dir);
  return std::make_shared<sim::EpisodeModel>(sim::EpisodeModel::from_scenario(s, path));
}

// A read-only HxWx3 view of FRAME's pixels (no copy): the memory lives as long as the array,
// its content is the camera's buffer, which the next frame overwrites.
py::object image_of(const cv::Mat& frame) {
  if (frame.empty()) return py::none();
  if (frame.type() != CV_8UC3) throw std::logic_error("camera frames are 8-bit RGB");
  auto* keep = new cv::Mat(frame);  // shares the pixels, counted by OpenCV
  py::capsule base(keep, [](void* p) { delete static_cast<cv::Mat*>(p); });
  py::array_t<std::uint8_t> a(
      {frame.rows, frame.cols, 3},
      {static_cast<py::ssize_t>(frame.step[0]), py::ssize_t{3}, py::ssize_t{1}}, keep->data, base);
  a.attr("setflags")(py::arg("write") = false);
  return std::move(a);
}

class PyEpisode {
 public:
  PyEpisode(Model model, std::uint64_t seed, py::object keeper, py::object kicker, bool render,
            bool keep_trace)
      : model_(std::move(model)) {
    sim::EpisodeOptions options;
    options.keep_trace = keep_trace;
    if (!keeper.is_none())
      options.keeper_policy =
          make_python_keeper(policy_instance(keeper), model_->scenario.keeper.y_m);
    if (!kicker.is_none()) options.policy = make_python_kicker(policy_instance(kicker), *model_);
    if (render) options.on_frame = [](const sim::FrameInfo&) {};  // asks for frames
    py::gil_scoped_release nogil;
    episode_ = std::make_unique<sim::Episode>(*model_, seed, nullptr, std::move(options));
  }

  py::dict step() {
    {
      py::gil_scoped_release nogil;
      episode_->step();
    }
    return observation();
  }

  // To the end in C++, without building observations (benchmarks, quick results).
  py::object run() {
    {
      py::gil_scoped_release nogil;
      while (!episode_->done()) episode_->step();
    }
    return result();
  }

  py::dict observation() const {
    const behavior::TraceEntry& t = episode_->last_trace();
    py::dict o;
    o["time_s"] = t.time_s;
    o["image"] = image_of(episode_->camera_frame());
    o["percepts"] = percepts_to_dict(episode_->delivered_percepts().percepts);
    o["truth"] = truth_to_dict(episode_->truth());
    o["state"] = t.state_path;
    o["letter"] = t.letter;
    return o;
  }

  bool done() const { return episode_->done(); }
  double time_s() const { return episode_->time_s(); }
  py::object result() const { return json_to_python(sim::result_to_json(episode_->result())); }
  py::object trace() const {
    py::list out;
    for (const behavior::TraceEntry& e : episode_->result().trace)
      out.append(json_to_python(sim::trace_to_json(e)));
    return std::move(out);
  }
  py::object image() const { return image_of(episode_->camera_frame()); }
  py::object keeper_image() const { return image_of(episode_->keeper_camera_frame()); }

 private:
  Model model_;
  std::unique_ptr<sim::Episode> episode_;
};

}  // namespace

void bind_episode(py::module_& m) {
  py::class_<sim::EpisodeModel, Model>(m, "Scenario",
                                       "A loaded scenario: everything its episodes share.")
      .def_property_readonly("name", [](const sim::EpisodeModel& e) { return e.scenario.name; })
      .def_property_readonly("file", [](const sim::EpisodeModel& e) { return e.scenario_file; })
      .def_property_readonly("camera_rate_hz",
                             [](const sim::EpisodeModel& e) { return e.scenario.camera.rate_hz; })
      .def_property_readonly("time_limit_s",
                             [](const sim::EpisodeModel& e) { return e.scenario.time_limit_s; })
      .def_property_readonly("keeper_policy",
                             [](const sim::EpisodeModel& e) { return e.scenario.keeper.policy; })
      .def_property_readonly(
          "percept_source", [](const sim::EpisodeModel& e) { return e.scenario.perception.source; })
      .def_property_readonly("image_shape",
                             [](const sim::EpisodeModel& e) {
                               return py::make_tuple(e.scenario.camera.height,
                                                     e.scenario.camera.width, 3);
                             })
      .def("__repr__", [](const sim::EpisodeModel& e) {
        return "<spotkick.Scenario '" + e.scenario.name + "' from " + e.scenario_file + ">";
      });
  m.def("_load_scenario", &load_model, py::arg("path"), py::arg("overrides_json") = "");

  py::class_<PyEpisode>(m, "Episode", "One episode, stepped one control tick at a time.")
      .def(py::init<Model, std::uint64_t, py::object, py::object, bool, bool>(),
           py::arg("scenario"), py::arg("seed"), py::kw_only(), py::arg("keeper") = py::none(),
           py::arg("kicker") = py::none(), py::arg("render") = false, py::arg("keep_trace") = false,
           py::keep_alive<1, 2>())
      .def("step", &PyEpisode::step,
           "Advances one control tick; returns the observation (time_s, image, percepts, "
           "truth, state, letter).")
      .def("run", &PyEpisode::run, "Steps to the end in C++; returns the result.")
      .def("observation", &PyEpisode::observation, "The last tick's observation again.")
      .def_property_readonly("done", &PyEpisode::done)
      .def_property_readonly("time_s", &PyEpisode::time_s)
      .def_property_readonly("result", &PyEpisode::result,
                             "The result so far (final once done), as run --json prints it.")
      .def_property_readonly("trace", &PyEpisode::trace,
                             "The kicker's trace lines (with keep_trace=True).")
      .def_property_readonly("image", &PyEpisode::image)
      .def_property_readonly("keeper_image", &PyEpisode::keeper_image);
}

}  // namespace spotkick::python
