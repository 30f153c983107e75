// The engine's visibility value types (visibility_types.h) and their conversion to the
// kernels' (visibility/kernel_types.h): the same numbers in the kernels' layout, and no
// public engine header reaching the kernels' headers.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "deltaseek/error.h"
#include "deltaseek/visibility.h"
#include "test_paths.h"
#include "visibility/kernel_types.h"

namespace deltaseek {
namespace {

TEST(KernelTypes, SamplesKeepEveryColumnAndTheExcludedGeometry) {
    OrientedBox box;
    box.center = {1.0, -2.0, 0.5};
    box.rotation = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    box.half_extents = {0.4, 0.25, 0.6};
    SurfaceSamples samples = box_samples(box);
    samples.excluded_geometry = 7;
    ASSERT_EQ(samples.size(), kSamplesPerBox);
    const kernels::TargetSamples k = kernel_samples(samples);
    ASSERT_EQ(k.points.size(), static_cast<std::size_t>(kSamplesPerBox));
    ASSERT_EQ(k.normals.size(), static_cast<std::size_t>(kSamplesPerBox));
    EXPECT_EQ(k.excluded_geometry, 7);
    for (int i = 0; i < samples.size(); ++i) {
        EXPECT_EQ(k.points[i], samples.points[i]) << i;
        EXPECT_EQ(k.normals[i], samples.normals[i]) << i;
    }
    EXPECT_TRUE(kernel_samples(SurfaceSamples{}).points.empty());

    const kernels::OrientedBox kb = kernel_box(box);
    EXPECT_EQ(kb.center, box.center);
    EXPECT_EQ(kb.rotation, box.rotation);
    EXPECT_EQ(kb.half_extents, box.half_extents);
}

TEST(KernelTypes, CameraStatsAndBackendCarryOver) {
    CameraModel camera;
    camera.tan_half_hfov = 0.9;
    camera.tan_half_vfov = 0.6;
    camera.near = 0.1;
    camera.far = 7.5;
    camera.min_cos_incidence = 0.4;
    const kernels::CameraModel k = kernel_camera(camera);
    EXPECT_EQ(k.tan_half_hfov, 0.9);
    EXPECT_EQ(k.tan_half_vfov, 0.6);
    EXPECT_EQ(k.near, 0.1);
    EXPECT_EQ(k.far, 7.5);
    EXPECT_EQ(k.min_cos_incidence, 0.4);
    // The defaults are the kernels' (paper mode).
    const kernels::CameraModel paper;
    EXPECT_EQ(kernel_camera(CameraModel{}).tan_half_hfov, paper.tan_half_hfov);
    EXPECT_EQ(kernel_camera(CameraModel{}).min_cos_incidence, paper.min_cos_incidence);

    VisibilityStats sum = visibility_stats({10, 6, 5, 2});
    sum += visibility_stats({1, 2, 3, 4});
    EXPECT_EQ(sum.candidate_samples, 11);
    EXPECT_EQ(sum.surviving_samples, 8);
    EXPECT_EQ(sum.rays, 8);
    EXPECT_EQ(sum.rejected_targets, 6);

    EXPECT_EQ(kernel_backend(VisibilityBackend::kEmbree), kernels::Backend::kEmbree);
    EXPECT_EQ(kernel_backend(VisibilityBackend::kScalar), kernels::Backend::kScalar);
    for (const VisibilityBackend b :
         {VisibilityBackend::kEmbree, VisibilityBackend::kScalar})
        EXPECT_EQ(from_string<VisibilityBackend>(to_string(b)), b);
    try {
        from_string<VisibilityBackend>("optix");
        FAIL() << "no error";
    } catch (const ArgumentError& e) {
        EXPECT_STREQ(e.what(),
                     "VisibilityBackend: unknown value 'optix' (known: embree, scalar)");
    }
}

// The engine's public headers speak the engine's types only.
TEST(KernelTypes, NoPublicEngineHeaderIncludesTheKernels) {
    const std::filesystem::path folder =
        std::filesystem::path(test::source_dir()) / "engine/include/deltaseek";
    int headers = 0;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
        const std::string text = test::read_file(entry.path().string());
        EXPECT_EQ(text.find("deltaseek/kernels/"), std::string::npos) << entry.path();
        EXPECT_EQ(text.find("kernels::"), std::string::npos) << entry.path();
        ++headers;
    }
    EXPECT_GT(headers, 30);
}

}  // namespace
}  // namespace deltaseek
