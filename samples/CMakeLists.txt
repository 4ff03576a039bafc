# What every texgraph program shares: engine options (device, validation, caches), exit codes, error printing.
add_library(texgraph_program STATIC common/program.cpp common/technique_sample.cpp)
target_include_directories(texgraph_program PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(texgraph_program PUBLIC texgraph::engine CLI11::CLI11)

# One line per sample.
function(texgraph_sample name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE texgraph_program)
endfunction()

texgraph_sample(texgraph-demo demo/main.cpp demo/demo_tiles.cpp)
texgraph_sample(texgraph-texture texture_quad/main.cpp)
texgraph_sample(sample_texenv texenv/main.cpp)
texgraph_sample(sample_combine combine/main.cpp)
texgraph_sample(sample_wrap wrap/main.cpp)
texgraph_sample(sample_abcd abcd/main.cpp)
texgraph_sample(sample_texgen texgen/main.cpp)
texgraph_sample(sample_multitexture multitexture/main.cpp)
texgraph_sample(sample_quake3 quake3/main.cpp)
texgraph_sample(texgraph-bench-techniques bench_techniques/main.cpp)
target_link_libraries(texgraph-bench-techniques PRIVATE nlohmann_json::nlohmann_json)
