cmake_minimum_required(VERSION 3.16)
project(FGControl VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Model libraries are shared so that every REGISTER_SERIALIZABLE in them runs
# at load time (a static archive would drop unreferenced registrations).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FGC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FGC_BUILD_GUI "Build the fgcontrol editor (needs QtWidgets, QtSvg)" ON)
option(FGC_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FGC_BUILD_BENCHMARKS "Build fgbench (Google Benchmark)" ON)
option(FGC_BUILD_FUZZERS "Build libFuzzer targets (needs clang)" OFF)
option(FGC_BUILD_PYTHON "Build the Python module fgcontrol (needs pybind11 and numpy)" ON)
option(FGC_WERROR "Treat warnings as errors" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

add_compile_options(-Wall -Wextra)
if(FGC_WERROR)
  add_compile_options(-Werror)
endif()
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  # The inference kernels are the hot path: let the compiler vectorise them.
  add_compile_options(-O3)
endif()
if(FGC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  # GCC 12 reports false "may be used uninitialized" inside libstdc++
  # (std::regex, std::function) when the sanitizers instrument it.
  add_compile_options(-Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()

# Executables must keep every model library they link, even when no symbol
# is referenced: their classes register themselves at load time.
add_link_options(-Wl,--no-as-needed)

# Start-up of fgcontrol-cli is mostly the dynamic loader's work (docs/performance.md):
# optimised hash tables (-O1, GNU hash), relative relocations packed
# (DT_RELR, where binutils and glibc know it), and in our shared libraries
# and modules calls to their own functions bound at link time instead of
# looked up by name at load (-Bsymbolic-functions; data and vtables still
# interpose).
if(NOT FGC_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_link_options(-Wl,-O1 -Wl,--hash-style=gnu)
  include(CheckLinkerFlag OPTIONAL RESULT_VARIABLE FGC_HAVE_CHECK_LINKER_FLAG)
  if(FGC_HAVE_CHECK_LINKER_FLAG)
    check_linker_flag(CXX "-Wl,-z,pack-relative-relocs" FGC_LINKER_PACKS_RELOCS)
    if(FGC_LINKER_PACKS_RELOCS)
      add_link_options(-Wl,-z,pack-relative-relocs)
    endif()
  endif()
  string(APPEND CMAKE_SHARED_LINKER_FLAGS " -Wl,-Bsymbolic-functions")
  string(APPEND CMAKE_MODULE_LINKER_FLAGS " -Wl,-Bsymbolic-functions")
endif()

set(CMAKE_AUTOMOC ON)
find_package(Qt5 5.15 REQUIRED COMPONENTS Core Xml Concurrent Test)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)
if(NOT FGC_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # Executables name the C and C++ runtimes and QtCore first: the loader
  # searches the objects in that order for every symbol, and most symbols
  # any library needs are theirs (none of ours replaces one of theirs).
  get_target_property(FGC_QT_CORE_FILE Qt5::Core LOCATION)
  string(APPEND CMAKE_EXE_LINKER_FLAGS
         " -Wl,--push-state,--no-as-needed -l:libc.so.6 -l:libm.so.6 -lstdc++ ${FGC_QT_CORE_FILE} -Wl,--pop-state")
endif()
# Optional: `mpirun -np N fgcontrol-cli run ...` spreads the HNN worlds over
# the ranks (src/cli/MpiModule.cpp, a module the CLI loads under mpirun).
# Only MPI's C API is used.
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI QUIET COMPONENTS CXX)
if(MPI_FOUND)
  message(STATUS "MPI ${MPI_CXX_VERSION}: fgcontrol-cli runs under mpirun")
else()
  message(STATUS "MPI not found: fgcontrol-cli runs in one process (--shard I/N and merge still work)")
endif()

# Plugins (docs/architecture.md, "Plugins"): the build tree's programs load
# build/plugins; installed ones <libdir>/fgcontrol/plugins, found from their
# own folder. FWPluginHost.cpp gets both.
include(GNUInstallDirs)
set(FGC_BUILD_PLUGIN_DIR "${CMAKE_BINARY_DIR}/plugins")
set(FGC_PLUGIN_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/fgcontrol/plugins")
file(RELATIVE_PATH FGC_PLUGIN_DIR_FROM_BINDIR "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}"
     "${CMAKE_INSTALL_PREFIX}/${FGC_PLUGIN_INSTALL_DIR}")
# fgcontrol-cli's MPI module (src/cli), outside the plugin folder: it is no plugin.
set(FGC_MPI_MODULE_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/fgcontrol")
file(RELATIVE_PATH FGC_MPI_MODULE_FROM_BINDIR "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}"
     "${CMAKE_INSTALL_PREFIX}/${FGC_MPI_MODULE_INSTALL_DIR}/fgcontrol-mpi.so")
set(FGCONTROL_FRAMEWORK_VERSION "${PROJECT_VERSION}")
include(cmake/FGControlPlugin.cmake)
# The in-tree plugins: built into the build tree's plugin folder and
# installed by cmake/FGControlInstall.cmake.
function(fgc_put_in_plugin_folder target)
  set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${FGC_BUILD_PLUGIN_DIR}")
  set_property(GLOBAL APPEND PROPERTY FGC_TREE_PLUGINS ${target})
endfunction()

add_subdirectory(src)
add_subdirectory(tools)
# Install rules, the CMake package and the Debian package.
include(cmake/FGControlInstall.cmake)

if(FGC_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(FGC_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: fgbench is not built")
  endif()
endif()

if(FGC_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
