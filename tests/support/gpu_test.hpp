// The base of every test that uses the Vulkan device: a fresh Engine with validation on and its caches in the
// test-local cache folder, and a check after the test that no validation message was reported, including
// the leaked-object reports that destroying the device produces.
#pragma once

#include "texgraph/gpu/engine.hpp"

#include <gtest/gtest.h>
#include <memory>

namespace texgraph::testing {

// Sets the environment the render tests rely on, before any Vulkan instance exists: validation on, the
// GALLIVM_PERF setting the goldens were made with, and a shader cache inside the build folder.
void configureRenderTestEnvironment();

class GpuTest : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;

    Engine& engine() { return *engine_; }
    Context& context() { return engine_->context(); }
    ShaderCompiler& shaders() { return engine_->shaders(); }
    // For tests that provoke validation messages on purpose: they are expected, not failures.
    void allowValidationMessages() { allowMessages_ = true; }
    ValidationCounter::Snapshot validationAtStart() const { return start_; }

private:
    std::unique_ptr<Engine> engine_;
    ValidationCounter::Snapshot start_;
    bool allowMessages_ = false;
};

} // namespace texgraph::testing
