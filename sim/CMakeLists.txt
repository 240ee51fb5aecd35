# sim: Bullet world, EGL renderer, keeper, referee, scenarios, episode loop.
add_library(spotkick_sim
  asset_dir.cpp
  baseline_gate.cpp
  batch.cpp
  episode.cpp
  keeper_agent.cpp
  keeper_policy.cpp
  kicker_policy.cpp
  oracle_percepts.cpp
  penalty_layout.cpp
  percept_source.cpp
  provenance.cpp
  referee.cpp
  result_json.cpp
  render_egl.cpp
  render_gl.cpp
  scenario.cpp
  scene_draw.cpp
  shot_map.cpp
  stats.cpp
  world.cpp
)
add_library(spotkick::sim ALIAS spotkick_sim)
target_compile_definitions(spotkick_sim PRIVATE SPOTKICK_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets"
                           SPOTKICK_INSTALLED_ASSET_DIR="${CMAKE_INSTALL_PREFIX}/share/spotkick/assets")
target_link_libraries(spotkick_sim
  PUBLIC spotkick::behavior spotkick::vision spotkick::robot spotkick::common Eigen3::Eigen
         opencv_core nlohmann_json::nlohmann_json
         Threads::Threads opencv_imgproc opencv_imgcodecs
  PRIVATE PkgConfig::BULLET PkgConfig::EGL PkgConfig::GLES)
