#include "golden.hpp"
#include "gpu_test.hpp"

#include <cstdlib>
#include <filesystem>

namespace texgraph::testing {

void configureRenderTestEnvironment() {
    setenv("TEXGRAPH_VALIDATION", "1", 1);
    // The goldens belong to one GALLIVM_PERF setting (it changes lavapipe's sampling bytes): use theirs.
    const GoldenStore store(TEXGRAPH_GOLDEN_DIR, TEXGRAPH_TEST_OUTPUT_DIR);
    const std::string gallivm = store.recordedGallivmPerf();
    if (gallivm.empty())
        unsetenv("GALLIVM_PERF");
    else
        setenv("GALLIVM_PERF", gallivm.c_str(), 1);
    const auto cache = std::filesystem::path(TEXGRAPH_TEST_OUTPUT_DIR) / "cache";
    std::filesystem::create_directories(cache);
    setenv("XDG_CACHE_HOME", cache.c_str(), 1);
}

void GpuTest::SetUp() {
    context_ = std::make_unique<Context>(ContextOptions{.validation = true});
    start_ = context_->validation()->snapshot();
}

ShaderCompiler& GpuTest::shaders() {
    if (!shaders_) shaders_ = std::make_unique<ShaderCompiler>();
    return *shaders_;
}

void GpuTest::TearDown() {
    shaders_.reset();
    // Destroying the device makes the layer report every object still alive: a leak fails the test.
    context_->destroyDevice();
    if (!allowMessages_) {
        const auto messages = context_->validation()->messagesSince(start_);
        EXPECT_TRUE(messages.empty())
            << messages.size() << " validation message(s), the first: " << messages.front();
    }
    context_.reset();
}

} // namespace texgraph::testing
