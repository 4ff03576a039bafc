include(GoogleTest)
add_compile_options(${TEXGRAPH_DRIVER_COMPILE_OPTIONS})
find_package(GTest REQUIRED CONFIG)

# Tests that need shared/ (real models and environment maps) skip with a message when it is absent.
set(TEXGRAPH_SHARED_DIR ${PROJECT_SOURCE_DIR}/../shared)

# Test programs and fuzz replays live in build/tests/, not beside the user programs of build/bin.
unset(CMAKE_RUNTIME_OUTPUT_DIRECTORY)

# What every test shares, without a device: image comparison, goldens, running programs, scratch scenes.
# Tests may include the engine's private headers (engine/src), as well as the public ones.
add_library(texgraph_test_support_core STATIC
  support/image_compare.cpp
  support/golden.cpp
  support/run_program.cpp
  support/quad_scene.cpp
  support/gltf_builder.cpp
  support/texview_run.cpp)
texgraph_forbid_vulkan(texgraph_test_support_core)
# One precompiled header per layer, shared: this one by the unit tests, the device one by every device test.
target_precompile_headers(texgraph_test_support_core PRIVATE <gtest/gtest.h> <glm/glm.hpp>)
target_include_directories(texgraph_test_support_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support
                           ${PROJECT_SOURCE_DIR}/engine/src)
target_link_libraries(texgraph_test_support_core PUBLIC texgraph::core GTest::gtest nlohmann_json::nlohmann_json
                      PRIVATE PkgConfig::OIIO)
target_compile_definitions(texgraph_test_support_core PUBLIC
  TEXGRAPH_SHARED_DIR="${TEXGRAPH_SHARED_DIR}"
  TEXGRAPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TEXGRAPH_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  TEXGRAPH_TEST_OUTPUT_DIR="${PROJECT_BINARY_DIR}/test-output"
  TEXGRAPH_SHADER_SOURCE_DIR="${PROJECT_SOURCE_DIR}/shaders"
  TEXGRAPH_BIN_DIR="${PROJECT_BINARY_DIR}/bin"
  TEXGRAPH_TECHNIQUE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/samples/techniques")

# What the device tests share: the GpuTest fixture (an Engine with validation on) and rendering helpers.
add_library(texgraph_test_support STATIC
  support/test_environment.cpp
  support/filter_bounds.cpp
  support/quad_render.cpp
  support/mesh_render.cpp
  support/technique_check.cpp
  support/bump_check.cpp
  support/xdnd_drop.cpp)
target_precompile_headers(texgraph_test_support PRIVATE <vulkan/vulkan_raii.hpp> <gtest/gtest.h>)
# The window tests drop files on the viewer through XDND with Xlib (libx11-dev).
find_package(X11 REQUIRED)
target_link_libraries(texgraph_test_support PUBLIC texgraph_test_support_core texgraph::engine
                      PRIVATE PkgConfig::OIIO X11::X11)

# CPU-only tests: no Vulkan device needed, and they link only the core, where no Vulkan header compiles.
file(GLOB TEXGRAPH_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(texgraph_unit_tests ${TEXGRAPH_UNIT_TESTS})
texgraph_forbid_vulkan(texgraph_unit_tests)
# TinyGLTF: the light-map tests reload the glTF files texgraph-bake writes with a reader other than the engine's.
# meshoptimizer: the EXT_meshopt_compression tests write their files with its encoders.
target_link_libraries(texgraph_unit_tests PRIVATE texgraph_test_support_core GTest::gtest_main PkgConfig::OIIO
                      nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF meshoptimizer::meshoptimizer)
target_precompile_headers(texgraph_unit_tests REUSE_FROM texgraph_test_support_core)
gtest_discover_tests(texgraph_unit_tests DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES PROPERTIES LABELS unit)

# Tests that render on the Vulkan device (lavapipe), with validation on.
# The extreme-input suite runs on the device too.
file(GLOB TEXGRAPH_RENDER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/extremes/*.cpp)
add_executable(texgraph_render_tests ${TEXGRAPH_RENDER_TESTS})
target_link_libraries(texgraph_render_tests PRIVATE texgraph_test_support PkgConfig::OIIO)
target_precompile_headers(texgraph_render_tests REUSE_FROM texgraph_test_support)
# Label "validation": every render test runs with the validation layers on and fails on any message, and the
# program tests run every sample and benchmark that way (ctest -L validation).
gtest_discover_tests(texgraph_render_tests DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES PROPERTIES TIMEOUT 300
                     LABELS validation)

# The OpenGL oracle: a technique's OpenGL 1.x fixed-function equivalent drawn by OSMesa (libosmesa6-dev),
# a second oracle besides the CPU reference. Without OSMesa the library draws nothing and every oracle test
# skips with a message, so the suite builds and passes on a machine without it.
pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
add_library(texgraph_gl_oracle STATIC gl_oracle/gl_refusal.cpp)
if(OSMESA_FOUND)
  target_sources(texgraph_gl_oracle PRIVATE gl_oracle/gl_render.cpp gl_oracle/gl_unit_state.cpp)
  target_link_libraries(texgraph_gl_oracle PRIVATE PkgConfig::OSMESA)
else()
  message(STATUS "OSMesa not found: the OpenGL oracle tests will skip")
  target_sources(texgraph_gl_oracle PRIVATE gl_oracle/gl_oracle_absent.cpp)
endif()
target_include_directories(texgraph_gl_oracle PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/gl_oracle)
target_link_libraries(texgraph_gl_oracle PUBLIC texgraph::engine)
target_precompile_headers(texgraph_gl_oracle REUSE_FROM texgraph_test_support)

# Its tests are registered in gl_oracle/, whose directory adds the label "gl" to them (ctest -L gl) besides
# "validation": gtest_discover_tests cannot pass a list of labels through to the tests it discovers.
add_subdirectory(gl_oracle)

# The core subset (ctest -L "unit|fuzz"): every test that needs no Vulkan device, which includes all the
# parsing of files from strangers. ./texgraph test --sanitize --core builds only this target (the unit tests
# here, the fuzz replays in fuzz/), in about two fifths of the whole suite's build time.
add_custom_target(texgraph_core_tests)
add_dependencies(texgraph_core_tests texgraph_unit_tests)
# The unit tests include texgraph-bake run as a user runs it (it reads glTF files, and needs no device).
if(TARGET texgraph-bake)
  add_dependencies(texgraph_core_tests texgraph-bake)
endif()

add_subdirectory(install_consumer)
add_subdirectory(fuzz)
