# fgcontrol-cli with FGC_PLUGIN_PATH=FOLDER: each broken plugin is refused
# with its reason (on `plugins` and on stderr, naming the file), nothing of
# a refused plugin is registered, and the good plugins load. The CLI loads
# a plugin when it is needed: `plugins`, `list-types` and a setup's class
# that no plugin declares load all of them and report every refusal; a
# setup of one plugin's classes loads that plugin alone and reports only
# its refusal; `--help` loads none.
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
# `plugins` loads every plugin, and each refusal is one line on stderr too,
# naming the file and the reason.
set(refusal_lines
  "fgcontrol-cli: plugin ${FOLDER}/notaplugin.so refused: not a plugin (no Qt plugin metadata)\n"
  "fgcontrol-cli: plugin ${FOLDER}/randomlib.so refused: not a plugin (no Qt plugin metadata)\n"
  "fgcontrol-cli: plugin ${FOLDER}/wrongversion.so refused: built for FGControl framework '0.0.1', this is ${VERSION}\n"
  "fgcontrol-cli: plugin ${FOLDER}/throwing.so refused: threw while registering: its calibration table is missing\n"
  "fgcontrol-cli: plugin ${FOLDER}/duplicate.so refused: registers names that exist already: FactorGraph\n")
function(expect_every_refusal err)
  foreach(line IN LISTS refusal_lines)
    expect("${err}" "${line}")
  endforeach()
  string(REGEX MATCHALL "refused: " reported "${err}")
  list(LENGTH reported count)
  if(NOT count EQUAL 5)
    message(FATAL_ERROR "expected each of the 5 refusals once on stderr, got ${count}:\n${err}")
  endif()
endfunction()
expect_every_refusal("${err}")
expect_not("${err}" "goodplugin.so")

# A command that needs no plugin loads none, and so reports none.
run_cli(out err status --help)
if(NOT status EQUAL 0 OR NOT err STREQUAL "")
  message(FATAL_ERROR "--help exited with ${status} and wrote on stderr:\n${err}")
endif()

run_cli(types err status list-types)
expect_every_refusal("${err}")
expect("${types}" "GoodPluginThing\tFWSerializable\tinstantiable\n")
expect("${types}" "Foo\tExtendedConnectorClass\tinstantiable\n")
# The framework's FactorGraph, not the duplicate's (which named FWSerializable as parent).
expect("${types}" "FactorGraph\tFWConnectorClass\tinstantiable\n")
# Nothing of a refused plugin half-registers.
foreach(class WrongVersionThing ThrowingThing HalfRegisteredThing)
  expect_not("${types}" "${class}\t")
endforeach()

# A setup of the good plugin's class loads that plugin alone: the broken
# ones are not needed, so nothing is reported.
run_cli(out err status info ${SETUPS}/uses-good.xml --no-data)
if(NOT status EQUAL 0 OR NOT err STREQUAL "")
  message(FATAL_ERROR "info on a setup of the good plugin exited with ${status}, stderr:\n${err}")
endif()
expect("${out}" "GoodPluginThing\tthing\t1000001\n")

# A setup needing a class of a broken plugin: that plugin's refusal, one
# line naming the file and the reason (from its metadata, or from loading
# it), then the setup's error naming the class and the plugin; no other
# refusal.
foreach(case "wrongversion;WrongVersionThing;built for FGControl framework '0.0.1', this is ${VERSION}"
             "throwing;ThrowingThing;threw while registering: its calibration table is missing")
  list(GET case 0 plugin)
  list(GET case 1 class)
  list(GET case 2 reason)
  run_cli(out err status info ${SETUPS}/needs-${plugin}.xml --no-data)
  if(NOT status EQUAL 2)
    message(FATAL_ERROR "info on a setup needing the class of ${plugin} exited with ${status}")
  endif()
  expect("${err}" "fgcontrol-cli: plugin ${FOLDER}/${plugin}.so refused: ${reason}\n")
  expect("${err}" "needs-${plugin}.xml:3:")
  expect("${err}" "class ${class} is provided by plugin '${plugin}', which is not loaded")
  string(REGEX MATCHALL "refused: " reported "${err}")
  list(LENGTH reported count)
  if(NOT count EQUAL 1)
    message(FATAL_ERROR "expected the refusal of ${plugin} alone on stderr:\n${err}")
  endif()
endforeach()

# A class no plugin declares: every plugin is tried (one may register more
# than it declares), so every refusal is reported before the error.
run_cli(out err status info ${SETUPS}/needs-unknown.xml --no-data)
if(NOT status EQUAL 2)
  message(FATAL_ERROR "info on a setup needing an unknown class exited with ${status}")
endif()
expect("${err}" "no loaded module provides class NoModuleHasThis")
expect_every_refusal("${err}")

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
