cmake_minimum_required(VERSION 3.25)
project(texgraph VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
# Every executable lands in build/bin, libraries in build/lib.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)

option(TEXGRAPH_BUILD_TESTS "Build the test suite" ON)
option(TEXGRAPH_BUILD_SAMPLES "Build the sample programs" ON)
# ./texgraph test --sanitize builds with this in build-sanitize/: every target of the project (not the
# system's libraries, and not the Vulkan driver) under AddressSanitizer and UndefinedBehaviorSanitizer, and
# any report fails the program that made it.
option(TEXGRAPH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(TEXGRAPH_SANITIZE)
  # Not vptr: Debian builds glslang without RTTI, so its classes have no typeinfo to check against.
  # The installed-package test builds its program with these too (tests/install_consumer).
  set(TEXGRAPH_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize=vptr)
  add_compile_options(${TEXGRAPH_SANITIZER_FLAGS} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(${TEXGRAPH_SANITIZER_FLAGS})
endif()

# ./texgraph fuzz builds with this in build-fuzz/ (clang only): the engine instrumented for libFuzzer's
# coverage, and the fuzz targets of tests/fuzz/ linked against libFuzzer, all under ASan and UBSan.
option(TEXGRAPH_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(TEXGRAPH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TEXGRAPH_FUZZ needs clang (libFuzzer): configure with CMAKE_CXX_COMPILER=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
endif()

include(cmake/Dependencies.cmake)

# The programs and the tests are thin drivers over the two libraries, where the work is: they build at -O1,
# which compiles them about a third faster than -O3 (measured on the samples and the unit tests); the
# libraries keep the build type's optimization. IEEE arithmetic is the same at every level without
# -ffast-math, so no result changes (the demo's golden is compared byte for byte).
set(TEXGRAPH_DRIVER_COMPILE_OPTIONS $<$<CONFIG:Release,RelWithDebInfo>:-O1>)

add_subdirectory(engine)
if(TEXGRAPH_BUILD_SAMPLES)
  add_subdirectory(samples)
endif()
if(TEXGRAPH_FUZZ)
  add_subdirectory(tests/fuzz)
elseif(TEXGRAPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

include(cmake/Install.cmake)
