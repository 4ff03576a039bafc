// The render tests' entry point: the environment is set before GoogleTest creates any test, so every Vulkan
// instance sees it.
#include <gtest/gtest.h>

#include "gpu_test.hpp"

int main(int argc, char** argv) {
    texgraph::testing::configureRenderTestEnvironment();
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
