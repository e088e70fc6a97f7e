# fgcontrol-cli with FGC_PLUGIN_PATH=FOLDER: each broken plugin is refused
# with its reason (on `plugins` and on stderr, naming the file), nothing of
# a refused plugin is registered, and the good plugins load.
# With -DEDITOR, the editor likewise, and it refuses a plugin of views
# that registers a view twice (which the CLI skips).
#   cmake -DCLI=... [-DEDITOR=... -DWORK=...] -DFOLDER=... -DBUILD_PLUGINS=... -DSETUPS=... -DVERSION=... -P CheckPluginRefusals.cmake
include(${CMAKE_CURRENT_LIST_DIR}/../support/ScriptChecks.cmake)
function(run_cli out err status)
  run_status(o e r ${CMAKE_COMMAND} -E env FGC_PLUGIN_PATH=${FOLDER} ${CLI} ${ARGN})
  set(${out} "${o}" PARENT_SCOPE)
  set(${err} "${e}" PARENT_SCOPE)
  set(${status} "${r}" PARENT_SCOPE)
endfunction()

run_cli(out err status plugins)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "plugins exited with ${status}: ${err}")
endif()
expect("${out}" "refused\t-\t${FOLDER}/notaplugin.so\tnot a plugin (no Qt plugin metadata)\n")
expect("${out}" "refused\t-\t${FOLDER}/randomlib.so\tnot a plugin (no Qt plugin metadata)\n")
expect("${out}" "refused\twrongversion\t${FOLDER}/wrongversion.so\tbuilt for FGControl framework '0.0.1', this is ${VERSION}\n")
expect("${out}" "refused\tthrowing\t${FOLDER}/throwing.so\tthrew while registering: its calibration table is missing\n")
expect("${out}" "refused\tduplicate\t${FOLDER}/duplicate.so\tregisters names that exist already: FactorGraph\n")
expect("${out}" "loaded\tgoodplugin\t${FOLDER}/goodplugin.so\tGoodPluginThing\n")
expect("${out}" "loaded\texamplemodule\t${BUILD_PLUGINS}/examplemodule.so\tFoo\n")
# Every refusal is also reported when the program starts, naming the file.
foreach(file notaplugin randomlib wrongversion throwing duplicate)
  expect("${err}" "fgcontrol-cli: plugin ${FOLDER}/${file}.so refused: ")
endforeach()
expect_not("${err}" "goodplugin.so")

run_cli(types err status list-types)
expect("${types}" "GoodPluginThing\tFWSerializable\tinstantiable\n")
expect("${types}" "Foo\tExtendedConnectorClass\tinstantiable\n")
# The framework's FactorGraph, not the duplicate's (which named FWSerializable as parent).
expect("${types}" "FactorGraph\tFWConnectorClass\tinstantiable\n")
# Nothing of a refused plugin half-registers.
foreach(class WrongVersionThing ThrowingThing HalfRegisteredThing)
  expect_not("${types}" "${class}\t")
endforeach()

run_cli(out err status info ${SETUPS}/uses-good.xml --no-data)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "info on a setup of the good plugin failed: ${err}")
endif()
expect("${out}" "GoodPluginThing\tthing\t1000001\n")

# A setup needing a class of a plugin that was refused names both.
run_cli(out err status info ${SETUPS}/needs-wrongversion.xml --no-data)
if(NOT status EQUAL 2)
  message(FATAL_ERROR "info on a setup needing a refused plugin's class exited with ${status}")
endif()
expect("${err}" "needs-wrongversion.xml:3:")
expect("${err}" "class WrongVersionThing is provided by plugin 'wrongversion', which is not loaded")
run_cli(out err status info ${SETUPS}/needs-unknown.xml --no-data)
if(NOT status EQUAL 2)
  message(FATAL_ERROR "info on a setup needing an unknown class exited with ${status}")
endif()
expect("${err}" "no loaded module provides class NoModuleHasThis")

if(EDITOR)
  run_cli(out err status plugins)
  expect("${out}" "skipped\tduplicateviews\t${FOLDER}/duplicateviews.so\tviews for the editor\n")
  # The editor opens a setup of the good plugin; it reports every refusal,
  # the views plugin's among them.
  file(REMOVE_RECURSE ${WORK})
  file(MAKE_DIRECTORY ${WORK})
  execute_process(COMMAND ${CMAKE_COMMAND} -E env FGC_PLUGIN_PATH=${FOLDER} ${EDITOR}
                          --screenshot ${WORK}/shot.png --no-data ${SETUPS}/uses-good.xml
                  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE status)
  if(NOT status EQUAL 0 OR NOT EXISTS ${WORK}/shot.png)
    message(FATAL_ERROR "the editor did not open a setup of the good plugin (status ${status}):\n${err}")
  endif()
  expect("${err}" "fgcontrol: plugin ${FOLDER}/duplicateviews.so refused: registers names that exist already: dialog of FactorGraph\n")
  foreach(file notaplugin randomlib wrongversion throwing duplicate)
    expect("${err}" "fgcontrol: plugin ${FOLDER}/${file}.so refused: ")
  endforeach()
endif()
