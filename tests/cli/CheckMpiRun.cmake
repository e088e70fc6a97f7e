# `fgcontrol-cli run` under mpirun on a small version of examples/hnn-random.xml
# (4 worlds, 600 training steps).
#   cmake -DMPIRUN=... -DCLI=... -DEXAMPLES=dir -DWORK=dir -DMODE=merge|failure -P CheckMpiRun.cmake
# merge:   2 ranks give the metrics (but "seconds") and the worlds of one
#          plain run, and print its summary; the other rank prints nothing.
#          With --shard I/2 each launch gives shard I, and `merge` puts the
#          two together into the plain run.
# failure: a setup that does not exist on every rank, then on rank 1 only
#          (rank 0 trains meanwhile), ends every rank with status 2 and one
#          line from rank 0 on stderr, without results and without a hang;
#          so does a copy of the program that finds no MPI module. The
#          program itself maps no MPI library (only its module links MPI).
cmake_minimum_required(VERSION 3.19)  # string(JSON)

file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
file(READ ${EXAMPLES}/hnn-random.xml xml)
foreach(parameter "int;worlds;4" "int64;trainingSteps;600" "int64;evaluationInterval;200" "int64;phaseTwoStart;300")
  list(GET parameter 0 type)
  list(GET parameter 1 name)
  list(GET parameter 2 value)
  string(REGEX REPLACE "<${type} name=\"${name}\">[0-9]+</${type}>" "<${type} name=\"${name}\">${value}</${type}>" xml "${xml}")
  if(NOT xml MATCHES "<${type} name=\"${name}\">${value}</${type}>")
    message(FATAL_ERROR "hnn-random.xml has no ${type} parameter '${name}'")
  endif()
endforeach()
file(WRITE ${WORK}/small.xml "${xml}")
file(COPY_FILE ${EXAMPLES}/hnn-random.data ${WORK}/small.data)
set(mpirun ${MPIRUN} --oversubscribe)

# stderr without mpirun's own notices (boxes between lines of dashes).
function(program_lines text out)
  string(REGEX REPLACE "-----+\n([^-][^\n]*\n|\n)*-----+\n?" "" text "${text}")
  string(REGEX REPLACE "\n$" "" text "${text}")
  if(text STREQUAL "")
    set(${out} "" PARENT_SCOPE)
  else()
    string(REPLACE "\n" ";" text "${text}")
    set(${out} "${text}" PARENT_SCOPE)
  endif()
endfunction()

function(expect_failure expected)
  string(TIMESTAMP start "%s")
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err WORKING_DIRECTORY ${WORK})
  string(TIMESTAMP stop "%s")
  math(EXPR seconds "${stop} - ${start}")
  program_lines("${err}" lines)
  list(LENGTH lines count)
  if(NOT rc EQUAL 2 OR NOT count EQUAL 1 OR NOT out STREQUAL "" OR EXISTS ${WORK}/failed.json)
    message(FATAL_ERROR "expected status 2, one line on stderr and nothing else; got status ${rc}, "
                        "stdout:\n${out}\nstderr:\n${err}")
  endif()
  if(NOT lines MATCHES "^fgcontrol-cli run: ${expected}")
    message(FATAL_ERROR "the error line is not 'fgcontrol-cli run: ${expected}...':\n${lines}")
  endif()
  message(STATUS "status 2 after ${seconds} s: ${lines}")
endfunction()

if(MODE STREQUAL "failure")
  expect_failure("rank 0 of 2: .*missing.xml"
                 ${mpirun} -np 2 ${CLI} run missing.xml --results failed.json --quiet)
  # MPMD: rank 0 gets the real setup and trains while rank 1 has failed.
  expect_failure("rank 1 of 2: .*missing.xml"
                 ${mpirun} -np 1 ${CLI} run small.xml --results failed.json --quiet
                 : -np 1 ${CLI} run missing.xml --results failed.json --quiet)
  # A copy of the program beside which there is no MPI module (still in the
  # build tree, so its plugins load).
  get_filename_component(name ${CLI} NAME)
  file(COPY ${CLI} DESTINATION ${WORK}/alone)
  expect_failure("started by mpirun as 2 processes, but its MPI module is missing \\(looked for [^)]*/fgcontrol-mpi.so, ${WORK}/alone/fgcontrol-mpi.so\\)"
                 ${mpirun} -np 2 ${WORK}/alone/${name} run small.xml --results failed.json --quiet)
  find_program(LDD ldd)
  if(LDD)
    execute_process(COMMAND ${LDD} ${CLI} OUTPUT_VARIABLE needed RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0 OR needed MATCHES "libmpi|libopen-pal|libopen-rte")
      message(FATAL_ERROR "fgcontrol-cli maps MPI's libraries at every start (ldd status ${rc}):\n${needed}")
    endif()
  endif()
  return()
endif()

execute_process(COMMAND ${CLI} run small.xml --results plain.json --quiet --threads 2
                RESULT_VARIABLE rc OUTPUT_VARIABLE plain ERROR_VARIABLE err WORKING_DIRECTORY ${WORK})
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the plain run failed (${rc}):\n${plain}\n${err}")
endif()

string(TIMESTAMP start "%s")
execute_process(COMMAND ${mpirun} -np 2 ${CLI} run small.xml --results mpi.json --quiet --threads 1
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err WORKING_DIRECTORY ${WORK})
string(TIMESTAMP stop "%s")
math(EXPR seconds "${stop} - ${start}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "mpirun -np 2 fgcontrol-cli run failed (${rc}):\n${out}\n${err}")
endif()
message(STATUS "mpirun -np 2: ${seconds} s")
program_lines("${err}" lines)
if(NOT lines STREQUAL "")
  message(FATAL_ERROR "--quiet ranks wrote on stderr:\n${err}")
endif()
# Rank 0's summary, once: the plain run's.
if(NOT out STREQUAL plain)
  message(FATAL_ERROR "stdout differs from the plain run's:\n${out}\n-- plain:\n${plain}")
endif()

file(READ ${WORK}/plain.json plain)
file(READ ${WORK}/mpi.json mpi)
string(JSON count LENGTH "${mpi}" experiments)
if(NOT count EQUAL 1)
  message(FATAL_ERROR "mpi.json holds ${count} experiments, not 1")
endif()
foreach(key name type worlds)
  string(JSON a GET "${plain}" experiments 0 ${key})
  string(JSON b GET "${mpi}" experiments 0 ${key})
  if(NOT a STREQUAL b)
    message(FATAL_ERROR "\"${key}\" differs:\n${b}\n-- plain:\n${a}")
  endif()
endforeach()
string(JSON runs GET "${mpi}" experiments 0 metrics runs)
if(NOT runs EQUAL 4)
  message(FATAL_ERROR "the merged metrics count ${runs} runs, not 4")
endif()
string(JSON a REMOVE "${plain}" experiments 0 metrics seconds)
string(JSON b REMOVE "${mpi}" experiments 0 metrics seconds)
string(JSON a GET "${a}" experiments 0 metrics)
string(JSON b GET "${b}" experiments 0 metrics)
if(NOT a STREQUAL b)
  message(FATAL_ERROR "the metrics (but seconds) differ:\n${b}\n-- plain:\n${a}")
endif()
string(JSON shard ERROR_VARIABLE none GET "${mpi}" experiments 0 shard)
if(none STREQUAL "NOTFOUND")
  message(FATAL_ERROR "the merged run is marked shard ${shard}")
endif()

# Two launches with --shard I/2 (2 ranks each: shards I and I + 2 of 4).
foreach(i 0 1)
  execute_process(COMMAND ${mpirun} -np 2 ${CLI} run small.xml --results s${i}.json --shard ${i}/2 --quiet --threads 1
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err WORKING_DIRECTORY ${WORK})
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "mpirun -np 2 fgcontrol-cli run --shard ${i}/2 failed (${rc}):\n${out}\n${err}")
  endif()
  file(READ ${WORK}/s${i}.json part)
  string(JSON shard GET "${part}" experiments 0 shard)
  string(JSON count LENGTH "${part}" experiments 0 worlds)
  if(NOT shard STREQUAL "${i}/2" OR NOT count EQUAL 2)
    message(FATAL_ERROR "--shard ${i}/2 on 2 ranks gave shard '${shard}' with ${count} worlds")
  endif()
endforeach()
execute_process(COMMAND ${CLI} merge merged.json s1.json s0.json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err WORKING_DIRECTORY ${WORK})
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "merge failed (${rc}):\n${out}\n${err}")
endif()
file(READ ${WORK}/merged.json merged)
string(JSON a GET "${plain}" experiments 0 worlds)
string(JSON b GET "${merged}" experiments 0 worlds)
if(NOT a STREQUAL b)
  message(FATAL_ERROR "the merged shards' worlds differ from the plain run's:\n${b}\n-- plain:\n${a}")
endif()
