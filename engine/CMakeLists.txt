# Two libraries, one above the other (docs/architecture.md):
#   texgraph_core  (texgraph::core)   what needs no device: descriptions, lowering, shader generation and
#                                     compilation, the CPU reference, images, geometry, baking, glTF I/O;
#   texgraph_engine (texgraph::engine) the device: Vulkan objects, running plans, the techniques built on that,
#                                     the glTF viewer's renderer, and the Engine that hands renderers out.
# The core cannot reach the device by mistake: it compiles where every Vulkan header is an #error, and it
# links with --no-undefined (in the plain build), so a call into the engine library fails its link.
set(TEXGRAPH_CORE_STAGES util image geometry technique lowering shaders reference bake gltf)
set(TEXGRAPH_ENGINE_STAGES gpu execution techniques view)

function(texgraph_stage_sources out)
  set(sources)
  foreach(stage ${ARGN})
    file(GLOB stage_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${stage}/*.cpp)
    list(APPEND sources ${stage_sources})
  endforeach()
  set(${out} ${sources} PARENT_SCOPE)
endfunction()

# A folder where each of Vulkan's headers is an #error: first on a target's include path, it makes any
# Vulkan include in that target's sources fail to compile. Exported to tests/ for the targets that must link
# only the core (unit tests and fuzz targets).
set(TEXGRAPH_NO_VULKAN_DIR ${PROJECT_BINARY_DIR}/no-vulkan CACHE INTERNAL "")
file(GLOB vulkan_headers RELATIVE ${Vulkan_INCLUDE_DIRS} ${Vulkan_INCLUDE_DIRS}/vulkan/*)
foreach(header ${vulkan_headers})
  file(CONFIGURE OUTPUT ${TEXGRAPH_NO_VULKAN_DIR}/${header}
       CONTENT "#error \"${header} included where no Vulkan header may be (texgraph's core, the unit tests, the fuzz targets): include texgraph/gpu/ headers only from the engine library and above\"\n")
endforeach()
function(texgraph_forbid_vulkan target)
  target_include_directories(${target} BEFORE PRIVATE ${TEXGRAPH_NO_VULKAN_DIR})
endfunction()

set(TEXGRAPH_WARNINGS -Wall -Wextra -Wpedantic -Wno-missing-field-initializers)

# --- the core ---
texgraph_stage_sources(TEXGRAPH_CORE_SOURCES ${TEXGRAPH_CORE_STAGES})
# Shared, so that it can find its shaders next to itself once installed (shaders/shader_paths.cpp).
add_library(texgraph_core SHARED ${TEXGRAPH_CORE_SOURCES})
add_library(texgraph::core ALIAS texgraph_core)
set_target_properties(texgraph_core PROPERTIES OUTPUT_NAME texgraph_core EXPORT_NAME core
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(texgraph_core
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
texgraph_forbid_vulkan(texgraph_core)
# Not under the sanitizers: clang leaves their runtime out of shared libraries, for the program to bring.
if(NOT TEXGRAPH_SANITIZE AND NOT TEXGRAPH_FUZZ)
  target_link_options(texgraph_core PRIVATE -Wl,--no-undefined)
endif()
# Plan structs are built with designated initializers that name only what differs from the members'
# defaults; GCC's -Wextra would flag every such initializer as missing fields.
target_compile_options(texgraph_core PRIVATE ${TEXGRAPH_WARNINGS})
target_compile_definitions(texgraph_core
  PRIVATE TEXGRAPH_SOURCE_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders" TEXGRAPH_VERSION="${PROJECT_VERSION}")
target_link_libraries(texgraph_core
  PUBLIC glm::glm
  PRIVATE glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits
          PkgConfig::OIIO nlohmann_json::nlohmann_json embree TinyGLTF::TinyGLTF draco::draco meshoptimizer::meshoptimizer
          Threads::Threads ${CMAKE_DL_LIBS})
target_precompile_headers(texgraph_core PRIVATE <glm/glm.hpp> <filesystem> <functional> <map> <string>
                          <vector>)

# --- the engine, on the device ---
texgraph_stage_sources(TEXGRAPH_ENGINE_SOURCES ${TEXGRAPH_ENGINE_STAGES})
add_library(texgraph_engine SHARED ${TEXGRAPH_ENGINE_SOURCES})
add_library(texgraph::engine ALIAS texgraph_engine)
set_target_properties(texgraph_engine PROPERTIES OUTPUT_NAME texgraph EXPORT_NAME engine
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(texgraph_engine PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_options(texgraph_engine PRIVATE ${TEXGRAPH_WARNINGS})
# One vulkan.hpp configuration for the engine, the tests and every user: Vulkan structs are aggregates, built
# with designated initializers.
target_compile_definitions(texgraph_engine PUBLIC VULKAN_HPP_NO_CONSTRUCTORS)
# Public headers expose Vulkan (vulkan_raii.hpp) and GLM types; everything else stays private.
target_link_libraries(texgraph_engine
  PUBLIC texgraph_core Vulkan::Vulkan
  PRIVATE PkgConfig::OIIO nlohmann_json::nlohmann_json Threads::Threads)
# vulkan_raii.hpp is large; one precompiled header keeps the 2-core build short.
target_precompile_headers(texgraph_engine PRIVATE <vulkan/vulkan_raii.hpp>)
