# A program outside the texgraph tree, built against an installed texgraph exactly as a user would.
cmake_minimum_required(VERSION 3.25)
project(texgraph_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(texgraph REQUIRED CONFIG)
add_executable(sphere main.cpp)
target_link_libraries(sphere PRIVATE texgraph::engine)
# The core alone: lowering needs neither a device nor Vulkan's headers.
add_executable(plan plan.cpp)
target_link_libraries(plan PRIVATE texgraph::core)
