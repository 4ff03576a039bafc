// The validation counter: deliberate misuse is counted, a leaked object is reported when the device is
// destroyed, and a whole demo render followed by teardown reports nothing.
#include "gpu_test.hpp"
#include "texgraph/gpu/demo_scene.hpp"

#include <gtest/gtest.h>

namespace texgraph::testing {
namespace {

TEST_F(GpuTest, DeliberateMisuseIsCounted) {
    allowValidationMessages();
    const auto before = context().validation()->snapshot();
    // VUID-VkBufferCreateInfo-size-00912: a buffer's size must be greater than 0.
    const VkBufferCreateInfo info{.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO,
                                  .size = 0,
                                  .usage = VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                                  .sharingMode = VK_SHARING_MODE_EXCLUSIVE};
    VkBuffer buffer = VK_NULL_HANDLE;
    const VkDevice device = *context().device();
    const auto result = context().device().getDispatcher()->vkCreateBuffer(device, &info, nullptr, &buffer);
    if (result == VK_SUCCESS && buffer != VK_NULL_HANDLE)
        context().device().getDispatcher()->vkDestroyBuffer(device, buffer, nullptr);
    const auto after = context().validation()->snapshot();
    EXPECT_GE(after.errors, before.errors + 1);
    const auto messages = context().validation()->messagesSince(before);
    ASSERT_FALSE(messages.empty());
    EXPECT_NE(messages.front().find("VUID-VkBufferCreateInfo-size-00912"), std::string::npos)
        << messages.front();
}

TEST_F(GpuTest, LeakedObjectIsReportedWhenTheDeviceIsDestroyed) {
    allowValidationMessages();
    const VkBufferCreateInfo info{.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO,
                                  .size = 64,
                                  .usage = VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                                  .sharingMode = VK_SHARING_MODE_EXCLUSIVE};
    VkBuffer leaked = VK_NULL_HANDLE;
    ASSERT_EQ(
        context().device().getDispatcher()->vkCreateBuffer(*context().device(), &info, nullptr, &leaked),
        VK_SUCCESS);
    const auto before = context().validation()->snapshot();
    engine().destroyDevice(); // the buffer was never destroyed
    EXPECT_GE(context().validation()->snapshot().errors, before.errors + 1);
}

TEST_F(GpuTest, DemoRenderAndTeardownAreValidationClean) {
    const auto result = renderDemoScene(engine(), {.width = 128, .height = 96, .samples = 4});
    EXPECT_EQ(result.image.width, 128);
    // The fixture's TearDown destroys the device and fails on any message, leaks included.
}

TEST(Validation, CounterIgnoresNothingItWasGiven) {
    ValidationCounter counter;
    counter.recordWarning("w");
    counter.recordError("e");
    EXPECT_EQ(counter.snapshot().warnings, 1u);
    EXPECT_EQ(counter.snapshot().errors, 1u);
    EXPECT_EQ(counter.messagesSince({}).size(), 2u);
    EXPECT_EQ(counter.messagesSince(counter.snapshot()).size(), 0u);
}

} // namespace
} // namespace texgraph::testing
