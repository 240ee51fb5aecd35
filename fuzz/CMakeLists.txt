# libFuzzer targets (issue 8): one per loader and one for the vision core. Built only with
# clang and -DSPOTKICK_FUZZ=ON; scripts/fuzz.sh TARGET SECONDS builds and runs them (seed
# corpora in fuzz/corpus/<target>/, crashes and new inputs under build/fuzz/).
# A target passes when the only exception a loader throws is spotkick::InputError.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "SPOTKICK_FUZZ needs clang (libFuzzer); the fuzz targets are skipped")
  return()
endif()

function(spotkick_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_compile_features(${name} PRIVATE cxx_std_17)
  target_include_directories(${name} PRIVATE ${spotkick_SOURCE_DIR})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined
                         -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined
                      -fno-sanitize-recover=all)
  target_link_libraries(${name} PRIVATE ${ARGN} spotkick_source_paths)
endfunction()

spotkick_fuzzer(fuzz_scenario spotkick::sim)
spotkick_fuzzer(fuzz_color_spec spotkick::vision)
spotkick_fuzzer(fuzz_motion spotkick::robot)
spotkick_fuzzer(fuzz_automaton spotkick::behavior)
spotkick_fuzzer(fuzz_urdf spotkick::robot)
spotkick_fuzzer(fuzz_vision spotkick::vision)
