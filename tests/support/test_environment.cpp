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
    engine_ = std::make_unique<Engine>(EngineOptions{.context = {.validation = true}});
    start_ = engine_->context().validation()->snapshot();
}

void GpuTest::TearDown() {
    // Destroying the device makes the layer report every object still alive: a leak fails the test.
    engine_->destroyDevice();
    if (!allowMessages_) {
        const auto messages = engine_->context().validation()->messagesSince(start_);
        EXPECT_TRUE(messages.empty())
            << messages.size() << " validation message(s), the first: " << messages.front();
    }
    engine_.reset();
}

} // namespace texgraph::testing
