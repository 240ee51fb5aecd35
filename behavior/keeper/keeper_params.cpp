#include "behavior/keeper/keeper_params.hpp"

#include "common/yaml_reader.hpp"

namespace spotkick::behavior {

namespace {

KeeperParams from_document(const YamlDocument& doc) {
  KeeperParams p;
  YamlMap top = doc.root_map();
  read_section(top, "tracker", [&](YamlMap& m) {
    BallTrackerParams& t = p.tracker;
    t.decel_mps2 = m.get_double("decel_mps2", t.decel_mps2, 0.0, 10.0);
    t.accel_noise_mps2 = m.get_double("accel_noise_mps2", t.accel_noise_mps2, 0.0, 100.0);
    t.meas_sd_m = m.get_double("meas_sd_m", t.meas_sd_m, 1e-4, 5.0);
    t.meas_sd_per_m = m.get_double("meas_sd_per_m", t.meas_sd_per_m, 0.0, 5.0);
    t.gate_sigma = m.get_double("gate_sigma", t.gate_sigma, 1.0, 100.0);
    t.max_speed_mps = m.get_double("max_speed_mps", t.max_speed_mps, 0.1, 50.0);
    t.initial_speed_sd_mps =
        m.get_double("initial_speed_sd_mps", t.initial_speed_sd_mps, 1e-3, 50.0);
  });
  read_section(top, "symbolizer", [&](YamlMap& m) {
    p.lost_s = m.get_double("lost_s", p.lost_s, 0.01, 60.0);
    p.moving_mps = m.get_double("moving_mps", p.moving_mps, 0.01, 20.0);
    p.on_target_margin_m = m.get_double("on_target_margin_m", p.on_target_margin_m, -1.0, 5.0);
    p.step_share = m.get_double("step_share", p.step_share, 0.0, 1.0);
    p.dive_margin_s = m.get_double("dive_margin_s", p.dive_margin_s, 0.0, 5.0);
    p.dive_sd_max_m = m.get_double("dive_sd_max_m", p.dive_sd_max_m, 0.0, 10.0);
  });
  read_section(top, "position", [&](YamlMap& m) {
    p.spot_distance_m = m.get_double("spot_distance_m", p.spot_distance_m, 0.1, 20.0);
  });
  top.finish();
  return p;
}

}  // namespace

KeeperParams load_keeper_params(const std::string& path) {
  return from_document(YamlDocument::load(path));
}

KeeperParams parse_keeper_params(const std::string& text, const std::string& file_name) {
  return from_document(YamlDocument::parse(text, file_name));
}

}  // namespace spotkick::behavior
