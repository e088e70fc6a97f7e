# The reflective serialization framework (Chapter 2.4). Qt Core + Xml only.
add_library(fgc_framework SHARED
  ExtendedConnectorClass.cpp
  FWAllocationBudget.cpp
  FWBinaryArchive.cpp
  FWIdIndex.cpp
  FWDeferredChanges.cpp
  FWParameterSnapshot.cpp
  FWParameterTree.cpp
  FWPluginHost.cpp
  FWPropertiesModel.cpp
  FWQDomLoadingArchive.cpp
  FWQDomSavingArchive.cpp
  FWRoot.cpp
  FWSerializable.cpp
  FWSerializableFactory.cpp
  FWSerializableReference.cpp
  FWSetupFile.cpp
)
target_compile_definitions(fgc_framework PRIVATE FGC_VERSION_STRING="${PROJECT_VERSION}")
# Where FWPluginHost looks by default: next to the installed programs, or in
# the build tree when run from there (the top CMakeLists.txt sets the folders).
set_source_files_properties(FWPluginHost.cpp PROPERTIES COMPILE_DEFINITIONS
  "FGC_PLUGIN_DIR_FROM_BINDIR=\"${FGC_PLUGIN_DIR_FROM_BINDIR}\";FGC_BUILD_TREE_DIR=\"${CMAKE_BINARY_DIR}\";FGC_BUILD_TREE_PLUGIN_DIR=\"${FGC_BUILD_PLUGIN_DIR}\"")
target_include_directories(fgc_framework PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>)
target_link_libraries(fgc_framework PUBLIC fgc_error Qt5::Core Qt5::Xml PRIVATE ZLIB::ZLIB fgc_storage)
