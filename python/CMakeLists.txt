# The Python module `spotkick`: a pybind11 extension (_spotkick) with the episode, policy and
# batch bindings, and the pure-Python package around it (PenaltyEnv, record arrays). Built
# into build/<preset>/python/spotkick/, so `PYTHONPATH=build/release/python python3` imports
# it; installed into the interpreter's dist-packages under the install prefix.

# Debian's interpreter: numpy and pytest are Debian packages for it (an interpreter earlier
# on PATH, pyenv's say, has neither). -DPython_EXECUTABLE=... picks another.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)

set(package_dir ${CMAKE_BINARY_DIR}/python/spotkick)
pybind11_add_module(spotkick_python MODULE
  src/module.cpp
  src/py_convert.cpp
  src/py_episode.cpp
  src/py_policies.cpp
  src/py_batch.cpp)
target_include_directories(spotkick_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(spotkick_python PRIVATE spotkick_all)
set_target_properties(spotkick_python PROPERTIES OUTPUT_NAME _spotkick
                                                 LIBRARY_OUTPUT_DIRECTORY ${package_dir})

# The pure-Python files next to the extension (copied at build time, so edits show up).
set(python_sources __init__.py env.py records.py)
foreach(file ${python_sources})
  add_custom_command(OUTPUT ${package_dir}/${file}
                     COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/spotkick/${file}
                             ${package_dir}/${file}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/spotkick/${file})
  list(APPEND python_outputs ${package_dir}/${file})
endforeach()
add_custom_target(spotkick_python_files ALL DEPENDS ${python_outputs})
add_dependencies(spotkick_python spotkick_python_files)

set(site_dir ${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages)
install(TARGETS spotkick_python LIBRARY DESTINATION ${site_dir}/spotkick)
foreach(file ${python_sources})
  install(FILES spotkick/${file} DESTINATION ${site_dir}/spotkick)
endforeach()

if(SPOTKICK_BUILD_TESTS)
  # pytest on tests/python with the built package first on the path; label `python`.
  add_test(NAME python COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                               ${PROJECT_SOURCE_DIR}/tests/python)
  set_tests_properties(python PROPERTIES LABELS python TIMEOUT 900
                       ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SPOTKICK_BIN=$<TARGET_FILE:spotkick>")
endif()
