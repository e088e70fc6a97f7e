# An FGControl module built outside the FGControl tree: a node type with its
# own message rule (AgreementNode) and a data source (SineWaveSource), as a
# plugin that the unchanged fgcontrol and fgcontrol-cli load through
# FGC_PLUGIN_PATH. See docs/extending.md.
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/fgcontrol/is/installed
#   cmake --build build
#   FGC_PLUGIN_PATH=$PWD/build fgcontrol-cli list-types
cmake_minimum_required(VERSION 3.16)
project(FGControlPluginExample LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(FGControl REQUIRED)

fgcontrol_add_plugin(agreement_module NAME agreement-module
  CLASSES AgreementNode SineWaveSource
  SOURCES AgreementNode.h AgreementNode.cpp SineWaveSource.h SineWaveSource.cpp AgreementModulePlugin.cpp)
target_link_libraries(agreement_module PRIVATE FGControl::factorgraph FGControl::datasources)
# Installed beside FGControl's own plugins, it loads without FGC_PLUGIN_PATH.
install(TARGETS agreement_module LIBRARY DESTINATION "${FGControl_PLUGIN_DIR}")
