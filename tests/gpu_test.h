// A GoogleTest fixture for tests that run on the GPU: one headless device per test suite, always under the
// Khronos validation layers with synchronization validation, and every test fails if they said anything.
#pragma once

#include "offline/device/headless_device.h"

#include <gtest/gtest.h>

#include <memory>

namespace charcoal::testing {

class GpuTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        offline::HeadlessDeviceOptions options;
        options.validation = true;
        device_ = std::make_unique<offline::HeadlessDevice>(offline::createHeadlessDevice(options));
    }

    static void TearDownTestSuite() {
        offline::destroyHeadlessDevice(*device_);
        EXPECT_EQ(device_->validationLog->count(), 0u) << "validation messages at device teardown";
        device_.reset();
    }

    void SetUp() override {
        ASSERT_TRUE(device_->validationLog) << "validation layers are required for GPU tests "
                                               "(apt-get install vulkan-validationlayers)";
        device_->validationLog->clear();
    }

    void TearDown() override {
        for (const std::string& message : device_->validationLog->messages())
            ADD_FAILURE() << message;
    }

    static offline::HeadlessDevice& device() { return *device_; }

private:
    static inline std::unique_ptr<offline::HeadlessDevice> device_;
};

} // namespace charcoal::testing
