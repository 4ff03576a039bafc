# Every program is texgraph-<folder>, built from the .cpp files of samples/<folder>/.
add_compile_options(${TEXGRAPH_DRIVER_COMPILE_OPTIONS})
#
# What every texgraph program shares: engine flags (device, validation, caches), exit codes, error printing.
add_library(texgraph_program STATIC common/program.cpp common/technique_sample.cpp common/alpha_forest.cpp
            common/baked_room.cpp common/progress_bar.cpp common/environment_option.cpp
            common/caption.cpp)
target_include_directories(texgraph_program PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(texgraph_program PUBLIC texgraph::engine CLI11::CLI11 PRIVATE PkgConfig::OIIO)
# Captions in the pictures: DejaVu Sans from Debian's fonts-dejavu-core (third_party_notes/fonts-dejavu.md).
find_file(TEXGRAPH_CAPTION_FONT DejaVuSans.ttf PATHS /usr/share/fonts/truetype/dejavu REQUIRED)
# On that one file only: a definition on the whole target would make the precompiled header that every
# program reuses unusable for them (GCC refuses a header built with other macros).
set_source_files_properties(common/caption.cpp PROPERTIES COMPILE_DEFINITIONS
                            TEXGRAPH_CAPTION_FONT="${TEXGRAPH_CAPTION_FONT}" SKIP_PRECOMPILE_HEADERS ON)
# One precompiled header for every program: CLI11 and the public headers (vulkan_raii.hpp among them) are
# most of what each program compiles.
target_precompile_headers(texgraph_program PRIVATE <CLI/CLI.hpp> <texgraph/gpu/all.hpp> <iostream>)

function(texgraph_add_program folder)
  set(name texgraph-${folder})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE texgraph_program)
  target_precompile_headers(${name} REUSE_FROM texgraph_program)
endfunction()

# The demo, then the lecture's techniques, one sample each.
foreach(folder demo texture texenv combine wrap abcd texgen multitexture quake3 gloss lightmap alphatest bump
               displacement envmap)
  texgraph_add_program(${folder})
endforeach()

# The tools: the light-map baker, the glTF viewer, the benchmark runner.
texgraph_add_program(bake)
texgraph_add_program(view)
target_link_libraries(texgraph-view PRIVATE glfw PkgConfig::IMGUI)
texgraph_add_program(bench)
target_link_libraries(texgraph-bench PRIVATE nlohmann_json::nlohmann_json)

# What the benchmark programs share: timing, error statistics and the ledger's shape.
add_library(texgraph_bench STATIC common/bench_support.cpp)
target_link_libraries(texgraph_bench PUBLIC texgraph_program nlohmann_json::nlohmann_json)
target_precompile_headers(texgraph_bench REUSE_FROM texgraph_program)
function(texgraph_benchmark folder)
  texgraph_add_program(${folder})
  target_link_libraries(texgraph-${folder} PRIVATE texgraph_bench)
endfunction()

foreach(folder bench-techniques bench-lightmap bench-bake bench-alpha bench-bump bench-displacement bench-envmap
               bench-coordinates bench-filtering bench-view bench-scenes)
  texgraph_benchmark(${folder})
endforeach()
# texgraph against OpenGL fixed function on the same rasterizer: draws GL through the OSMesa oracle of
# tests/gl_oracle (built with the tests).
if(TEXGRAPH_BUILD_TESTS AND NOT TEXGRAPH_FUZZ)
  texgraph_benchmark(bench-gl)
  target_link_libraries(texgraph-bench-gl PRIVATE texgraph_gl_oracle)
endif()
