# The built-in modules as plugins: the editor and fgcontrol-cli do not link
# the pendulum, the Katana arm or the HNN, they load them from the plugin
# folder at start-up (docs/architecture.md, "Modules and plugins"). Each
# plugin is an entry point written by fgcontrol_add_plugin over the module's
# libraries, which register the classes (and the experiment runner, the
# views, the canvas items) while they load. The classes listed are every
# class the plugin registers: fgcontrol-cli loads the plugin when a setup
# names one of them (plugins.builtin_modules checks the lists), and the
# refusal of a setup names the plugin when it is missing.

# fgc_builtin_plugin(TARGET NAME LIBRARY [HOST editor] [CLASSES ...])
function(fgc_builtin_plugin target name library)
  cmake_parse_arguments(PARSE_ARGV 3 ARG "" "HOST" "CLASSES")
  if(NOT ARG_HOST)
    set(ARG_HOST any)
  endif()
  fgcontrol_add_plugin(${target} NAME ${name} HOST ${ARG_HOST} CLASSES ${ARG_CLASSES})
  target_link_libraries(${target} PRIVATE ${library})
  fgc_put_in_plugin_folder(${target})
endfunction()

fgc_builtin_plugin(fgc_pendulum_plugin pendulum fgc_pendulum_control CLASSES
  PendulumBaseModel SimulatedPendulum SerialPendulum EnergyCodingSimulatedPendulumModel
  PendulumController PidController PendulumEvaluation PendulumExperiment)
fgc_builtin_plugin(fgc_katana_plugin katana fgc_katana_control CLASSES
  KatanaBaseModel SimulatedKatana SerialKatana KatanaController KatanaEvaluation KatanaExperiment)
fgc_builtin_plugin(fgc_hnn_plugin hnn fgc_hnn_control CLASSES
  NavigationWorld GraphWorld MazeWorld HnnVariableNode HnnFactorNode
  HnnPositionNode HnnDestinationNode HnnSubgoalNode HnnInstructionNode HnnActionNode
  HnnPositionMapNode HnnDestinationMapNode HnnInstructorNode HnnSumNode HnnActionInstructorNode
  HnnNodeTrainer HnnMapTrainer HnnInstructorTrainer HnnTrainer HnnExperiment)

if(FGC_BUILD_GUI)
  fgc_builtin_plugin(fgc_pendulum_views_plugin pendulum-views fgc_pendulum_views HOST editor)
  fgc_builtin_plugin(fgc_katana_views_plugin katana-views fgc_katana_views HOST editor)
  fgc_builtin_plugin(fgc_hnn_views_plugin hnn-views fgc_hnn_views HOST editor)
endif()
