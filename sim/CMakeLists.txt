# sim: Bullet world, EGL renderer, keeper, referee, scenarios, episode loop.
add_library(spotkick_sim
  render_egl.cpp
  render_gl.cpp
)
add_library(spotkick::sim ALIAS spotkick_sim)
target_link_libraries(spotkick_sim
  PUBLIC spotkick::vision spotkick::common Eigen3::Eigen opencv_core
  PRIVATE PkgConfig::EGL PkgConfig::GLES)
