// The base of every test that uses the Vulkan device: a fresh Context with validation on, a shader compiler
// with a test-local cache, and a check after the test that no validation message was reported, including
// the leaked-object reports that destroying the device produces.
#pragma once

#include "texgraph/context.hpp"
#include "texgraph/shader_compiler.hpp"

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

    Context& context() { return *context_; }
    ShaderCompiler& shaders();
    // For tests that provoke validation messages on purpose: they are expected, not failures.
    void allowValidationMessages() { allowMessages_ = true; }
    ValidationCounter::Snapshot validationAtStart() const { return start_; }

private:
    std::unique_ptr<Context> context_;
    std::unique_ptr<ShaderCompiler> shaders_;
    ValidationCounter::Snapshot start_;
    bool allowMessages_ = false;
};

} // namespace texgraph::testing
