# What every texgraph program shares: engine options (device, validation, caches), exit codes, error printing.
add_library(texgraph_program STATIC common/program.cpp common/technique_sample.cpp common/alpha_forest.cpp
            common/baked_room.cpp common/progress_bar.cpp)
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
texgraph_sample(sample_gloss gloss/main.cpp)
texgraph_sample(sample_lightmap lightmap/main.cpp)
texgraph_sample(sample_alphatest alphatest/main.cpp)
texgraph_sample(sample_bump bump/main.cpp)
texgraph_sample(sample_displacement displacement/main.cpp)
texgraph_sample(sample_envmap envmap/main.cpp)
texgraph_sample(texbake texbake/main.cpp)
texgraph_sample(texview texview/main.cpp texview/options.cpp texview/view_window.cpp)
target_link_libraries(texview PRIVATE glfw)

# What the benchmark programs share: timing, error statistics and the ledger's shape.
add_library(texgraph_bench STATIC common/bench_support.cpp)
target_link_libraries(texgraph_bench PUBLIC texgraph_program nlohmann_json::nlohmann_json)
function(texgraph_benchmark name)
  texgraph_sample(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE texgraph_bench)
endfunction()

texgraph_benchmark(texgraph-bench-techniques bench_techniques/main.cpp)
texgraph_benchmark(texgraph-bench-lightmap bench_lightmap/main.cpp)
texgraph_benchmark(texgraph-bench-alpha bench_alpha/main.cpp)
texgraph_benchmark(texgraph-bench-bump bench_bump/main.cpp)
texgraph_benchmark(texgraph-bench-displacement bench_displacement/main.cpp)
texgraph_benchmark(texgraph-bench-envmap bench_envmap/main.cpp)
texgraph_benchmark(texgraph-bench-coordinates bench_coordinates/main.cpp)
texgraph_benchmark(texgraph-bench-filtering bench_filtering/main.cpp)
texgraph_benchmark(texgraph-bench-texview bench_texview/main.cpp)
# texgraph against OpenGL fixed function on the same rasterizer: draws GL through the OSMesa oracle of
# tests/gl_oracle (built with the tests).
if(TEXGRAPH_BUILD_TESTS AND NOT TEXGRAPH_FUZZ)
  texgraph_benchmark(texgraph-bench-gl bench_gl/main.cpp)
  target_link_libraries(texgraph-bench-gl PRIVATE texgraph_gl_oracle)
endif()

# texbench runs the benchmarks above as child processes and gathers their ledgers.
texgraph_sample(texbench texbench/main.cpp texbench/ledger.cpp texbench/plot.cpp texbench/child_process.cpp)
target_link_libraries(texbench PRIVATE nlohmann_json::nlohmann_json)
