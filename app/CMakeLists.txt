# app: the `spotkick` command-line program (thin: parse, call, print).
add_executable(spotkick
  cli_values.cpp
  cmd_batch.cpp
  cmd_fsm.cpp
  cmd_gaitgen.cpp
  cmd_render.cpp
  cmd_run.cpp
  cmd_stats.cpp
  cmd_vision.cpp
  image_files.cpp
  overlay.cpp
  recorder.cpp
  main.cpp
)
target_link_libraries(spotkick PRIVATE spotkick::sim CLI11::CLI11 opencv_imgcodecs opencv_imgproc opencv_videoio)
