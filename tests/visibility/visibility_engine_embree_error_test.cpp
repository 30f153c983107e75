#include "deltaseek/visibility.h"

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "kernels/embree_error_hook.h"
#include "test_elements.h"

// A bad KernelStatus becomes an exception that names the call, the status and Embree's
// first error text (docs/style.md, "Errors: three channels", 3).
namespace deltaseek {
namespace {

namespace kt = kernels::kernel_testing;

Scene one_box_scene() {
    Scene scene;
    scene.elements.push_back(test::box_element("rack", {0, 0, 1}, {1, 1, 2}));
    return scene;
}

std::string what_of(const std::function<void()>& run) {
    try {
        run();
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "(nothing thrown)";
}

TEST(VisibilityEngineEmbreeErrorTest, ConstructionNamesEmbreesError) {
    const kt::ScopedDeviceHook hook(kt::query_unknown_property);
    const Scene scene = one_box_scene();
    EXPECT_EQ(what_of([&] { const VisibilityEngine engine(scene); }),
              std::string("OcclusionKernel::create failed: device error: "
                          "rtcGetDeviceProperty: RTC_ERROR_INVALID_ARGUMENT: ") +
                  kt::kEmbreeText);
}

TEST(VisibilityEngineEmbreeErrorTest, CountingNamesEmbreesError) {
    const kt::ScopedDeviceHook hook(kt::remember_device);
    const VisibilityEngine engine(one_box_scene());
    ASSERT_NE(kt::last_device, nullptr);
    kt::query_unknown_property(kt::last_device);
    const std::vector<SurfaceSamples> targets;
    const std::vector<Eigen::Isometry3d> cameras;
    EXPECT_EQ(
        what_of([&] {
            static_cast<void>(engine.visible_samples(targets, cameras, CameraModel{}));
        }),
        std::string("OcclusionKernel::count_visible failed: device error: "
                    "rtcOccluded: RTC_ERROR_INVALID_ARGUMENT: ") +
            kt::kEmbreeText);
}

}  // namespace
}  // namespace deltaseek
