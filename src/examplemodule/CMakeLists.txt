# The example module of §2.4.3 (class Foo); its views are in src/gui.
add_library(fgc_examplemodule SHARED Foo.cpp)
target_link_libraries(fgc_examplemodule PUBLIC fgc_factorgraph)
