#include "sim/episode/percept_source.hpp"

#include "common/rng.hpp"
#include "sim/episode/episode.hpp"
#include "sim/episode/named_registry.hpp"

namespace spotkick::sim {

namespace {

// The paper's vision core on the rendered frame.
class VisionSource : public PerceptSource {
 public:
  explicit VisionSource(const vision::Pipeline& pipeline) : pipeline_(pipeline) {}
  bool needs_image() const override { return true; }
  vision::VisionResult perceive(const PerceptInput& in) override {
    return pipeline_.process(*in.image, in.camera_in_robot, in.time_s);
  }

 private:
  const vision::Pipeline& pipeline_;
};

// Ground truth with noise and misses (sim/episode/oracle_percepts.hpp).
class OracleSource : public PerceptSource {
 public:
  OracleSource(const Scenario& s, std::uint64_t seed)
      : scenario_(s), rng_(Rng::split(seed, "oracle")) {
    params_.noise_rel = s.perception.oracle_noise_rel;
    params_.miss_rate = s.perception.oracle_miss_rate;
  }
  bool needs_image() const override { return false; }
  vision::VisionResult perceive(const PerceptInput& in) override {
    vision::VisionResult out;
    out.percepts = oracle_percepts(scenario_, in.truth, in.camera_in_world, in.world_from_robot,
                                   params_, rng_, in.time_s);
    return out;
  }

 private:
  const Scenario& scenario_;
  OracleParams params_;
  Rng rng_;
};

NamedRegistry<PerceptSourceFactory>& registry() {
  static NamedRegistry<PerceptSourceFactory> r(
      {{"vision", [](const EpisodeModel& m,
                     std::uint64_t) { return std::make_unique<VisionSource>(m.pipeline); }},
       {"oracle", [](const EpisodeModel& m, std::uint64_t seed) {
          return std::make_unique<OracleSource>(m.scenario, seed);
        }}});
  return r;
}

}  // namespace

void register_percept_source(const std::string& name, PerceptSourceFactory factory) {
  registry().add(name, std::move(factory));
}

PerceptSourceFactory find_percept_source(const std::string& name) { return registry().find(name); }

std::vector<std::string> percept_source_names() { return registry().names(); }

}  // namespace spotkick::sim
