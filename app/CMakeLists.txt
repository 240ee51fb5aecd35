# app: the `spotkick` command-line program (thin: parse, call, print).
add_executable(spotkick
  cli_values.cpp
  cmd_batch.cpp
  cmd_fsm.cpp
  cmd_gaitgen.cpp
  cmd_match.cpp
  cmd_render.cpp
  cmd_run.cpp
  cmd_stats.cpp
  cmd_tournament.cpp
  cmd_vision.cpp
  cmd_calibrate.cpp
  image_files.cpp
  overlay.cpp
  recorder.cpp
  video_file.cpp
  main.cpp
)
# OpenCV core and imgproc only: images go through libpng/libjpeg (common/image_io), videos
# through the module below, loaded with dlopen by `run --record` alone (start-up time).
target_link_libraries(spotkick PRIVATE spotkick::sim CLI11::CLI11 opencv_imgproc ${CMAKE_DL_LIBS})

add_library(spotkick_video MODULE video_module.cpp)
target_include_directories(spotkick_video PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(spotkick_video PRIVATE opencv_core opencv_videoio)
add_dependencies(spotkick spotkick_video)  # found next to the program at run time
