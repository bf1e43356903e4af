# python/: the Python extension module `huygens` (pybind11), built into build/python/ so that
# `PYTHONPATH=build/python /usr/bin/python3 -c "import huygens"` works (docs/python.md).
file(GLOB HUYGENS_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(huygens_python MODULE ${HUYGENS_PYTHON_SOURCES})
target_link_libraries(huygens_python PRIVATE huygens::cli huygens::plot huygens::scenario huygens::planner huygens::tracking
                                             huygens::model Python3::NumPy)
target_include_directories(huygens_python PRIVATE ${PROJECT_SOURCE_DIR}/cli)  # run/track_run.hpp
huygens_target_options(huygens_python)
set_target_properties(huygens_python PROPERTIES OUTPUT_NAME huygens LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# The pytest suite (python/tests), one CTest test: the module from build/python, the CLI to compare with.
if(HUYGENS_BUILD_TESTS)
  add_test(NAME python_pytest COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                                      ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_pytest PROPERTIES ENVIRONMENT
    "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg;HUYGENS_EXE=$<TARGET_FILE:huygens>;HUYGENS_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()
