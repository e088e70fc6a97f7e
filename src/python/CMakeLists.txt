# fgcontrol, the Python module (pybind11 + numpy) over the headless layers.
# Built when pybind11 and numpy are found for the interpreter below.

# An uninstrumented python3 cannot load libraries built with
# AddressSanitizer (the sanitizer and fuzzer builds): the module is left out
# there, and tested in the optimised build.
if(FGC_SANITIZE OR FGC_BUILD_FUZZERS)
  message(STATUS "Python module fgcontrol: not built with the sanitizers (python3 itself is not instrumented)")
  return()
endif()

# Debian's interpreter has python3-numpy; a python3 earlier on PATH (pyenv,
# a virtualenv) often has not. -DPython3_EXECUTABLE=... chooses another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter the fgcontrol module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
if(Python3_FOUND AND Python3_NumPy_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
set(fgc_python_missing "")
if(NOT Python3_Interpreter_FOUND OR NOT Python3_Development.Module_FOUND)
  list(APPEND fgc_python_missing "the Python headers (python3-dev)")
endif()
if(NOT Python3_NumPy_FOUND)
  list(APPEND fgc_python_missing "numpy (python3-numpy)")
endif()
if(Python3_NumPy_FOUND AND NOT pybind11_FOUND)
  list(APPEND fgc_python_missing "pybind11 (pybind11-dev)")
endif()
if(fgc_python_missing)
  list(JOIN fgc_python_missing ", " fgc_python_missing)
  message(STATUS "Python module fgcontrol: not built; missing for ${Python3_EXECUTABLE}: ${fgc_python_missing} "
                 "(scripts/setup-deps.sh installs them for /usr/bin/python3)")
  return()
endif()
message(STATUS "Python module fgcontrol: built for ${Python3_EXECUTABLE} (${Python3_VERSION}, numpy ${Python3_NumPy_VERSION})")

# NO_EXTRAS: no link-time optimisation or stripping, so that ccache and
# the release flags work as for every other target.
pybind11_add_module(fgc_python MODULE NO_EXTRAS
  Module.cpp
  Handles.cpp
  Conversions.cpp
  SetupBindings.cpp
  GraphBindings.cpp
  TrainingBindings.cpp
)
set_target_properties(fgc_python PROPERTIES OUTPUT_NAME fgcontrol)
# Every model library is linked (and kept by --no-as-needed, top level) so
# that all classes register themselves when the module is imported, as
# fgcontrol-cli's plugins register them. fgc_serial, which the pendulum and arm libraries link
# privately, is linked here too: after `cmake --install` only the module's
# RPATH says where the project's libraries are. fgc_io: read_model and
# write_model.
target_link_libraries(fgc_python PRIVATE
  fgc_framework fgc_factorgraph fgc_datasources fgc_serial fgc_trainers fgc_builtin_modules
  fgc_examplemodule fgc_io fgc_error Qt5::Core)

# `cmake --install`: the module where Debian's python3 looks for both
# /usr/local and /usr (PREFIX/lib/python3.X/dist-packages), and the
# project's shared libraries it loads in PREFIX/lib, found through the
# module's RPATH.
set(FGC_PYTHON_INSTALL_DIR lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages CACHE STRING
    "Where cmake --install puts the fgcontrol module, relative to the prefix")
set(FGC_PYTHON_LIBRARY_DIR lib CACHE STRING
    "Where cmake --install puts the shared libraries the fgcontrol module needs, relative to the prefix")
file(RELATIVE_PATH fgc_python_to_libraries "/${FGC_PYTHON_INSTALL_DIR}" "/${FGC_PYTHON_LIBRARY_DIR}")
set_target_properties(fgc_python PROPERTIES INSTALL_RPATH "$ORIGIN/${fgc_python_to_libraries}")
install(TARGETS fgc_python LIBRARY DESTINATION ${FGC_PYTHON_INSTALL_DIR} COMPONENT python)
install(TARGETS fgc_framework fgc_factorgraph fgc_datasources fgc_serial fgc_trainers fgc_control
                fgc_pendulum fgc_pendulum_control fgc_katana fgc_katana_control
                fgc_worlds fgc_hnn_nodes fgc_hnn_trainers fgc_hnn_control fgc_examplemodule
        LIBRARY DESTINATION ${FGC_PYTHON_LIBRARY_DIR} COMPONENT python)
