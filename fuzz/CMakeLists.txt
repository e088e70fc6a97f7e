# libFuzzer targets (-DFGC_BUILD_FUZZERS=ON, clang only): every fuzz/fuzz_*.cpp
# becomes an executable of the same name, linked with fgc_factorgraph and
# fgc_io (fgc_factorgraph brings fgc_framework and fgc_engine) and the model
# libraries that exist (fgc_examplemodule, fgc_datasources, fgc_trainers). The libraries
# the fuzzers exercise are instrumented for coverage (fuzzer-no-link) and
# built with AddressSanitizer and UndefinedBehaviorSanitizer.
# scripts/fuzz-smoke.sh configures a separate build dir and runs them all.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR
    "FGC_BUILD_FUZZERS=ON needs clang for the whole build (libFuzzer), but the C++ compiler is "
    "${CMAKE_CXX_COMPILER_ID} (${CMAKE_CXX_COMPILER}). Configure a fresh build directory with "
    "-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang, or use scripts/fuzz-smoke.sh.")
endif()

set(FGC_FUZZ_SANITIZERS -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
# The model libraries register their classes at load time: linking them lets
# the setup fuzzers load every type a setup may hold (e.g. Foo).
set(FGC_FUZZ_MODEL_LIBRARIES "")
foreach(lib fgc_examplemodule fgc_datasources fgc_trainers)
  if(TARGET ${lib})
    list(APPEND FGC_FUZZ_MODEL_LIBRARIES ${lib})
  endif()
endforeach()

foreach(lib fgc_engine fgc_io fgc_framework fgc_factorgraph ${FGC_FUZZ_MODEL_LIBRARIES})
  if(TARGET ${lib})
    target_compile_options(${lib} PRIVATE ${FGC_FUZZ_SANITIZERS})
    # Shared libraries need the sanitizer runtimes' symbols resolved by the
    # executable; static ones just carry the instrumentation.
    get_target_property(_type ${lib} TYPE)
    if(_type STREQUAL "SHARED_LIBRARY")
      target_link_options(${lib} PRIVATE -fsanitize=address,undefined)
    endif()
  endif()
endforeach()

file(GLOB FGC_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
set(FGC_FUZZ_TARGETS "")
foreach(source ${FGC_FUZZ_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE fgc_factorgraph fgc_io fgc_error ${FGC_FUZZ_MODEL_LIBRARIES})
  # For targets that load files of the source tree (e.g. examples/default.xml).
  target_compile_definitions(${name} PRIVATE FGC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  list(APPEND FGC_FUZZ_TARGETS ${name})
endforeach()
# The option parser lives in the CLI; its fuzzer compiles just that file.
if(TARGET fuzz_cli_options)
  target_sources(fuzz_cli_options PRIVATE ${PROJECT_SOURCE_DIR}/src/cli/CliOptions.cpp)
endif()
# `make fuzzers` builds every target above.
add_custom_target(fuzzers DEPENDS ${FGC_FUZZ_TARGETS})
message(STATUS "libFuzzer targets: ${FGC_FUZZ_TARGETS}")
