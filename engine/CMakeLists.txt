file(GLOB_RECURSE TEXGRAPH_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)

# A shared library, so that it can find its shaders next to itself once installed.
add_library(texgraph_engine SHARED ${TEXGRAPH_ENGINE_SOURCES})
add_library(texgraph::engine ALIAS texgraph_engine)
set_target_properties(texgraph_engine PROPERTIES OUTPUT_NAME texgraph EXPORT_NAME engine
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(texgraph_engine
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Vulkan and plan structs are built with designated initializers that name only what differs from the
# members' defaults; GCC's -Wextra would flag every such initializer as missing fields.
target_compile_options(texgraph_engine PRIVATE -Wall -Wextra -Wpedantic -Wno-missing-field-initializers)
target_compile_definitions(texgraph_engine
  PRIVATE TEXGRAPH_SOURCE_SHADER_DIR="${PROJECT_SOURCE_DIR}/shaders"
          TEXGRAPH_VERSION="${PROJECT_VERSION}"
          VULKAN_HPP_NO_CONSTRUCTORS)
# Public headers expose Vulkan (vulkan_raii.hpp) and GLM types; everything else stays private.
target_link_libraries(texgraph_engine
  PUBLIC Vulkan::Vulkan glm::glm
  PRIVATE glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits
          PkgConfig::OIIO nlohmann_json::nlohmann_json embree TinyGLTF::TinyGLTF Threads::Threads ${CMAKE_DL_LIBS})
# vulkan_raii.hpp is large; one precompiled header keeps the 2-core build short.
target_precompile_headers(texgraph_engine PRIVATE <vulkan/vulkan_raii.hpp>)
