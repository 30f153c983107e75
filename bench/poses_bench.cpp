// Candidate-pose generation and forward kinematics, ns per pose.
// Run: build/release/bench/poses_bench
#include <benchmark/benchmark.h>

#include <deltaseek/deltaseek.h>

namespace {

using namespace deltaseek;

class HallB : public benchmark::Fixture {
  public:
    void SetUp(const benchmark::State&) override {
        if (!robot_.postures.empty()) return;
        scene_ = load_scene_folder(default_scene_dir());
        robot_ = load_robot(default_robot_path());
        // Dense grid: 0.05 m and 8 yaws give about 0.93e6 wrist poses in Hall B.
        options_.spacing = 0.05;
        options_.yaws = 8;
        options_.room = scene_.defaults.room;
        candidates_ = generate_candidates(scene_.nominal, options_);
        benchmark::DoNotOptimize(wrist_poses(candidates_, robot_));  // warm-up
    }

  protected:
    SceneBundle scene_;
    Robot robot_;
    CandidateOptions options_;
    CandidateSet candidates_;
};

// The whole pipeline: grid, footprint filter, yaws, and every wrist camera pose.
BENCHMARK_F(HallB, GenerateWristPoses)(benchmark::State& state) {
    std::size_t poses = 0;
    for (auto _ : state) {
        const CandidateSet set = generate_candidates(scene_.nominal, options_);
        const auto wrist = wrist_poses(set, robot_);
        poses = wrist.size();
        benchmark::DoNotOptimize(wrist.data());
    }
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * poses));
    state.counters["poses"] = static_cast<double>(poses);
}

// Full DH chain per pose (no caching of the posture): base * mount * chain(q) * tool.
BENCHMARK_F(HallB, ForwardKinematicsPerPose)(benchmark::State& state) {
    const std::size_t n = candidates_.base_pose_count() * robot_.postures.size();
    for (auto _ : state) {
        double z = 0.0;
        for (std::int64_t b = 0; b < candidates_.base_pose_count(); ++b) {
            const BasePose base = candidates_.base_pose(b);
            for (int k = 0; k < static_cast<int>(robot_.postures.size()); ++k) {
                z += world_from_camera(base, robot_, Sensor::kWrist, k).translation().z();
            }
        }
        benchmark::DoNotOptimize(z);
    }
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * n));
    state.counters["poses"] = static_cast<double>(n);
}

BENCHMARK_REGISTER_F(HallB, GenerateWristPoses)->Unit(benchmark::kMillisecond);
BENCHMARK_REGISTER_F(HallB, ForwardKinematicsPerPose)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
