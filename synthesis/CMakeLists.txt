# fba_synthesis -> fba_core only.
add_library(fba_synthesis INTERFACE)
target_link_libraries(fba_synthesis INTERFACE fba_core)
