# The reflective serialization framework (Chapter 2.4). Qt Core + Xml only.
add_library(fgc_framework SHARED
  ExtendedConnectorClass.cpp
  FWAllocationBudget.cpp
  FWBinaryArchive.cpp
  FWIdIndex.cpp
  FWDeferredChanges.cpp
  FWParameterSnapshot.cpp
  FWParameterTree.cpp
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
target_include_directories(fgc_framework PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fgc_framework PUBLIC fgc_error Qt5::Core Qt5::Xml PRIVATE ZLIB::ZLIB fgc_storage)
