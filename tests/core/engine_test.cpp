// The scoring-backend facade (deltaseek/core.h) against the paper's Hall B figures and
// the engine pieces it wraps: the same counts from either pose layout, a single pose
// as its batch column, the study's routes, and errors naming the argument and index.
#include <cmath>
#include <limits>
#include <thread>

#include <gtest/gtest.h>

#include "deltaseek/core.h"
#include "deltaseek/study.h"
#include "pose_values.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

using test::admissible_counts;
using test::position_quaternion;
using test::row_major;

const Engine& hall_b() {
    static const Engine engine = Engine::from_scene_folder(test::hall_b_dir());
    return engine;
}

PlanOptions plan(Configuration configuration) {
    PlanOptions options;
    options.configuration = configuration;
    return options;
}

const std::vector<int> kPaperChassisCounts{30, 23, 0, 0, 10, 14, 16, 29};

TEST(CoreEngine, HallBChassisCountsFromIsometries) {
    const auto cameras = hall_b().candidate_poses().cameras(Sensor::kChassis);
    ASSERT_EQ(cameras.size(), 240u);
    EXPECT_EQ(admissible_counts(hall_b().score_changes(cameras)), kPaperChassisCounts);
    EXPECT_EQ(hall_b().change_ids().size(), 8u);
}

TEST(CoreEngine, BothPoseLayoutsGiveTheSameCounts) {
    const auto cameras = hall_b().candidate_poses().cameras(Sensor::kWrist);
    const EvidenceCounts direct = hall_b().score_changes(cameras);
    const std::vector<double> matrices = row_major(cameras);
    const std::vector<double> quaternions = position_quaternion(cameras);
    const EvidenceCounts from_matrices =
        hall_b().score_changes(PoseArray{matrices, PoseLayout::kMatrix4x4});
    const EvidenceCounts from_quaternions =
        hall_b().score_changes(PoseArray{quaternions, PoseLayout::kPositionQuaternion});
    EXPECT_EQ(from_matrices.visible, direct.visible);
    EXPECT_EQ(from_matrices.total, direct.total);
    // A quaternion round trip moves the rotation by ~1e-16: the counts must not move.
    EXPECT_EQ(from_quaternions.visible, direct.visible);
    EXPECT_EQ(from_quaternions.total, direct.total);
}

TEST(CoreEngine, ASinglePoseIsItsBatchColumn) {
    const auto cameras = hall_b().candidate_poses().cameras(Sensor::kChassis);
    const EvidenceCounts batch = hall_b().score_changes(cameras);
    for (const int p : {0, 17, 239}) {
        const EvidenceCounts one =
            hall_b().score_changes(std::span<const Eigen::Isometry3d>(&cameras[p], 1));
        ASSERT_EQ(one.poses(), 1);
        EXPECT_EQ(one.visible.col(0), batch.visible.col(p)) << "pose " << p;
        EXPECT_EQ(one.total.col(0), batch.total.col(p)) << "pose " << p;
    }
}

TEST(CoreEngine, NoPosesGiveEmptyColumns) {
    const EvidenceCounts none =
        hall_b().score_changes(std::span<const Eigen::Isometry3d>{});
    EXPECT_EQ(none.changes(), 8);
    EXPECT_EQ(none.poses(), 0);
}

TEST(CoreEngine, ScoresElementsByIdAsTheVisibilityEngineDoes) {
    const Engine& engine = hall_b();
    const std::vector<std::string> ids{engine.element_ids()[0], engine.element_ids()[3]};
    const auto cameras = engine.candidate_poses().cameras(Sensor::kChassis);
    const EvidenceCounts counts = engine.score_elements(ids, cameras);
    ASSERT_EQ(counts.changes(), 2);

    const VisibilityEngine direct(engine.bundle().actual);
    const std::vector<SurfaceSamples> targets{direct.element_samples(0),
                                              direct.element_samples(3)};
    const CountMatrix expected =
        direct.visible_samples(targets, cameras, camera_model(engine.camera()));
    EXPECT_EQ(counts.visible, expected.cast<int>());
    EXPECT_EQ(counts.total(0, 0), targets[0].size());
}

void expect_argument_error(const std::function<void()>& call, const std::string& what) {
    try {
        call();
        ADD_FAILURE() << "no error, expected: " << what;
    } catch (const ArgumentError& error) {
        EXPECT_EQ(std::string(error.what()), what);
    }
}

TEST(CoreEngine, BadPosesNameTheArgumentAndIndex) {
    const auto cameras = hall_b().candidate_poses().cameras(Sensor::kChassis);
    std::vector<double> matrices = row_major(std::span(cameras).first(20));
    const auto score = [&](const std::vector<double>& values, PoseLayout layout) {
        return [&hall = hall_b(), values, layout] {
            hall.score_changes(PoseArray{values, layout});
        };
    };

    std::vector<double> bad = matrices;
    bad[17 * 16 + 7] = std::numeric_limits<double>::quiet_NaN();
    expect_argument_error(score(bad, PoseLayout::kMatrix4x4),
                          "poses[17]: non-finite translation");
    bad = matrices;
    bad[4 * 16 + 15] = 2.0;
    expect_argument_error(score(bad, PoseLayout::kMatrix4x4),
                          "poses[4]: last row is not 0 0 0 1");
    bad = matrices;
    bad[2 * 16 + 0] *= 1.02;
    EXPECT_THROW(score(bad, PoseLayout::kMatrix4x4)(), ArgumentError);
    bad = matrices;
    bad.pop_back();
    expect_argument_error(score(bad, PoseLayout::kMatrix4x4),
                          "poses: 319 values is not a whole number of 16-value poses");

    std::vector<double> quaternions = position_quaternion(std::span(cameras).first(5));
    quaternions[3 * 7 + 6] = 0.0;
    quaternions[3 * 7 + 3] = quaternions[3 * 7 + 4] = quaternions[3 * 7 + 5] = 0.0;
    expect_argument_error(score(quaternions, PoseLayout::kPositionQuaternion),
                          "poses[3]: quaternion is not a unit quaternion (|q| = 0; the "
                          "layout is x y z qx qy qz qw)");

    std::vector<Eigen::Isometry3d> isometries(cameras.begin(), cameras.begin() + 3);
    isometries[1].linear() *= -1.0;  // a reflection, orthonormal
    expect_argument_error([&] { hall_b().score_changes(isometries); },
                          "poses[1]: rotation is a reflection (det R = -1)");
}

TEST(CoreEngine, UnknownElementsAndPlannersAreArgumentErrors) {
    const std::vector<std::string> ids{hall_b().element_ids()[0], "no-such-wall"};
    expect_argument_error(
        [&] { hall_b().score_elements(ids, std::span<const Eigen::Isometry3d>{}); },
        "elements[1]: no element 'no-such-wall' in the actual scene");
    expect_argument_error(
        [] {
            PlanOptions options;
            options.planner = "random-walk";
            hall_b().plan_route(options);
        },
        "planner: unknown 'random-walk' (known: deviation-seeking, coverage, frontier, "
        "goal-directed)");
    expect_argument_error(
        [] {
            PlanOptions options;
            options.budget = 0.0;
            hall_b().plan_route(options);
        },
        "budget: must be a finite number > 0");
    expect_argument_error(
        [] {
            hall_b().distance({std::nan(""), 0.0}, {1.0, 1.0});
        },
        "from: non-finite coordinates");
    expect_argument_error(
        [] {
            EngineOptions options;
            options.threads = 0;
            Engine::from_scene_folder(test::hall_b_dir(), "", options);
        },
        "threads: must be >= 1");
}

TEST(CoreEngine, RoutesAreTheStudysRoutes) {
    const Engine& engine = hall_b();
    StudyOptions options;
    options.candidates.room = engine.bundle().defaults.room;
    options.candidates.start_hint = *engine.bundle().defaults.start;
    options.candidates.inflation = engine.robot().circumscribed_radius;
    options.camera = engine.camera();
    options.route.budget = engine.bundle().defaults.budget;
    const StudyResult study = run_study(engine.bundle(), engine.robot(), options);
    for (const ConfigurationResult& expected : study.configurations) {
        const PlannedRoute planned = engine.plan_route(plan(expected.configuration));
        ASSERT_EQ(planned.route.stations.size(), expected.route.stations.size())
            << to_string(expected.configuration);
        for (std::size_t i = 0; i < planned.route.stations.size(); ++i) {
            EXPECT_EQ(planned.route.stations[i].viewpoint,
                      expected.route.stations[i].viewpoint);
            EXPECT_EQ(planned.route.stations[i].step, expected.route.stations[i].step);
        }
        EXPECT_EQ(planned.route.budget_used, expected.route.budget_used);
        ASSERT_EQ(planned.legs.size(), expected.legs.size());
        EXPECT_EQ(planned.station_xy.size(), planned.route.stations.size());
    }
}

TEST(CoreEngine, DistancesAgreeAcrossTheQueries) {
    const Engine& engine = hall_b();
    const auto& positions = engine.candidate_poses().candidates.positions;
    const Eigen::Vector2d from = positions.front();
    const std::vector<std::optional<double>> many = engine.distances(from, positions);
    const std::optional<DistanceField> field = engine.distance_field(from);
    ASSERT_TRUE(field.has_value());
    ASSERT_EQ(field->metres->size(), static_cast<std::size_t>(field->rows * field->cols));
    for (std::size_t i = 0; i < positions.size(); ++i) {
        const std::optional<double> one = engine.distance(from, positions[i]);
        ASSERT_EQ(one.has_value(), many[i].has_value());
        if (!one) continue;
        EXPECT_EQ(*one, *many[i]);
        const std::optional<DrivenPath> path = engine.driven_path(from, positions[i]);
        ASSERT_TRUE(path.has_value());
        EXPECT_EQ(path->length, *one);
    }
    EXPECT_FALSE(engine.distance_field({1e6, 1e6}).has_value());
}

TEST(CoreEngine, ConcurrentQueriesGiveTheSameCounts) {
    const auto cameras = hall_b().candidate_poses().cameras(Sensor::kWrist);
    const EvidenceCounts expected = hall_b().score_changes(cameras);
    std::vector<EvidenceCounts> results(4);
    std::vector<std::thread> threads;
    for (auto& result : results)
        threads.emplace_back([&] {
            hall_b().envelope();
            result = hall_b().score_changes(cameras);
            hall_b().plan_route(plan(Configuration::kWrist));
        });
    for (auto& thread : threads) thread.join();
    for (const auto& result : results) EXPECT_EQ(result.visible, expected.visible);
}

TEST(CoreEngine, EnvelopeIsTheStudysEnvelope) {
    const EnvelopeReport expected =
        vertical_envelope(hall_b().robot(), hall_b().camera(), &hall_b().bundle().nominal,
                          &hall_b().bundle().scenario);
    EXPECT_EQ(hall_b().envelope().chassis.reach, expected.chassis.reach);
    EXPECT_EQ(hall_b().envelope().wrist.size(), expected.wrist.size());
}

}  // namespace
}  // namespace deltaseek
