// Visibility kernel benchmarks on a Hall-B-like workload: 21 boxes x 54 samples seen
// from 1,440 camera poses (1.63 M candidate samples per call).
//
//   HallB/FullWorkload   count_visible, Embree and the scalar baseline, 1 and 2 threads
//   HallB/Cull           incidence + frustum culling alone: ns per candidate sample
//   HallB/Rays           the survivors' rays: packets vs a plain rtcOccluded1 loop
//   HallB/BvhBuild       device + scene build and commit
#include <omp.h>

#include <array>
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include <benchmark/benchmark.h>

#include "cpu/embree_device.h"
#include "cpu/sample_culling.h"
#include "deltaseek/kernels/occlusion_kernel.h"

namespace deltaseek::kernels {
namespace {

struct BoxRow {
    double x, y, z, sx, sy, sz, yaw;
};

// Hall B: the 14 elements of
// ../shared/reference/deltaseek/ros2_ws/src/deltaseek_gazebo/config/benchmarks/
// hall_b_ablation_nominal.yaml, then the 7 `unexpected` elements of
// hall_b_ablation_deviations.yaml (the 8th change, I1, displaces a window). Centre and
// full size in metres, yaw in radians (all rolls and pitches are zero).
constexpr int kNominalBoxes = 14;
constexpr std::array<BoxRow, 21> kHallB = {{
    {8.891095, 6.334841, 1.0287, 1.9812, 0.174625, 2.0574, 3.127303498},  // door
    {2.796055, 0.104399, 1.275, 12.510271, 0.2032, 2.55, -1.586517708},   // wall W
    {9.968354, -0.003231, 1.275, 12.520544, 0.2032, 2.55, -1.586517708},  // wall E
    {6.491373, 6.369133, 1.275, 7.585712, 0.123825, 2.55, 3.127303498},   // partition N
    {5.176841, -6.049325, 1.275, 2.48285, 0.3048, 2.55, 3.141592654},     // wall S1
    {8.653188, -6.097364, 1.275, 2.2098, 0.3048, 2.55, 3.125871272},      // wall S2
    {6.301211, -6.308232, 1.275, 7.604241, 0.2032, 2.55, -0.015721382},   // wall S
    {3.407035, -6.262728, 1.33985, 0.6096, 0.2032, 1.3716, 3.125871272},  // window
    {6.972898, -6.318793, 1.33985, 0.6096, 0.2032, 1.3716, 3.125871272},  // window
    {6.4, -0.025, -0.0762, 7.4, 13.05, 0.1524, 0.0},                      // slab
    {6.366227, 0.062508, 2.466975, 7.197574, 12.589517, 0.05715, 0.0},    // ceiling
    {6.4, 1.899848, 2.466975, 7.4, 9.200305, 0.05715, 0.0},               // ceiling
    {9.4, 1.0, 1.125, 0.6, 2.4, 2.25, -0.0157},                           // rack A
    {4.2, 5.6, 1.125, 1.8, 0.6, 2.25, -0.0157},                           // cabinet B
    {5.20, -1.80, 0.80, 1.20, 0.90, 1.60, 0.30},                          // T1
    {8.30, -3.60, 0.70, 1.00, 0.80, 1.40, -0.20},                         // T2
    {9.40, 1.00, 2.33, 0.50, 0.45, 0.16, 0.35},                           // H1
    {4.20, 5.60, 2.335, 0.45, 0.40, 0.17, -0.42},                         // H2
    {7.80, -5.28, 0.65, 1.10, 0.05, 1.30, 1.5551},                        // I2
    {5.20, -2.85, 0.225, 0.50, 0.50, 0.45, -0.31},                        // O1
    {9.40, 2.75, 0.475, 0.55, 0.55, 0.95, 0.0},                           // O2
}};

Eigen::Matrix3d yaw_rotation(double yaw) {
    return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

// docs/model.md §5.1: 3 x 3 samples at (-2/3, 0, 2/3) of the half extents per face.
TargetSamples box_samples(const OrientedBox& box, int excluded_geometry) {
    constexpr std::array<double, 3> kGrid = {-2.0 / 3.0, 0.0, 2.0 / 3.0};
    TargetSamples samples;
    samples.excluded_geometry = excluded_geometry;
    for (int axis = 0; axis < 3; ++axis) {
        for (double side : {-1.0, 1.0}) {
            Eigen::Vector3d normal = Eigen::Vector3d::Zero();
            normal[axis] = side;
            for (double a : kGrid) {
                for (double b : kGrid) {
                    Eigen::Vector3d local = normal.cwiseProduct(box.half_extents);
                    local[(axis + 1) % 3] = a * box.half_extents[(axis + 1) % 3];
                    local[(axis + 2) % 3] = b * box.half_extents[(axis + 2) % 3];
                    samples.points.push_back(box.center + box.rotation * local);
                    samples.normals.push_back(box.rotation * normal);
                }
            }
        }
    }
    return samples;
}

Eigen::Isometry3d pose_from(const Eigen::Vector3d& xyz, double roll, double pitch,
                            double yaw) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                        .toRotationMatrix();
    pose.translation() = xyz;
    return pose;
}

struct Workload {
    OccluderScene scene;
    std::vector<TargetSamples> targets;
    std::vector<Eigen::Isometry3d> cameras;
    std::int64_t candidate_samples = 0;
};

// docs/model.md §4, simplified: the 1 m grid from the nominal centres' minimum - 1 m,
// inside the room x in [2.9, 9.9], y in [-6.2, 6.3], minus points inside a blocking
// element's footprint grown by the robot's radius; 4 yaws. Per base pose, one
// chassis-like camera (0.417526 m, pitched down 0.17 rad) and five wrist-like ones at 0.6
// .. 1.0 m looking sideways (three straight, two panned by +-1.2 rad), rolled a quarter
// turn.
Workload make_hall_b() {
    Workload w;
    for (std::size_t i = 0; i < kHallB.size(); ++i) {
        const BoxRow& r = kHallB[i];
        OrientedBox box;
        box.center = {r.x, r.y, r.z};
        box.rotation = yaw_rotation(r.yaw);
        box.half_extents = 0.5 * Eigen::Vector3d(r.sx, r.sy, r.sz);
        w.scene.boxes.push_back(box);
        w.targets.push_back(box_samples(box, static_cast<int>(i)));
    }
    double min_x = 1e9, min_y = 1e9;
    for (int i = 0; i < kNominalBoxes; ++i) {
        min_x = std::min(min_x, kHallB[i].x);
        min_y = std::min(min_y, kHallB[i].y);
    }
    const double kInflation = std::hypot(0.495, 0.349);  // the robot's radius
    std::vector<Eigen::Vector2d> positions;
    for (double x = min_x - 1.0; x <= 9.9; x += 1.0) {
        for (double y = min_y - 1.0; y <= 6.3; y += 1.0) {
            if (x < 2.9 || y < -6.2) continue;
            bool blocked = false;
            for (int i = 0; i < kNominalBoxes; ++i) {
                const BoxRow& r = kHallB[i];
                if (r.z + 0.5 * r.sz <= 0.2 || r.z - 0.5 * r.sz >= 1.0) continue;
                const Eigen::Vector2d local =
                    Eigen::Rotation2Dd(-r.yaw) * Eigen::Vector2d(x - r.x, y - r.y);
                blocked = blocked || (std::abs(local.x()) <= 0.5 * r.sx + kInflation &&
                                      std::abs(local.y()) <= 0.5 * r.sy + kInflation);
            }
            if (!blocked) positions.emplace_back(x, y);
        }
    }
    const double half_pi = std::numbers::pi / 2;
    for (const Eigen::Vector2d& xy : positions) {
        for (double base_yaw : {0.0, half_pi, std::numbers::pi, -half_pi}) {
            const Eigen::Isometry3d world_from_base =
                pose_from({xy.x(), xy.y(), 0.0}, 0.0, 0.0, base_yaw);
            w.cameras.push_back(world_from_base *
                                pose_from({0.46, 0, 0.417526}, 0, 0.17, 0));
            const std::array<double, 5> heights = {0.6, 0.7, 0.8, 0.9, 1.0};
            const std::array<double, 5> pans = {0.0, 0.0, 0.0, 1.2, -1.2};
            for (int k = 0; k < 5; ++k) {
                w.cameras.push_back(world_from_base * pose_from({0.25, 0.01, heights[k]},
                                                                half_pi, 0,
                                                                half_pi + pans[k]));
            }
        }
    }
    w.candidate_samples = static_cast<std::int64_t>(w.cameras.size()) *
                          static_cast<std::int64_t>(w.targets.size()) * 54;
    return w;
}

const Workload& hall_b() {
    static const Workload workload = make_hall_b();
    return workload;
}

std::unique_ptr<OcclusionKernel> make_kernel(Backend backend, int threads) {
    std::unique_ptr<OcclusionKernel> kernel;
    KernelOptions options;
    options.backend = backend;
    options.threads = threads;
    if (OcclusionKernel::create(hall_b().scene, options, &kernel) != KernelStatus::kOk) {
        return nullptr;
    }
    return kernel;
}

// Range 0: backend (0 Embree, 1 scalar); range 1: threads.
class HallB : public benchmark::Fixture {
  public:
    void SetUp(const benchmark::State& state) override {
        const Backend backend = state.range(0) == 0 ? Backend::kEmbree : Backend::kScalar;
        kernel_ = make_kernel(backend, static_cast<int>(state.range(1)));
        if (kernel_) run();  // warm-up
    }
    void TearDown(const benchmark::State&) override { kernel_.reset(); }

  protected:
    bool run() {
        return kernel_->count_visible(hall_b().targets, hall_b().cameras, CameraModel{},
                                      &counts_, &stats_) == KernelStatus::kOk;
    }
    std::unique_ptr<OcclusionKernel> kernel_;
    CountMatrix counts_;
    KernelStats stats_;
};

BENCHMARK_DEFINE_F(HallB, FullWorkload)(benchmark::State& state) {
    if (!kernel_) {
        state.SkipWithError("kernel creation failed");
        return;
    }
    for (auto _ : state) {
        if (!run()) state.SkipWithError("count_visible failed");
        benchmark::DoNotOptimize(counts_.data());
    }
    const Workload& w = hall_b();
    state.SetItemsProcessed(state.iterations() * w.candidate_samples);
    state.counters["poses"] = static_cast<double>(w.cameras.size());
    state.counters["survive_pct"] = 100.0 *
                                    static_cast<double>(stats_.surviving_samples) /
                                    static_cast<double>(w.candidate_samples);
    state.counters["rays_per_pose"] =
        static_cast<double>(stats_.rays) / static_cast<double>(w.cameras.size());
    state.counters["rejected_pct"] =
        100.0 * static_cast<double>(stats_.rejected_targets) /
        static_cast<double>(w.cameras.size() * w.targets.size());
    state.counters["visible"] = static_cast<double>(counts_.sum());
}
BENCHMARK_REGISTER_F(HallB, FullWorkload)
    ->ArgNames({"scalar", "threads"})
    ->ArgsProduct({{0, 1}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Culling alone, as count_visible does it (target preparation included), with one
// camera's survivors per thread reused across cameras.
void cull_all(int threads, std::vector<cpu::Survivors>* scratch,
              std::int64_t* survivors) {
    const Workload& w = hall_b();
    const cpu::PreparedTargets prepared = cpu::prepare_targets(w.targets);
    const auto cameras = static_cast<std::int64_t>(w.cameras.size());
    std::int64_t kept = 0;
#pragma omp parallel num_threads(threads) reduction(+ : kept)
    {
        cpu::Survivors& s = (*scratch)[omp_get_thread_num()];
        cpu::CullCounters counters;
#pragma omp for schedule(dynamic, 16) nowait
        for (std::int64_t p = 0; p < cameras; ++p) {
            cpu::cull_camera(prepared, cpu::make_frustum(w.cameras[p], CameraModel{}), &s,
                             &counters);
        }
        kept += counters.surviving_samples;
    }
    *survivors = kept;
}

void BM_Cull(benchmark::State& state) {
    const int threads = static_cast<int>(state.range(0));
    const Workload& w = hall_b();
    const cpu::PreparedTargets prepared = cpu::prepare_targets(w.targets);
    std::vector<cpu::Survivors> scratch(threads);
    for (cpu::Survivors& s : scratch) s.reserve(prepared);
    std::int64_t survivors = 0;
    cull_all(threads, &scratch, &survivors);  // warm-up
    for (auto _ : state) {
        cull_all(threads, &scratch, &survivors);
        benchmark::DoNotOptimize(survivors);
    }
    state.SetItemsProcessed(state.iterations() * w.candidate_samples);
    state.counters["ns_per_sample"] = benchmark::Counter(
        static_cast<double>(w.candidate_samples) * 1e-9,
        benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
    state.counters["survivors"] = static_cast<double>(survivors);
}
BENCHMARK(BM_Cull)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

// The survivors of every camera, traced as packets or as a plain rtcOccluded1 loop: the
// very same rays either way.
struct SurvivorRays {
    std::vector<Eigen::Vector3d> origins;
    std::vector<std::vector<double>> x, y, z;
    std::vector<std::vector<std::int32_t>> excluded;
    std::int64_t rays = 0;
};

const SurvivorRays& survivor_rays() {
    static const SurvivorRays rays = [] {
        SurvivorRays r;
        const Workload& w = hall_b();
        const cpu::PreparedTargets prepared = cpu::prepare_targets(w.targets);
        cpu::Survivors s;
        s.reserve(prepared);
        cpu::CullCounters counters;
        for (const Eigen::Isometry3d& camera : w.cameras) {
            cpu::cull_camera(prepared, cpu::make_frustum(camera, CameraModel{}), &s,
                             &counters);
            r.origins.push_back(camera.translation());
            r.x.emplace_back(s.x.begin(), s.x.begin() + s.count);
            r.y.emplace_back(s.y.begin(), s.y.begin() + s.count);
            r.z.emplace_back(s.z.begin(), s.z.begin() + s.count);
            r.excluded.emplace_back(s.excluded.begin(), s.excluded.begin() + s.count);
            r.rays += s.count;
        }
        return r;
    }();
    return rays;
}

std::int64_t trace_all(const cpu::EmbreeScene& embree, cpu::RayMode mode, int threads,
                       std::vector<std::vector<std::uint8_t>>* occluded) {
    const SurvivorRays& r = survivor_rays();
    const auto cameras = static_cast<std::int64_t>(r.origins.size());
    std::int64_t blocked = 0;
#pragma omp parallel for num_threads(threads) schedule(dynamic, 16) reduction(+ : blocked)
    for (std::int64_t p = 0; p < cameras; ++p) {
        cpu::SegmentBatch batch;
        batch.origin = r.origins[p];
        batch.x = r.x[p].data();
        batch.y = r.y[p].data();
        batch.z = r.z[p].data();
        batch.excluded = r.excluded[p].data();
        batch.count = static_cast<std::int32_t>(r.x[p].size());
        std::uint8_t* out = (*occluded)[p].data();
        embree.occluded(batch, 1e-4, mode, out);
        for (std::int32_t i = 0; i < batch.count; ++i) blocked += out[i];
    }
    return blocked;
}

// Range 0: 0 packets, 1 single rays; range 1: 0 exclusion by ray masks (what the kernel
// uses here, 21 geometries), 1 by occlusion filter (what it uses past 32); range 2:
// threads.
void BM_Rays(benchmark::State& state) {
    const cpu::RayMode mode =
        state.range(0) == 0 ? cpu::RayMode::kPackets : cpu::RayMode::kSingle;
    const cpu::Exclusion exclusion =
        state.range(1) == 0 ? cpu::Exclusion::kAuto : cpu::Exclusion::kFilter;
    const int threads = static_cast<int>(state.range(2));
    std::unique_ptr<cpu::EmbreeScene> embree;
    if (cpu::EmbreeScene::create(hall_b().scene, threads, &embree, exclusion) !=
        KernelStatus::kOk) {
        state.SkipWithError("Embree scene creation failed");
        return;
    }
    const SurvivorRays& r = survivor_rays();
    std::vector<std::vector<std::uint8_t>> occluded;
    for (const auto& x : r.x) occluded.emplace_back(x.size());
    std::int64_t blocked = trace_all(*embree, mode, threads, &occluded);  // warm-up
    for (auto _ : state) {
        blocked = trace_all(*embree, mode, threads, &occluded);
        benchmark::DoNotOptimize(blocked);
    }
    state.SetItemsProcessed(state.iterations() * r.rays);
    state.counters["rays"] = static_cast<double>(r.rays);
    state.counters["occluded"] = static_cast<double>(blocked);
    state.counters["packet_width"] =
        mode == cpu::RayMode::kPackets ? embree->packet_width() : 1;
}
BENCHMARK(BM_Rays)
    ->ArgNames({"single", "filter", "threads"})
    ->ArgsProduct({{0, 1}, {0, 1}, {1, 2}})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

void BM_BvhBuild(benchmark::State& state) {
    const int threads = static_cast<int>(state.range(0));
    std::unique_ptr<OcclusionKernel> kernel =
        make_kernel(Backend::kEmbree, threads);  // warm-up
    for (auto _ : state) {
        kernel = make_kernel(Backend::kEmbree, threads);
        benchmark::DoNotOptimize(kernel.get());
    }
    state.SetItemsProcessed(state.iterations() * 12 *
                            static_cast<std::int64_t>(kHallB.size()));
}
BENCHMARK(BM_BvhBuild)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

}  // namespace
}  // namespace deltaseek::kernels

BENCHMARK_MAIN();
