# vision: image -> percepts. Algorithms use OpenCV core/imgproc and Eigen only; the colour
# file loader uses common's strict YAML reader.
add_library(spotkick_vision
  calibrate.cpp
  camera_model.cpp
  color_cube.cpp
  color_cube_cache.cpp
  color_spec.cpp
  color_table.cpp
  hsi.cpp
  percepts.cpp
  pipeline.cpp
  seed_fill.cpp
)
add_library(spotkick::vision ALIAS spotkick_vision)
target_link_libraries(spotkick_vision
  PUBLIC spotkick::common Eigen3::Eigen opencv_core opencv_imgproc)
