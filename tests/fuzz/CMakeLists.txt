# Fuzz targets for what texgraph reads from strangers: glTF (.gltf and .glb), images through the engine's
# OpenImageIO wrapper, technique JSON. Each is built twice:
#   - here, in every build, with a replay driver: the test suite runs each target on the seed files and a
#     fixed number of mutations of them (replay_main.cpp);
#   - with -DTEXGRAPH_FUZZ=ON and clang (./texgraph fuzz), against libFuzzer, coverage-guided, with
#     AddressSanitizer and UndefinedBehaviorSanitizer, into build-fuzz/.
# They link only the core, where no Vulkan header compiles, and land in build/tests/fuzz/.
unset(CMAKE_RUNTIME_OUTPUT_DIRECTORY)
set(TEXGRAPH_FUZZ_TARGETS gltf glb image technique)
function(texgraph_fuzz_sources target out)
  if(target STREQUAL "glb")
    set(${out} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_gltf.cpp PARENT_SCOPE)
  else()
    set(${out} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${target}.cpp PARENT_SCOPE)
  endif()
endfunction()

foreach(target ${TEXGRAPH_FUZZ_TARGETS})
  texgraph_fuzz_sources(${target} sources)
  if(TEXGRAPH_FUZZ)
    set(name fuzz_${target})
    add_executable(${name} ${sources})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  else()
    set(name fuzz_${target}_replay)
    add_executable(${name} ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/replay_main.cpp)
    if(TARGET texgraph_core_tests)
      add_dependencies(texgraph_core_tests ${name})
    endif()
  endif()
  target_link_libraries(${name} PRIVATE texgraph::core)
  texgraph_forbid_vulkan(${name})
  if(target STREQUAL "glb")
    target_compile_definitions(${name} PRIVATE TEXGRAPH_FUZZ_GLB=1)
  endif()
endforeach()

# The test suite's runs: each replay target over its seeds (seeds.txt) and 50 mutations of each.
if(NOT TEXGRAPH_FUZZ)
  file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/seeds.txt seed_lines REGEX "^[a-z]+ ")
  foreach(target ${TEXGRAPH_FUZZ_TARGETS})
    set(paths)
    foreach(line ${seed_lines})
      string(REPLACE " " ";" fields "${line}")
      list(GET fields 0 seed_target)
      list(GET fields 1 seed_path)
      if(seed_target STREQUAL target)
        list(APPEND paths ${PROJECT_SOURCE_DIR}/${seed_path})
      endif()
    endforeach()
    add_test(NAME Fuzz.${target}.SeedsAndMutations COMMAND fuzz_${target}_replay --mutations 50 ${paths})
    set_tests_properties(Fuzz.${target}.SeedsAndMutations PROPERTIES TIMEOUT 300 LABELS fuzz)
  endforeach()
endif()
