#include "deltaseek/replay.h"

#include <filesystem>
#include <random>

#include <gtest/gtest.h>

#include "deltaseek/candidate_poses.h"
#include "deltaseek/error.h"
#include "deltaseek/occupancy_grid.h"
#include "deltaseek/sensor_poses.h"
#include "deltaseek/study.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

DetectionRecord detected_at(const std::string& id, std::optional<int> viewpoint) {
    DetectionRecord r;
    r.id = id;
    r.detected = viewpoint.has_value();
    r.first_viewpoint = viewpoint;
    return r;
}

// reference-pipeline §10, test_evaluate: a@0, b@3, c undetected over d = [0,4,8,12].
TEST(Replay, SummarizeAsTheReferenceTest) {
    const std::vector<DetectionRecord> records{detected_at("a", 0), detected_at("b", 3),
                                               detected_at("c", std::nullopt)};
    const std::vector<double> d{0.0, 4.0, 8.0, 12.0};
    const std::vector<double> budgets{0.5, 1.0};
    const ReplaySummary s = summarize(records, d, budgets);
    EXPECT_EQ(s.deviation_count, 3);
    EXPECT_EQ(s.detected_count, 2);
    EXPECT_DOUBLE_EQ(s.detection_rate, 0.666667);  // round(2 / 3, 6)
    EXPECT_EQ(s.viewpoint_count, 4);
    EXPECT_DOUBLE_EQ(s.total_traversal_distance, 12.0);
    ASSERT_EQ(s.at_budget.size(), 2u);
    EXPECT_EQ(s.at_budget[0].key, "50%");
    EXPECT_DOUBLE_EQ(s.at_budget[0].distance, 6.0);
    EXPECT_EQ(s.at_budget[0].detections, 1);
    EXPECT_DOUBLE_EQ(s.at_budget[0].detection_rate, 0.333333);
    EXPECT_EQ(s.at_budget[1].key, "100%");
    EXPECT_EQ(s.at_budget[1].detections, 2);
    ASSERT_EQ(s.budget_curve.size(), 4u);
    const int expected[] = {1, 1, 1, 2};
    for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(s.budget_curve[i].viewpoint_index, i);
        EXPECT_DOUBLE_EQ(s.budget_curve[i].distance, d[i]);
        EXPECT_EQ(s.budget_curve[i].detections, expected[i]) << i;
    }
}

TEST(Replay, BudgetKeysAndTheToleranceAtTheLimit) {
    // int(b * 100) truncates as Python's int(): 0.29 * 100 = 28.999999999999996.
    const std::vector<double> budgets{0.25, 0.29, 1.0 / 3.0};
    const std::vector<DetectionRecord> records{detected_at("a", 1)};
    // Detected at 1.0 m of 3.0 m: within 1/3 of the total only through the 1e-9.
    const ReplaySummary s = summarize(records, {0.0, 1.0 + 5e-10, 3.0}, budgets);
    EXPECT_EQ(s.at_budget[0].key, "25%");
    EXPECT_EQ(s.at_budget[1].key, "28%");
    EXPECT_EQ(s.at_budget[2].key, "33%");
    EXPECT_EQ(s.at_budget[0].detections, 0);
    EXPECT_EQ(s.at_budget[2].detections, 1);  // round(1 + 5e-10, 6) = 1 <= 1 + 1e-9
    EXPECT_THROW(summarize({detected_at("x", 5)}, {0.0}, budgets), std::invalid_argument);
    const ReplaySummary none = summarize({}, {0.0}, budgets);
    EXPECT_EQ(none.detection_rate, 0.0);
}

// reference-pipeline §10: bases (0,0,0), (3,4,0), (3,4,9) give 0, 5, 5.
TEST(Replay, CumulativeDistanceIgnoresHeight) {
    const std::vector<Eigen::Vector3d> bases{{0, 0, 0}, {3, 4, 0}, {3, 4, 9}};
    EXPECT_EQ(cumulative_distance(bases), (std::vector<double>{0.0, 5.0, 5.0}));
}

// A hand-made scene: a crate moved from (0, 3) to (0, -3), an unexpected box at (3, 0),
// a post far away so the grid covers the origin.
SceneBundle small_scene() {
    const std::string manifest = test::write_temp_file(
        "replay_small_nominal.yaml",
        "schema_version: 1\nelements:\n"
        "  - {id: crate, pose: {xyz: [0, 3, 0.5]}, geometry: {type: box, size: [1, 1, "
        "1]}}\n"
        "  - {id: post, pose: {xyz: [0, -7, 1]}, geometry: {type: box, size: [0.2, 0.2, "
        "2]}}\n");
    const std::string scenario = test::write_temp_file(
        "replay_small_changes.yaml",
        "scenario: {id: small}\ndeviations:\n"
        "  - {id: u, type: unexpected, class: trivial, element: {id: box, pose: {xyz: "
        "[3, "
        "0, 0.5]}, geometry: {type: box, size: [1, 1, 1]}}}\n"
        "  - {id: d, type: displaced, target: crate, translation: [0, -6, 0]}\n");
    return load_scene_files(manifest, scenario);
}

TrajectoryCamera looking(Sensor sensor, const Eigen::Vector3d& at, double yaw) {
    return {sensor, isometry_from_pose({at, {0.0, 0.0, yaw}})};
}

constexpr double kPi = 3.14159265358979323846;

Trajectory small_trajectory() {
    Trajectory t;
    t.id = "small";
    // 0: looks at -x, nothing there. 1: looks at +y, the crate's old place.
    t.viewpoints.push_back(
        viewpoint_at({0, 0}, 0, {looking(Sensor::kWrist, {0, 0, 0.5}, kPi)}));
    t.viewpoints.push_back(
        viewpoint_at({0, 0}, 0, {looking(Sensor::kWrist, {0, 0, 0.5}, kPi / 2)}));
    // 2: one metre on; the wrist looks at the crate's new place, the chassis at the box.
    t.viewpoints.push_back(viewpoint_at({1, 0}, 0,
                                        {looking(Sensor::kWrist, {1, 0, 0.5}, -kPi / 2),
                                         looking(Sensor::kChassis, {1, 0, 0.5}, 0.0)}));
    return t;
}

TEST(Replay, DetectsByHand) {
    const SceneBundle bundle = small_scene();
    ReplayOptions options;
    options.distance = TravelModel::kEuclidean;
    const ReplayResult r = evaluate_trajectory(bundle, small_trajectory(), options);
    EXPECT_EQ(r.scenario_id, "small");
    EXPECT_EQ(r.trajectory_id, "small");
    EXPECT_EQ(r.distances, (std::vector<double>{0.0, 0.0, 1.0}));
    ASSERT_EQ(r.detections.size(), 2u);
    const DetectionRecord& u = r.detections[0];
    EXPECT_EQ(u.element_id, "box");
    EXPECT_EQ(u.observability_class, "trivial");
    EXPECT_TRUE(u.detected);
    EXPECT_EQ(u.first_viewpoint, 2);
    EXPECT_EQ(u.sensor, Sensor::kChassis);
    EXPECT_EQ(u.evidence, EvidenceSource::kActual);
    EXPECT_EQ(u.distance_at_detection, 1.0);
    const DetectionRecord& d = r.detections[1];
    EXPECT_EQ(d.observability_class, "unclassified");
    EXPECT_EQ(d.first_viewpoint, 1);
    EXPECT_EQ(d.sensor, Sensor::kWrist);
    EXPECT_EQ(d.evidence,
              EvidenceSource::kNominal);  // the vacated place, seen from viewpoint 1
    EXPECT_EQ(d.distance_at_detection, 0.0);
    EXPECT_GT(d.best_visible_fraction, 0.05);
    EXPECT_EQ(r.summary.detected_count, 2);
    EXPECT_EQ(r.wrist_poses, 3);
    EXPECT_EQ(r.chassis_poses, 1);

    // Wrist only: the box is never in the wrist's view.
    options.sensors = Configuration::kWrist;
    const ReplayResult wrist = evaluate_trajectory(bundle, small_trajectory(), options);
    EXPECT_FALSE(wrist.detections[0].detected);
    EXPECT_EQ(wrist.detections[0].distance_at_detection, std::nullopt);
    EXPECT_EQ(wrist.detections[0].best_visible_fraction, 0.0);
    EXPECT_EQ(wrist.chassis_poses, 0);
    EXPECT_EQ(wrist.summary.budget_curve.back().detections, 1);
}

// Within a viewpoint the cameras are tried in the order of the file's `sensors`
// mapping, as the reference iterates it: the first that sees the box resolves it.
TEST(Replay, SensorsInTheirOrder) {
    const SceneBundle bundle = small_scene();
    ReplayOptions options;
    options.distance = TravelModel::kEuclidean;
    for (const Sensor first : {Sensor::kChassis, Sensor::kWrist}) {
        const Sensor second = first == Sensor::kWrist ? Sensor::kChassis : Sensor::kWrist;
        Trajectory t;
        t.viewpoints.push_back(viewpoint_at(
            {1, 0}, 0,
            {looking(first, {1, 0, 0.5}, 0.0), looking(second, {1, 0, 0.5}, 0.0)}));
        const ReplayResult r = evaluate_trajectory(bundle, t, options);
        EXPECT_EQ(r.detections[0].sensor, first);
        EXPECT_EQ(r.trajectory_id, "run");
    }
}

TEST(Replay, GridDistanceAndItsErrors) {
    const SceneBundle bundle = small_scene();
    ReplayOptions options;  // grid
    Trajectory t = small_trajectory();
    t.viewpoints[2].base_xyz = {1.5, -1.0, 0.0};
    const ReplayResult r = evaluate_trajectory(bundle, t, options);
    // Drivable distance is never shorter than the straight line; same cell: 0.
    EXPECT_EQ(r.distances[1], 0.0);
    EXPECT_GE(r.distances[2], std::hypot(1.5, 1.0) - 1e-6);
    EXPECT_LT(r.distances[2], 2.5);
    EXPECT_EQ(r.snapped_bases, 0);
    options.visibility.threads = 2;  // legs and scoring in parallel: the same result
    const ReplayResult two = evaluate_trajectory(bundle, t, options);
    EXPECT_EQ(two.distances, r.distances);
    EXPECT_EQ(two.detections[0].best_visible_fraction,
              r.detections[0].best_visible_fraction);
    options.visibility.threads = 1;

    // The crate's old place is an obstacle of the nominal scene, too far from free
    // ground to snap; the file's line is named.
    t.path = "t.yaml";
    t.viewpoints[1].base_xyz = {0.0, 3.0, 0.0};
    t.viewpoints[1].line = 12;
    try {
        evaluate_trajectory(bundle, t, options);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_STREQ(
            e.what(),
            "t.yaml:12: viewpoint 1: base (0.000, 3.000) is inside an obstacle "
            "(inflated by 0.605662 m) or off the grid, with no free cell within 1 m "
            "(--distance grid; --distance euclidean measures straight lines)");
    }
    // A base near the crate's edge snaps and pays the snap.
    t.viewpoints[1].base_xyz = {0.0, 2.0, 0.0};  // the inflated crate starts at 1.894
    const ReplayResult snapped = evaluate_trajectory(bundle, t, options);
    EXPECT_EQ(snapped.snapped_bases, 1);
    EXPECT_GT(snapped.distances[1], 1.9);
}

TEST(Replay, DemoSweepAcceptance) {
    const std::string p =
        test::shared_reference_dir() + "/ros2_ws/src/deltaseek_gazebo/config";
    if (!std::filesystem::exists(p + "/trajectories/demo_sweep.yaml")) {
        GTEST_SKIP() << "reference data not found at " << p;
    }
    const SceneBundle bundle = load_scene_files(p + "/benchmarks/demo_nominal.yaml",
                                                p + "/benchmarks/demo_deviations.yaml");
    const Trajectory trajectory = load_trajectory(p + "/trajectories/demo_sweep.yaml");
    ReplayOptions options;
    options.distance = TravelModel::kEuclidean;
    options.camera = load_robot(default_robot_path()).camera;
    options.camera.far = 6.0;
    const ReplayResult r = evaluate_trajectory(bundle, trajectory, options);
    EXPECT_EQ(r.trajectory_id, "demo_sweep");
    EXPECT_EQ(r.summary.viewpoint_count, 45);
    EXPECT_DOUBLE_EQ(r.summary.total_traversal_distance, 42.0);
    EXPECT_EQ(r.summary.deviation_count, 4);
    EXPECT_GE(r.summary.detected_count, 1);
    ASSERT_EQ(r.summary.at_budget.size(), 4u);
    for (std::size_t b = 1; b < r.summary.at_budget.size(); ++b) {
        EXPECT_GE(r.summary.at_budget[b].detection_rate,
                  r.summary.at_budget[b - 1].detection_rate);
    }
    EXPECT_EQ(r.summary.at_budget.back().detections, r.summary.detected_count);
    // A camera-only trajectory is a wrist trajectory (the reference's {wrist: pose}).
    EXPECT_EQ(r.wrist_poses, 45);
    options.sensors = Configuration::kChassis;
    EXPECT_EQ(evaluate_trajectory(bundle, trajectory, options).summary.detected_count, 0);
}

// The study's own routes, replayed as trajectories with grid distances, detect the
// same changes at the same stations and distances, by the same camera.
TEST(Replay, MatchesTheStudyOnItsOwnRoutes) {
    const SceneBundle bundle = load_scene_folder(test::hall_b_dir());
    const Robot robot = load_robot(default_robot_path());
    StudyOptions study_options;
    study_options.candidates.room = bundle.defaults.room;
    study_options.candidates.start_hint = *bundle.defaults.start;
    study_options.candidates.inflation = robot.circumscribed_radius;
    study_options.route.budget = bundle.defaults.budget;
    study_options.camera = robot.camera;
    const StudyResult study = run_study(bundle, robot, study_options);

    const std::vector<SensorPose> chassis = chassis_poses(study.poses.candidates, robot);
    const std::vector<SensorPose> wrist = wrist_poses(study.poses.candidates, robot);
    const auto wrist_pose = [&](int base, int posture) -> const SensorPose* {
        for (const SensorPose& p : wrist) {
            if (p.base_pose == base && p.posture == posture) return &p;
        }
        return nullptr;
    };
    int detections = 0;
    for (const ConfigurationResult& route : study.configurations) {
        Trajectory t;
        t.id = to_string(route.configuration);
        for (const RouteStation& s : route.route.stations) {
            const Viewpoint& v = study.poses.viewpoints[s.viewpoint];
            const BasePose& base = study.poses.candidates.base_pose(v.base_pose);
            std::vector<TrajectoryCamera> cameras;
            // The study's order: wrist before chassis; a wrist camera below the arm's
            // min_camera_height does not exist.
            if (const SensorPose* p = wrist_pose(v.base_pose, v.posture)) {
                EXPECT_TRUE(p->world_from_camera.isApprox(
                    world_from_camera(base, robot, Sensor::kWrist, v.posture), 1e-12));
                cameras.push_back({Sensor::kWrist, p->world_from_camera});
            }
            cameras.push_back({Sensor::kChassis, chassis[v.base_pose].world_from_camera});
            t.viewpoints.push_back(viewpoint_at(base.xy, base.yaw, std::move(cameras)));
        }
        ReplayOptions options;
        options.sensors = route.configuration;
        options.camera = robot.camera;
        options.inflation = robot.circumscribed_radius;
        const ReplayResult r = evaluate_trajectory(bundle, t, options);
        ASSERT_EQ(r.detections.size(), route.outcomes.size());
        for (std::size_t c = 0; c < route.outcomes.size(); ++c) {
            const ChangeOutcome& o = route.outcomes[c];
            const DetectionRecord& d = r.detections[c];
            SCOPED_TRACE(t.id + " " + o.change_id);
            EXPECT_EQ(d.id, o.change_id);
            EXPECT_EQ(d.detected, o.detected);
            EXPECT_EQ(d.first_viewpoint, o.station);
            EXPECT_EQ(d.sensor, o.resolved_by);
            if (o.distance) {
                EXPECT_EQ(r.distances[*o.station], *o.distance);
                EXPECT_NEAR(*d.distance_at_detection, *o.distance, 5e-7);
            }
            detections += d.detected ? 1 : 0;
        }
    }
    EXPECT_GT(detections, 10);
}

}  // namespace
}  // namespace deltaseek

namespace deltaseek {
namespace {

// A 1 m grid cut in two by a wall of occupied cells in column 2.
TEST(Replay, UnreachableLegSaysWhich) {
    std::vector<std::uint8_t> cells(25, 0);
    for (int r = 0; r < 5; ++r) cells[r * 5 + 2] = 1;
    const DrivableDistance grid(OccupancyGrid::from_cells({0, 0}, 1.0, 5, 5, cells));
    Trajectory t;
    t.path = "cut.yaml";
    for (const double x : {0.0, 1.0, 4.0}) {
        t.viewpoints.push_back(viewpoint_at({x, 1.0}, 0.0, {}));
        t.viewpoints.back().line = 3 + static_cast<int>(t.viewpoints.size());
    }
    t.viewpoints.pop_back();
    EXPECT_EQ(cumulative_distance(t, grid), (std::vector<double>{0.0, 1.0}));
    EXPECT_TRUE(cumulative_distance(Trajectory{}, grid).empty());
    EXPECT_TRUE(cumulative_distance(std::vector<Eigen::Vector3d>{}).empty());
    t.viewpoints.push_back(viewpoint_at({4.0, 1.0}, 0.0, {}));
    t.viewpoints.back().line = 9;
    try {
        cumulative_distance(t, grid);
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_STREQ(e.what(),
                     "cut.yaml:9: viewpoint 2: no drivable path from viewpoint 1 at "
                     "(1.000, 1.000) to its base (4.000, 1.000) (--distance grid)");
    }
}

}  // namespace
}  // namespace deltaseek

namespace deltaseek {
namespace {

// The legs of a random walk over Hall B (short steps and long jumps, bases snapped out
// of obstacles among them) add up exactly as DrivableDistance's own distances do.
TEST(Replay, GridLegsAreDrivableDistances) {
    const SceneBundle bundle = load_scene_folder(test::hall_b_dir());
    OccupancyGridOptions grid_options;
    grid_options.inflation = load_robot(default_robot_path()).circumscribed_radius;
    const DrivableDistance grid(OccupancyGrid(bundle.nominal, grid_options));
    std::mt19937 random(11);
    std::uniform_real_distribution<double> step(-0.3, 0.3);
    std::uniform_real_distribution<double> x(2.9, 9.9), y(-6.2, 6.3);
    Trajectory t;
    Eigen::Vector2d at(6.8, 4.7);
    int snapped = 0;
    while (t.viewpoints.size() < 600) {
        const bool jump = t.viewpoints.size() % 50 == 49;
        const Eigen::Vector2d next =
            jump ? Eigen::Vector2d(x(random), y(random))
                 : Eigen::Vector2d(at + Eigen::Vector2d(step(random), step(random)));
        const bool in_room =
            next.x() >= 2.9 && next.x() <= 9.9 && next.y() >= -6.2 && next.y() <= 6.3;
        const std::optional<GridLocation> located = grid.locate(next);
        if (!in_room || !located || !grid.distance(at, next)) continue;
        snapped += located->snapped() ? 1 : 0;
        t.viewpoints.push_back(viewpoint_at(next, 0.0, {}));
        at = next;
    }
    ASSERT_GT(snapped, 0);
    int counted = 0;
    const std::vector<double> d = cumulative_distance(t, grid, &counted, 2);
    EXPECT_EQ(counted, snapped);
    double sum = 0.0;
    ASSERT_EQ(d.size(), t.viewpoints.size());
    EXPECT_EQ(d[0], 0.0);
    for (std::size_t i = 1; i < d.size(); ++i) {
        const std::optional<double> leg = grid.distance(
            t.viewpoints[i - 1].base_xyz.head<2>(), t.viewpoints[i].base_xyz.head<2>());
        ASSERT_TRUE(leg.has_value()) << i;
        sum += *leg;
        ASSERT_EQ(d[i], sum) << i;
    }
}

}  // namespace
}  // namespace deltaseek
