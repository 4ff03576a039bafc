// The render tests' entry point: the environment is set before GoogleTest creates any test, so every Vulkan
// instance sees it.
#include "gpu_test.hpp"

#include <gtest/gtest.h>

int main(int argc, char** argv) {
    texgraph::testing::configureRenderTestEnvironment();
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
