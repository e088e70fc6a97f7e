# The example module of §2.4.3 (class Foo); its views are in src/gui.
add_library(fgc_examplemodule SHARED Foo.cpp)
target_include_directories(fgc_examplemodule PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fgc_examplemodule PUBLIC fgc_factorgraph)
