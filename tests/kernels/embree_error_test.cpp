#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cpu/embree_device.h"
#include "deltaseek/kernels/occlusion_kernel.h"
#include "embree_error_hook.h"
#include "kernel_test_scenes.h"

// Embree's first error text travels with the status out of the adapter and the kernel
// (docs/style.md, "Errors: three channels", 3).
namespace deltaseek::kernels {
namespace {

using kernel_testing::kEmbreeText;
using kernel_testing::make_box;
using kernel_testing::ScopedDeviceHook;

const std::string kExpected =
    std::string("rtcGetDeviceProperty: RTC_ERROR_INVALID_ARGUMENT: ") + kEmbreeText;

TEST(KernelEmbreeErrorTest, CreateCarriesEmbreesText) {
    const ScopedDeviceHook hook(kernel_testing::query_unknown_property);
    OccluderScene scene;
    scene.boxes.push_back(make_box({0, 0, 0}, {1, 1, 1}));
    std::unique_ptr<cpu::EmbreeScene> embree;
    std::string error;
    EXPECT_EQ(cpu::EmbreeScene::create(scene, 1, &embree, cpu::Exclusion::kAuto, &error),
              KernelStatus::kDeviceError);
    EXPECT_EQ(embree, nullptr);
    EXPECT_EQ(error, kExpected);
}

TEST(KernelEmbreeErrorTest, OcclusionKernelCreateCarriesEmbreesText) {
    const ScopedDeviceHook hook(kernel_testing::query_unknown_property);
    std::unique_ptr<OcclusionKernel> kernel;
    std::string error;
    EXPECT_EQ(OcclusionKernel::create({}, KernelOptions{}, &kernel, &error),
              KernelStatus::kDeviceError);
    EXPECT_EQ(kernel, nullptr);
    EXPECT_EQ(error, kExpected);
}

TEST(KernelEmbreeErrorTest, CountVisibleReportsAQueryError) {
    const ScopedDeviceHook hook(kernel_testing::remember_device);
    std::unique_ptr<OcclusionKernel> kernel;
    ASSERT_EQ(OcclusionKernel::create({}, KernelOptions{}, &kernel), KernelStatus::kOk);
    EXPECT_STREQ(kernel->error_message(), "");
    ASSERT_NE(kernel_testing::last_device, nullptr);
    // An error on the committed scene's device: a query's error, as count_visible sees
    // it.
    kernel_testing::query_unknown_property(kernel_testing::last_device);
    CountMatrix counts;
    EXPECT_EQ(
        kernel->count_visible(std::vector<TargetSamples>{},
                              std::vector<Eigen::Isometry3d>{}, CameraModel{}, &counts),
        KernelStatus::kDeviceError);
    EXPECT_EQ(std::string(kernel->error_message()),
              std::string("rtcOccluded: RTC_ERROR_INVALID_ARGUMENT: ") + kEmbreeText);
}

TEST(KernelEmbreeErrorTest, ScalarBackendHasNoEmbreeText) {
    KernelOptions options;
    options.backend = Backend::kScalar;
    std::unique_ptr<OcclusionKernel> kernel;
    ASSERT_EQ(OcclusionKernel::create({}, options, &kernel), KernelStatus::kOk);
    EXPECT_STREQ(kernel->error_message(), "");
}

}  // namespace
}  // namespace deltaseek::kernels
