#include "sim/batch/provenance.hpp"

#include <map>

#include "common/error.hpp"
#include "common/sha256.hpp"
#include "common/version.hpp"
#include "sim/analysis/stats.hpp"
#include "sim/episode/episode.hpp"

namespace spotkick::sim {

Provenance provenance_of(const EpisodeModel& model, std::uint64_t batch_seed) {
  const Scenario& s = model.scenario;
  Provenance p;
  p.batch_seed = batch_seed;
  p.spotkick = spotkick_version();
  p.git = spotkick_git_describe();
  p.inputs = {{"scenario", sha256_file(model.scenario_file)},
              {"colors", sha256_file(s.colors_file)},
              {"behavior", sha256_file(s.behavior_file)},
              {"params", sha256_file(s.kicker.params_file)},
              {"profile", sha256_file(s.kicker.profile.file)},
              {"urdf", sha256_file(s.kicker.urdf)},
              {"motions", sha256_folder(s.kicker.motions_dir, ".yaml")}};
  return p;
}

nlohmann::ordered_json provenance_to_json(const Provenance& p) {
  nlohmann::ordered_json j;
  j["batch_seed"] = p.batch_seed;
  j["spotkick"] = p.spotkick;
  j["git"] = p.git;
  j["inputs"] = nlohmann::ordered_json::object();
  for (const auto& [role, sha] : p.inputs) j["inputs"][role] = sha;
  return j;
}

Provenance provenance_from_line(const nlohmann::ordered_json& line, const std::string& source,
                                int line_no) {
  if (!line.contains("provenance"))
    throw_input_error(source, line_no, "provenance",
                      "missing: written by a spotkick without provenance, so it cannot be "
                      "told apart from other experiments (rerun it into a new folder)");
  const nlohmann::ordered_json& j = line["provenance"];
  Provenance p;
  try {
    p.batch_seed = j.at("batch_seed").get<std::uint64_t>();
    p.spotkick = j.at("spotkick").get<std::string>();
    p.git = j.at("git").get<std::string>();
    for (const auto& [role, sha] : j.at("inputs").items())
      p.inputs.push_back({role, sha.get<std::string>()});
  } catch (const nlohmann::json::exception& e) {
    throw_input_error(source, line_no, "provenance", "bad value '" + j.dump() + "': " + e.what());
  }
  return p;
}

std::vector<std::string> provenance_differences(const Provenance& recorded, const Provenance& now,
                                                bool same_scenario) {
  std::vector<std::string> d;
  if (recorded.batch_seed != now.batch_seed)
    d.push_back("batch seed " + std::to_string(recorded.batch_seed) + ", now " +
                std::to_string(now.batch_seed));
  if (recorded.spotkick != now.spotkick || recorded.git != now.git)
    d.push_back("spotkick " + recorded.spotkick + " (" + recorded.git + "), now " + now.spotkick +
                " (" + now.git + ")");
  if (!same_scenario) return d;
  const auto short_sha = [](const std::string& s) { return s.substr(0, 8) + "..."; };
  for (const auto& [role, sha] : now.inputs) {
    std::string old = "none";
    for (const auto& [r, s] : recorded.inputs)
      if (r == role) old = s;
    if (old != sha)
      d.push_back("the " + role + " input (sha256 " + short_sha(old) + ", now " + short_sha(sha) +
                  ")");
  }
  for (const auto& [role, sha] : recorded.inputs) {
    bool found = false;
    for (const auto& [r, s] : now.inputs) found |= r == role;
    if (!found) d.push_back("the " + role + " input (sha256 " + short_sha(sha) + ", now none)");
  }
  return d;
}

void check_one_experiment(const std::vector<EpisodeRecord>& records) {
  const EpisodeRecord* first = nullptr;
  Provenance first_p;
  std::map<std::string, std::pair<const EpisodeRecord*, Provenance>> by_scenario;
  for (const EpisodeRecord& r : records) {
    const Provenance p = provenance_from_line(r.line, r.source, r.line_no);
    const auto [it, inserted] = by_scenario.try_emplace(r.scenario, &r, p);
    const bool same_scenario = !inserted;
    const EpisodeRecord* ref = same_scenario ? it->second.first : first;
    const Provenance& ref_p = same_scenario ? it->second.second : first_p;
    if (ref) {
      const std::vector<std::string> d = provenance_differences(ref_p, p, same_scenario);
      if (!d.empty())
        throw_input_error(r.source, r.line_no, "provenance",
                          "episode " + std::to_string(r.index) + " of '" + r.scenario +
                              "' is from another experiment than " + ref->source + ":" +
                              std::to_string(ref->line_no) + " (" + join(d) +
                              "); --allow-mixed merges them anyway");
    }
    if (!first) {
      first = &r;
      first_p = p;
    }
  }
}

std::string join(const std::vector<std::string>& parts, const std::string& sep) {
  std::string out;
  for (size_t i = 0; i < parts.size(); ++i) out += (i ? sep : "") + parts[i];
  return out;
}

}  // namespace spotkick::sim
