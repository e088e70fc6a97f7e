# The example module of §2.4.3 (class Foo), as plugins the executables load
# (they do not link it): examplemodule.so registers Foo, and, for the
# editor, examplemodule-views.so its visualizer and dialog. Each plugin is a
# thin entry point over a library, so that the tests, fgc-make-examples and
# the fuzzers can link Foo (and its views) directly.
add_library(fgc_examplemodule SHARED Foo.cpp)
target_include_directories(fgc_examplemodule PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
target_link_libraries(fgc_examplemodule PUBLIC fgc_factorgraph)

fgcontrol_add_plugin(fgc_examplemodule_plugin NAME examplemodule CLASSES Foo SOURCES ExampleModulePlugin.cpp)
target_link_libraries(fgc_examplemodule_plugin PRIVATE fgc_examplemodule)
fgc_put_in_plugin_folder(fgc_examplemodule_plugin)

if(FGC_BUILD_GUI)
  add_library(fgc_examplemodule_views SHARED views/FooVisualizer.cpp views/FooDialog.cpp)
  target_include_directories(fgc_examplemodule_views PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
  target_link_libraries(fgc_examplemodule_views PUBLIC fgc_examplemodule fgc_gui)

  fgcontrol_add_plugin(fgc_examplemodule_views_plugin NAME examplemodule-views HOST editor
                       SOURCES views/ExampleModuleViewsPlugin.cpp)
  target_link_libraries(fgc_examplemodule_views_plugin PRIVATE fgc_examplemodule_views)
  fgc_put_in_plugin_folder(fgc_examplemodule_views_plugin)
endif()
