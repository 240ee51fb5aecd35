# Benchmarks: each prints the baseline it is compared with in the same run.
add_executable(bench_vision bench_vision.cpp)
target_link_libraries(bench_vision PRIVATE spotkick::vision benchmark::benchmark opencv_imgcodecs
                      spotkick_source_paths)

add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE spotkick::sim benchmark::benchmark spotkick_source_paths)

add_executable(bench_episode bench_episode.cpp)
target_link_libraries(bench_episode PRIVATE spotkick::sim benchmark::benchmark spotkick_source_paths)
add_dependencies(bench_episode spotkick)  # its process workers are the program

# Not a timing benchmark: docs/perception.md's tables (detection and error by distance).
add_executable(perception_table perception_table.cpp)
target_link_libraries(perception_table PRIVATE spotkick::sim)

add_executable(bench_camera bench_camera.cpp)
target_link_libraries(bench_camera PRIVATE spotkick::camera benchmark::benchmark opencv_imgproc)
