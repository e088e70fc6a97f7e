# fgcontrol_add_plugin(TARGET NAME name [SOURCES src...] [CLASSES cls...] [HOST any|editor])
#
# Builds an FGControl module plugin: a MODULE library NAME.so holding the
# sources, one of which declares the plugin class with
#   Q_PLUGIN_METADATA(IID FWModulePlugin_iid FILE "NAME.json")
# Without SOURCES the function writes that entry point itself (a plugin whose
# registerModule() does nothing): for a module whose libraries, linked to the
# plugin, register everything while they load.
# The function writes NAME.json (name, the framework version it is built
# against, the host and the classes it provides) where moc finds it, and
# links FGControl::framework. Link what else the plugin uses (e.g.
# FGControl::factorgraph, FGControl::datasources, FGControl::gui) with
# target_link_libraries. Used in the FGControl tree and, through
# find_package(FGControl), by out-of-tree modules (docs/extending.md).
function(fgcontrol_add_plugin target)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "NAME;HOST" "SOURCES;CLASSES")
  if(NOT ARG_NAME)
    message(FATAL_ERROR "fgcontrol_add_plugin(${target}): NAME is required")
  endif()
  if(NOT ARG_HOST)
    set(ARG_HOST any)
  endif()
  if(NOT ARG_HOST STREQUAL "any" AND NOT ARG_HOST STREQUAL "editor")
    message(FATAL_ERROR "fgcontrol_add_plugin(${target}): HOST is 'any' or 'editor', not '${ARG_HOST}'")
  endif()
  set(classes "")
  foreach(class IN LISTS ARG_CLASSES)
    if(classes)
      string(APPEND classes ", ")
    endif()
    string(APPEND classes "\"${class}\"")
  endforeach()
  set(metadata_dir "${CMAKE_CURRENT_BINARY_DIR}/${target}_metadata")
  file(WRITE "${metadata_dir}/${ARG_NAME}.json.in"
    "{\n  \"name\": \"${ARG_NAME}\",\n  \"framework\": \"${FGCONTROL_FRAMEWORK_VERSION}\",\n"
    "  \"host\": \"${ARG_HOST}\",\n  \"classes\": [${classes}]\n}\n")
  # Rewritten only when it changes, so that moc does not rerun every configure.
  configure_file("${metadata_dir}/${ARG_NAME}.json.in" "${metadata_dir}/${ARG_NAME}.json" COPYONLY)

  if(NOT ARG_SOURCES)
    string(MAKE_C_IDENTIFIER "${target}" entry_class)
    set(entry "${metadata_dir}/${target}_entry.cpp")
    file(WRITE "${entry}.in"
      "// Written by fgcontrol_add_plugin: the entry point of plugin ${ARG_NAME}, whose\n"
      "// libraries register its classes and views while they load.\n"
      "#include \"framework/FWModulePlugin.h\"\n\n#include <QObject>\n\n"
      "class ${entry_class} : public QObject, public FWModulePlugin {\n"
      "    Q_OBJECT\n    Q_PLUGIN_METADATA(IID FWModulePlugin_iid FILE \"${ARG_NAME}.json\")\n"
      "    Q_INTERFACES(FWModulePlugin)\n\npublic:\n    void registerModule() override {}\n};\n\n"
      "#include \"${target}_entry.moc\"\n")
    configure_file("${entry}.in" "${entry}" COPYONLY)
    set(ARG_SOURCES "${entry}")
  endif()
  add_library(${target} MODULE ${ARG_SOURCES})
  set_target_properties(${target} PROPERTIES PREFIX "" OUTPUT_NAME "${ARG_NAME}" AUTOMOC ON)
  target_include_directories(${target} PRIVATE "${metadata_dir}")
  target_link_libraries(${target} PRIVATE FGControl::framework Qt5::Core)
endfunction()
