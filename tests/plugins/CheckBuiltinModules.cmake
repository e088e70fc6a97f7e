# The built-in modules reach the programs only as plugins: fgcontrol-cli
# loads pendulum, katana and hnn from its plugin folder (and skips their
# views); a copy of the program that finds no plugin folder knows none of
# their classes and refuses their setups naming the class; given the folder
# through FGC_PLUGIN_PATH, the same copy runs them, experiments included.
# Each plugin's metadata declares every class it registers, so that a setup
# loads the plugins of its classes alone (a setup of the pendulum maps
# neither the Katana nor the HNN plugin).
#   cmake -DCLI=... -DBUILD_PLUGINS=... -DMETADATA=... -DEXAMPLES=... -DWORK=... -P CheckBuiltinModules.cmake
# METADATA: the folder of src/plugins in the build tree (the written NAME.json).
# WORK must be outside the build tree (a program inside it uses the build
# tree's plugin folder).
cmake_minimum_required(VERSION 3.19)  # string(JSON), IN_LIST
include(${CMAKE_CURRENT_LIST_DIR}/../support/ScriptChecks.cmake)
function(expect_status status wanted err)
  if(NOT status EQUAL wanted)
    message(FATAL_ERROR "exited with ${status}, expected ${wanted}: ${err}")
  endif()
endfunction()

run_status(out err status ${CLI} plugins)
expect_status("${status}" 0 "${err}")
expect("${out}" "loaded\tpendulum\t${BUILD_PLUGINS}/pendulum.so\t")
expect("${out}" "loaded\tkatana\t${BUILD_PLUGINS}/katana.so\t")
expect("${out}" "loaded\thnn\t${BUILD_PLUGINS}/hnn.so\t")
foreach(views pendulum-views katana-views hnn-views)
  expect("${out}" "skipped\t${views}\t${BUILD_PLUGINS}/${views}.so\tviews for the editor\n")
endforeach()
foreach(plugin pendulum katana hnn)
  file(READ ${METADATA}/fgc_${plugin}_plugin_metadata/${plugin}.json json)
  string(JSON count LENGTH "${json}" classes)
  math(EXPR last "${count} - 1")
  set(declared "")
  foreach(i RANGE ${last})
    string(JSON class GET "${json}" classes ${i})
    list(APPEND declared ${class})
  endforeach()
  string(REGEX MATCH "loaded\t${plugin}\t[^\t]*\t([^\n]*)" line "${out}")
  string(REPLACE "," ";" registered "${CMAKE_MATCH_1}")
  foreach(class IN LISTS registered)
    if(NOT class IN_LIST declared)
      message(FATAL_ERROR "plugin ${plugin} registers ${class}, which its metadata does not declare")
    endif()
  endforeach()
endforeach()

# A setup loads the plugins of its classes, no other.
run_status(out err status ${CMAKE_COMMAND} -E env LD_DEBUG=files ${CLI} info ${EXAMPLES}/pendulum-a.xml --no-data)
expect_status("${status}" 0 "${err}")
expect("${err}" "${BUILD_PLUGINS}/pendulum.so")
foreach(other katana hnn examplemodule)
  expect_not("${err}" "${BUILD_PLUGINS}/${other}.so")
endforeach()

# A copy outside the build tree has no default plugin folder.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
file(COPY ${CLI} DESTINATION ${WORK})
get_filename_component(name ${CLI} NAME)
set(COPY ${WORK}/${name})
set(ALONE ${CMAKE_COMMAND} -E env --unset=FGC_PLUGIN_PATH ${COPY})
set(WITH_PLUGINS ${CMAKE_COMMAND} -E env FGC_PLUGIN_PATH=${BUILD_PLUGINS} ${COPY})

run_status(out err status ${ALONE} list-types)
expect_status("${status}" 0 "${err}")
foreach(class SimulatedPendulum PendulumExperiment SimulatedKatana KatanaExperiment MazeWorld HnnExperiment)
  string(FIND "${out}" "${class}\t" at)
  if(NOT at EQUAL -1)
    message(FATAL_ERROR "${class} is known to a program without plugins:\n${out}")
  endif()
endforeach()
foreach(setup pendulum-a:SimulatedPendulum katana-ik:SimulatedKatana hnn-maze:MazeWorld)
  string(REPLACE ":" ";" setup "${setup}")
  list(GET setup 0 file)
  list(GET setup 1 class)
  run_status(out err status ${ALONE} info ${EXAMPLES}/${file}.xml --no-data)
  expect_status("${status}" 2 "${err}")
  expect("${err}" "no loaded module provides class ${class}")
endforeach()

# With the plugins: the same copy explores and runs.
run_status(out err status ${WITH_PLUGINS} list-types)
expect("${out}" "PendulumExperiment\t")
expect("${out}" "HnnExperiment\t")
expect("${out}" "KatanaExperiment\t")
run_status(out err status ${WITH_PLUGINS} explore ${EXAMPLES}/pendulum-a.xml --no-data --points 40 --save ${WORK}/explored.xml)
expect_status("${status}" 0 "${err}")
expect("${out}" "points\t40\n")
run_status(out err status ${WITH_PLUGINS} run ${EXAMPLES}/hnn-maze.xml --worlds 1 --quiet --results ${WORK}/hnn.json)
expect_status("${status}" 0 "${err}")
expect("${out}" "\tfinal_penalty\t")
file(REMOVE_RECURSE ${WORK})
