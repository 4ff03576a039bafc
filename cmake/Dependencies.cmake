# All dependencies are Debian 12 packages (third_party_notes/packages.txt).
find_package(Threads REQUIRED)      # glslang's exported targets reference Threads::Threads
find_package(Vulkan 1.3 REQUIRED)
find_package(glslang REQUIRED CONFIG)
find_package(glm REQUIRED CONFIG)
find_package(nlohmann_json 3.10 REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
# The light-map baker casts its shadow and occlusion rays with Embree 3; its config finds TBB, its tasking
# system, itself, and provides one imported target, `embree`.
find_package(embree 3 REQUIRED CONFIG)
# Debian builds TinyGLTF as a shared library (its implementation is compiled in), target TinyGLTF::TinyGLTF.
find_package(TinyGLTF REQUIRED CONFIG)
# KHR_draco_mesh_compression: Google's Draco decoder, target draco::draco.
find_package(draco REQUIRED CONFIG)
# EXT_meshopt_compression: meshoptimizer's decoders, target meshoptimizer::meshoptimizer.
find_package(meshoptimizer REQUIRED CONFIG)
find_package(PkgConfig REQUIRED)
# OpenImageIO's CMake config in Debian 12 names /usr/include/opencv4 even when OpenCV is absent; pkg-config works.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
# texgraph-view's window: GLFW 3.3 (X11 in Debian), target `glfw`.
find_package(glfw3 3.3 REQUIRED CONFIG)
# Its on-screen panel: Dear ImGui 1.86 with its GLFW and Vulkan backends (one static library), by pkg-config;
# its backends call GLFW and the Vulkan loader, which must follow it on the link line.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
set_property(TARGET PkgConfig::IMGUI APPEND PROPERTY INTERFACE_LINK_LIBRARIES glfw Vulkan::Vulkan)
