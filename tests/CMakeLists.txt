add_subdirectory(framework)
add_subdirectory(factorgraph/engine)
add_subdirectory(factorgraph/io)
add_subdirectory(factorgraph/objects)
