#include "cpu/embree_device.h"

#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "kernel_test_scenes.h"
#include "reference/segment_occluders.h"

namespace deltaseek::kernels::cpu {
namespace {

using kernel_testing::make_box;

struct Rays {
    std::vector<double> x, y, z;
    std::vector<std::int32_t> excluded;

    void add(const Eigen::Vector3d& p, std::int32_t excluded_geometry) {
        x.push_back(p.x());
        y.push_back(p.y());
        z.push_back(p.z());
        excluded.push_back(excluded_geometry);
    }
    SegmentBatch batch(const Eigen::Vector3d& origin) const {
        SegmentBatch b;
        b.origin = origin;
        b.x = x.data();
        b.y = y.data();
        b.z = z.data();
        b.excluded = excluded.data();
        b.count = static_cast<std::int32_t>(x.size());
        return b;
    }
};

std::unique_ptr<EmbreeScene> make_scene(const OccluderScene& scene,
                                        Exclusion exclusion = Exclusion::kAuto) {
    std::unique_ptr<EmbreeScene> embree;
    EXPECT_EQ(EmbreeScene::create(scene, 1, &embree, exclusion), KernelStatus::kOk);
    return embree;
}

constexpr Exclusion kExclusions[] = {Exclusion::kAuto, Exclusion::kFilter};

TEST(KernelEmbreeDeviceTest, UsesANativePacketWidth) {
    const auto embree = make_scene({});
    EXPECT_TRUE(embree->packet_width() == 4 || embree->packet_width() == 8 ||
                embree->packet_width() == 16)
        << embree->packet_width();
    EXPECT_EQ(embree->first_error(), KernelStatus::kOk);
}

// Masks for up to 32 geometries, the occlusion filter beyond (or when asked).
TEST(KernelEmbreeDeviceTest, ChoosesTheExclusionMethod) {
    OccluderScene scene;
    for (int i = 0; i < 32; ++i)
        scene.boxes.push_back(make_box({3.0 * i, 0, 0}, {1, 1, 1}));
    EXPECT_TRUE(make_scene(scene)->excludes_by_mask());
    EXPECT_FALSE(make_scene(scene, Exclusion::kFilter)->excludes_by_mask());
    scene.meshes.push_back(kernel_testing::box_mesh(make_box({0, 5, 0}, {1, 1, 1})));
    EXPECT_FALSE(make_scene(scene)->excludes_by_mask());
}

// A cube [2, 4] x [-1, 1]^2 (geometry 0) and a mesh plate at x = 6 (geometry 1).
TEST(KernelEmbreeDeviceTest, OccludesAndExcludesByHand) {
    OccluderScene scene;
    scene.boxes = {make_box({3, 0, 0}, {2, 2, 2})};
    scene.meshes = {kernel_testing::box_mesh(make_box({6, 0, 0}, {0.1, 2, 2}))};
    Rays rays;
    rays.add({5, 0, 0}, -1);       // through the cube
    rays.add({5, 0, 0}, 0);        // through it, but it is excluded
    rays.add({2, 0, 0}, -1);       // ends on its face: the clearance keeps it clear
    rays.add({5, 3, 0}, -1);       // beside it
    rays.add({8, 0.5, 0}, 0);      // cube excluded, the plate still blocks
    rays.add({8, 0.5, 0}, 1);      // plate excluded, the cube still blocks
    rays.add({0.0001, 0, 0}, -1);  // shorter than 2 * clearance: empty
    const std::vector<std::uint8_t> expected = {1, 0, 0, 0, 1, 1, 0};
    for (Exclusion exclusion : kExclusions) {
        const auto embree = make_scene(scene, exclusion);
        for (RayMode mode : {RayMode::kPackets, RayMode::kSingle}) {
            std::vector<std::uint8_t> occluded(rays.x.size(), 9);
            embree->occluded(rays.batch(Eigen::Vector3d::Zero()), 1e-4, mode,
                             occluded.data());
            EXPECT_EQ(occluded, expected);
        }
    }
}

// Packets (every tail width from 1 to 40 rays), single rays, mask and filter exclusion
// agree with each other and with the exact reference, but for rays grazing within 1e-6 m.
TEST(KernelEmbreeDeviceTest, PacketsMatchSinglesAndReference) {
    std::mt19937 rng(5);
    const OccluderScene scene = kernel_testing::random_box_scene(rng, 20);
    const auto masked = make_scene(scene);
    const auto filtered = make_scene(scene, Exclusion::kFilter);
    const reference::SegmentOccluders exact(scene);
    std::uniform_real_distribution<double> coord(0.0, 10.0);
    std::uniform_int_distribution<std::int32_t> geometry(-1, 19);
    int rays_total = 0;
    for (int count = 1; count <= 40; ++count) {
        const Eigen::Vector3d origin(coord(rng), coord(rng), 0.3 * coord(rng));
        Rays rays;
        for (int i = 0; i < count; ++i) {
            rays.add({coord(rng), coord(rng), 0.3 * coord(rng)}, geometry(rng));
        }
        std::vector<std::uint8_t> packets(count), singles(count), filter(count);
        masked->occluded(rays.batch(origin), 1e-4, RayMode::kPackets, packets.data());
        masked->occluded(rays.batch(origin), 1e-4, RayMode::kSingle, singles.data());
        filtered->occluded(rays.batch(origin), 1e-4, RayMode::kPackets, filter.data());
        for (int i = 0; i < count; ++i) {
            const Eigen::Vector3d end(rays.x[i], rays.y[i], rays.z[i]);
            const bool reference = exact.is_occluded(origin, end, rays.excluded[i], 1e-4);
            if (packets[i] != singles[i] || packets[i] != filter[i] ||
                (packets[i] != 0) != reference) {
                EXPECT_LT(exact.boundary_distance(origin, end, rays.excluded[i], 1e-4),
                          1e-6);
            }
        }
        rays_total += count;
    }
    EXPECT_EQ(rays_total, 820);
}

}  // namespace
}  // namespace deltaseek::kernels::cpu
