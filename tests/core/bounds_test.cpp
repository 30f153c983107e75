// E1: every index-taking call of the facade (core.h's Engine and the types it returns)
// checks its index: -1, n and 2^31 throw ArgumentError "ARGUMENT: VALUE is out of
// range [0, N)", and the last index in range still works.
#include "deltaseek/core.h"

#include <cstdint>
#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "test_paths.h"

namespace deltaseek {
namespace {

const Engine& hall_b() {
    static const Engine engine = Engine::from_scene_folder(test::hall_b_dir());
    return engine;
}

// Calls `call` with -1, n and 2^31, each of which must throw the range message.
void expect_checked(const std::string& argument, std::int64_t n,
                    const std::function<void(std::int64_t)>& call) {
    for (const std::int64_t bad : {std::int64_t{-1}, n, std::int64_t{1} << 31}) {
        SCOPED_TRACE(argument + " = " + std::to_string(bad));
        try {
            call(bad);
            ADD_FAILURE() << "no error";
        } catch (const ArgumentError& error) {
            EXPECT_STREQ(error.what(), (argument + ": " + std::to_string(bad) +
                                        " is out of range [0, " + std::to_string(n) + ")")
                                           .c_str());
            EXPECT_EQ(error.argument(), argument);
            EXPECT_EQ(error.index(), -1);
        }
    }
    EXPECT_NO_THROW(call(0));
    EXPECT_NO_THROW(call(n - 1));
}

TEST(CoreBounds, EvidenceCountsCheckBothIndices) {
    const auto cameras = hall_b().candidate_poses().cameras(Sensor::kChassis);
    const EvidenceCounts counts = hall_b().score_changes(cameras);
    ASSERT_EQ(counts.changes(), 8);
    ASSERT_EQ(counts.poses(), 240);
    expect_checked("change", 8, [&](std::int64_t c) { (void)counts.visibility(c, 0); });
    expect_checked("pose", 240, [&](std::int64_t p) { (void)counts.visibility(0, p); });
    expect_checked("change", 8, [&](std::int64_t c) { (void)counts.admissible(c, 0); });
    expect_checked("pose", 240, [&](std::int64_t p) { (void)counts.admissible(0, p); });
    // The reviewed reads: one past the end read garbage, far out a segfault.
    EXPECT_THROW((void)counts.admissible(8, 0), ArgumentError);
    EXPECT_THROW((void)counts.visibility(0, 99999), ArgumentError);
    const Eigen::MatrixXd v = counts.visibility();
    EXPECT_EQ(counts.visibility(7, 239), v(7, 239));
    EXPECT_EQ(counts.admissible(7, 239),
              is_admissible_count(counts.visible(7, 239), counts.total(7, 239)));
}

TEST(CoreBounds, PoseSetAndCandidatesCheckTheirIndices) {
    const PoseSet& set = hall_b().candidate_poses();
    const auto views = static_cast<std::int64_t>(set.viewpoints.size());
    for (const Sensor sensor : {Sensor::kChassis, Sensor::kWrist}) {
        expect_checked("viewpoint", views,
                       [&](std::int64_t v) { (void)set.column(sensor, v); });
    }
    EXPECT_EQ(set.column(Sensor::kChassis, views - 1), set.viewpoints.back().base_pose);
    EXPECT_EQ(set.column(Sensor::kWrist, views - 1), set.wrist_column.back());
    const std::int64_t bases = set.candidates.base_pose_count();
    ASSERT_EQ(bases, 240);
    expect_checked("base_pose", bases,
                   [&](std::int64_t b) { (void)set.candidates.base_pose(b); });
    EXPECT_EQ(set.candidates.base_pose(bases - 1).position,
              static_cast<int>(set.candidates.positions.size()) - 1);
}

TEST(CoreBounds, TravelCostsCheckTheSite) {
    for (const TravelModel model : {TravelModel::kGrid, TravelModel::kEuclidean}) {
        const TravelCosts& costs = hall_b().travel_costs(model);
        expect_checked("from", costs.size(),
                       [&](std::int64_t s) { (void)costs.from_site(s); });
        EXPECT_EQ((*costs.from_site(costs.size() - 1))[costs.size() - 1], 0.0);
    }
}

TEST(CoreBounds, EnumValuesOutsideTheirRangeAreArgumentErrors) {
    EXPECT_THROW((void)hall_b().planner_visibility(static_cast<Configuration>(7)),
                 ArgumentError);
    EXPECT_THROW((void)hall_b().planner_visibility(static_cast<Configuration>(-1)),
                 ArgumentError);
    PlanOptions options;
    options.configuration = static_cast<Configuration>(3);
    EXPECT_THROW((void)hall_b().plan_route(options), ArgumentError);
    EXPECT_THROW((void)hall_b().travel_costs(static_cast<TravelModel>(5)), ArgumentError);
    EXPECT_EQ(hall_b().planner_visibility(Configuration::kBoth).cols(),
              static_cast<Eigen::Index>(hall_b().candidate_poses().viewpoints.size()));
}

TEST(CoreBounds, VisibilityEngineChecksTheElement) {
    const SceneBundle& bundle = hall_b().bundle();
    const VisibilityEngine engine(bundle.actual);
    const int n = engine.element_count();
    expect_checked("element", n,
                   [&](std::int64_t e) { (void)engine.element_samples(e); });
    expect_checked("element", n, [&](std::int64_t e) { (void)engine.geometry_id(e); });
}

TEST(CoreBounds, ChangeEvidenceOverTheWrongSceneIsAnArgumentError) {
    // user-trial D18: threw vector::_M_range_check.
    const SceneBundle& bundle = hall_b().bundle();
    ASSERT_NE(bundle.nominal.elements.size(), bundle.actual.elements.size());
    try {
        (void)change_evidence(bundle, VisibilityEngine(bundle.nominal));
        ADD_FAILURE() << "no error";
    } catch (const ArgumentError& error) {
        EXPECT_EQ(error.argument(), "actual");
        EXPECT_NE(std::string(error.what()).find("build it over bundle.actual"),
                  std::string::npos)
            << error.what();
    }
    EXPECT_EQ(change_evidence(bundle, VisibilityEngine(bundle.actual)).size(),
              bundle.scenario.changes.size());
}

}  // namespace
}  // namespace deltaseek
