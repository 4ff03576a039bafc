# What every texgraph program shares: engine options (device, validation, caches), exit codes, error printing.
add_library(texgraph_program STATIC common/program.cpp common/technique_sample.cpp)
target_include_directories(texgraph_program PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(texgraph_program PUBLIC texgraph::engine CLI11::CLI11)

# One line per sample.
function(texgraph_sample name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE texgraph_program)
endfunction()

texgraph_sample(texgraph-demo demo/main.cpp)
texgraph_sample(texgraph-texture texture_quad/main.cpp)
