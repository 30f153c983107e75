// Embree kernel against the exact scalar backend on seeded random scenes (Pinocchio's
// habit: one implementation checks the other).
#include "deltaseek/kernels/occlusion_kernel.h"

#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "cpu/embree_device.h"
#include "cpu/sample_culling.h"
#include "kernel_test_scenes.h"
#include "reference/segment_occluders.h"

namespace deltaseek::kernels {
namespace {

// Float BVH and exact double may decide differently only for a segment that passes
// within this distance of an edge, or ends this close to a surface.
constexpr double kGrazingDistance = 1e-6;
constexpr double kClearance = 1e-4;

struct Tally {
    std::int64_t rays = 0;
    std::int64_t disagreements = 0;     // Embree packets vs exact
    std::int64_t packet_vs_single = 0;  // Embree packets vs rtcOccluded1 or filter
    std::int64_t unexplained = 0;       // any of the above not grazing
};

CountMatrix api_counts(const OccluderScene& scene, Backend backend,
                       const std::vector<TargetSamples>& targets,
                       const std::vector<Eigen::Isometry3d>& poses) {
    std::unique_ptr<OcclusionKernel> kernel;
    KernelOptions options;
    options.backend = backend;
    options.threads = 2;
    EXPECT_EQ(OcclusionKernel::create(scene, options, &kernel), KernelStatus::kOk);
    CountMatrix counts;
    EXPECT_EQ(kernel->count_visible(targets, poses, CameraModel{}, &counts),
              KernelStatus::kOk);
    return counts;
}

// Traces every survivor ray four ways (packets, single rays, packets with the filter
// instead of masks, exact) and returns, per (target, pose), how many
// rays disagreed between Embree and the exact test (all of which must graze).
Eigen::MatrixXi crosscheck_rays(const OccluderScene& scene,
                                const std::vector<TargetSamples>& targets,
                                const std::vector<Eigen::Isometry3d>& poses,
                                Tally* tally) {
    std::unique_ptr<cpu::EmbreeScene> embree, filtered;
    EXPECT_EQ(cpu::EmbreeScene::create(scene, 1, &embree), KernelStatus::kOk);
    EXPECT_EQ(cpu::EmbreeScene::create(scene, 1, &filtered, cpu::Exclusion::kFilter),
              KernelStatus::kOk);
    const reference::SegmentOccluders exact(scene);
    const cpu::PreparedTargets prepared = cpu::prepare_targets(targets);
    cpu::Survivors survivors;
    survivors.reserve(prepared);
    std::vector<std::uint8_t> packets(survivors.x.size());
    std::vector<std::uint8_t> singles(survivors.x.size());
    std::vector<std::uint8_t> filter(survivors.x.size());
    cpu::CullCounters counters;
    Eigen::MatrixXi tolerated =
        Eigen::MatrixXi::Zero(static_cast<Eigen::Index>(targets.size()),
                              static_cast<Eigen::Index>(poses.size()));
    for (std::size_t p = 0; p < poses.size(); ++p) {
        const Eigen::Vector3d origin = poses[p].translation();
        cpu::cull_camera(prepared, cpu::make_frustum(poses[p], CameraModel{}), &survivors,
                         &counters);
        cpu::SegmentBatch batch;
        batch.origin = origin;
        batch.x = survivors.x.data();
        batch.y = survivors.y.data();
        batch.z = survivors.z.data();
        batch.excluded = survivors.excluded.data();
        batch.count = survivors.count;
        embree->occluded(batch, kClearance, cpu::RayMode::kPackets, packets.data());
        embree->occluded(batch, kClearance, cpu::RayMode::kSingle, singles.data());
        filtered->occluded(batch, kClearance, cpu::RayMode::kPackets, filter.data());
        for (std::int32_t i = 0; i < survivors.count; ++i) {
            const Eigen::Vector3d end(survivors.x[i], survivors.y[i], survivors.z[i]);
            const bool reference =
                exact.is_occluded(origin, end, survivors.excluded[i], kClearance);
            ++tally->rays;
            const bool differs = (packets[i] != 0) != reference;
            const bool single_differs =
                packets[i] != singles[i] || packets[i] != filter[i];
            if (!differs && !single_differs) continue;
            const double distance =
                exact.boundary_distance(origin, end, survivors.excluded[i], kClearance);
            tally->disagreements += differs ? 1 : 0;
            tally->packet_vs_single += single_differs ? 1 : 0;
            if (distance >= kGrazingDistance) {
                ++tally->unexplained;
                ADD_FAILURE() << "pose " << p << " target " << survivors.target[i]
                              << ": embree " << int(packets[i]) << ", single "
                              << int(singles[i]) << ", filter " << int(filter[i])
                              << ", exact " << reference << ", boundary distance "
                              << distance << " m";
            }
            if (differs) ++tolerated(survivors.target[i], static_cast<Eigen::Index>(p));
        }
    }
    EXPECT_EQ(embree->first_error(), KernelStatus::kOk) << embree->first_error_message();
    return tolerated;
}

// docs/model.md §5: 20 boxes with random rotation, 54 samples each, random poses.
TEST(OcclusionKernelCrossCheckTest, EmbreeMatchesScalarOnRandomBoxScenes) {
    Tally tally;
    std::int64_t pairs = 0;
    std::int64_t visible = 0;
    for (unsigned seed = 1; seed <= 6; ++seed) {
        std::mt19937 rng(seed);
        const OccluderScene scene = kernel_testing::random_box_scene(rng, 20);
        const std::vector<TargetSamples> targets = kernel_testing::box_targets(scene);
        std::vector<Eigen::Isometry3d> poses = kernel_testing::random_poses(rng, 200);
        for (const Eigen::Isometry3d& pose :
             kernel_testing::aimed_poses(rng, 1000, scene)) {
            poses.push_back(pose);
        }

        const CountMatrix embree = api_counts(scene, Backend::kEmbree, targets, poses);
        const CountMatrix scalar = api_counts(scene, Backend::kScalar, targets, poses);
        const Eigen::MatrixXi tolerated = crosscheck_rays(scene, targets, poses, &tally);
        for (Eigen::Index t = 0; t < embree.rows(); ++t) {
            for (Eigen::Index p = 0; p < embree.cols(); ++p) {
                EXPECT_LE(std::abs(embree(t, p) - scalar(t, p)), tolerated(t, p))
                    << "seed " << seed << " target " << t << " pose " << p;
            }
        }
        pairs += embree.size();
        visible += scalar.sum();
    }
    std::printf(
        "cross-check: %lld pairs, %lld rays, %lld visible, %lld Embree/exact and "
        "%lld packet/single/filter disagreements (all grazing within 1e-6 m: %s)\n",
        static_cast<long long>(pairs), static_cast<long long>(tally.rays),
        static_cast<long long>(visible), static_cast<long long>(tally.disagreements),
        static_cast<long long>(tally.packet_vs_single),
        tally.unexplained == 0 ? "yes" : "no");
    EXPECT_GE(tally.rays, 100000);
    EXPECT_EQ(tally.unexplained, 0);
    EXPECT_LT(tally.disagreements * 100000, tally.rays);  // fewer than 1 in 1e5
    EXPECT_LT(tally.packet_vs_single * 100000, tally.rays);
}

// The same random boxes given as triangle meshes (ids preserved: no boxes, mesh i is
// geometry i) count as the boxes do, in both backends, from cameras outside every box
// (a mesh is a surface, a box a solid: from inside a box they rightly differ).
TEST(OcclusionKernelCrossCheckTest, MeshScenesMatchBoxScenes) {
    std::mt19937 rng(11);
    const OccluderScene boxes = kernel_testing::random_box_scene(rng, 20);
    OccluderScene meshes;
    for (const OrientedBox& box : boxes.boxes)
        meshes.meshes.push_back(kernel_testing::box_mesh(box));
    const std::vector<TargetSamples> targets = kernel_testing::box_targets(boxes);
    std::vector<Eigen::Isometry3d> poses;
    for (const Eigen::Isometry3d& pose : kernel_testing::random_poses(rng, 600)) {
        if (!kernel_testing::is_inside_any_box(boxes, pose.translation(), 1e-3)) {
            poses.push_back(pose);
        }
    }
    ASSERT_GT(poses.size(), 400u);
    for (Backend backend : {Backend::kEmbree, Backend::kScalar}) {
        const CountMatrix a = api_counts(boxes, backend, targets, poses);
        const CountMatrix b = api_counts(meshes, backend, targets, poses);
        // Float vertices and another triangulation: only grazing rays may move.
        const std::int64_t moved = (a - b).cwiseAbs().sum();
        EXPECT_LE(moved * 100000, std::max<std::int64_t>(a.sum(), 1))
            << "moved " << moved;
        EXPECT_GT(a.sum(), 1000);
    }
}

}  // namespace
}  // namespace deltaseek::kernels
