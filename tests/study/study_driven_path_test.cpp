// The shipped study's driven paths: one leg per station with the station's step,
// in study.json and along the room map's route lines.
#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "deltaseek/reports.h"
#include "deltaseek/study.h"
#include "deltaseek/study_report.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

struct HallBStudy {
    SceneBundle scene = load_scene_folder(test::hall_b_dir());
    Robot robot = load_robot(test::robot_path());
    StudyResult result;
    HallBStudy() {
        StudyOptions options;
        options.candidates.room = scene.defaults.room;
        options.candidates.start_hint = *scene.defaults.start;
        options.camera = robot.camera;
        result = run_study(scene, robot, options);
    }
};

const HallBStudy& hall_b() {
    static const HallBStudy study;
    return study;
}

Eigen::Vector2d station_xy(const StudyResult& r, const RouteStation& s) {
    return r.poses.candidates.base_pose(r.poses.viewpoints[s.viewpoint].base_pose).xy;
}

TEST(StudyDrivenPath, EveryConfigurationsLegsHaveTheStationSteps) {
    const StudyResult& r = hall_b().result;
    ASSERT_EQ(r.configurations.size(), 3u);
    for (const ConfigurationResult& c : r.configurations) {
        const std::string name = to_string(c.configuration);
        ASSERT_FALSE(c.route.stations.empty()) << name;
        ASSERT_EQ(c.legs.size(), c.route.stations.size()) << name;
        double sum = 0.0;
        for (std::size_t i = 0; i < c.legs.size(); ++i) {
            const RouteStation& s = c.route.stations[i];
            EXPECT_EQ(c.legs[i].length, s.step) << name << " station " << i;
            EXPECT_EQ(c.legs[i].points.front(),
                      i == 0 ? r.start : station_xy(r, c.route.stations[i - 1]))
                << name << " station " << i;
            EXPECT_EQ(c.legs[i].points.back(), station_xy(r, s)) << name << " " << i;
            sum += c.legs[i].length;
        }
        EXPECT_EQ(sum, c.route.budget_used) << name;  // summed in the same order
    }
}

TEST(StudyDrivenPath, StudyJsonGivesEveryLegsPolyline) {
    const HallBStudy& s = hall_b();
    const nlohmann::json doc = nlohmann::json::parse(
        study_json(provenance_of("study", s.scene, s.robot), s.result, s.scene, s.robot));
    ASSERT_TRUE(doc.contains("driven_path"));
    for (const ConfigurationResult& c : s.result.configurations) {
        const std::string name = to_string(c.configuration);
        const nlohmann::json& legs = doc["driven_path"][name];
        const nlohmann::json& stations = doc["routes"][name];
        ASSERT_EQ(legs.size(), c.legs.size()) << name;
        for (std::size_t i = 0; i < legs.size(); ++i) {
            EXPECT_EQ(legs[i]["station"], i);
            EXPECT_EQ(legs[i]["length_m"], stations[i]["step_m"]) << name << " " << i;
            ASSERT_EQ(legs[i]["points"].size(), c.legs[i].points.size());
            const nlohmann::json& last = legs[i]["points"].back();
            EXPECT_EQ(last[0], stations[i]["base"][0]) << name << " " << i;
            EXPECT_EQ(last[1], stations[i]["base"][1]) << name << " " << i;
        }
        std::size_t most = 0;  // not straight segments: legs through cell centres
        for (const nlohmann::json& leg : legs)
            most = std::max(most, leg["points"].size());
        EXPECT_GT(most, 10u) << name;
    }
}

TEST(StudyDrivenPath, RoomMapDrawsTheRoutesAlongTheLegs) {
    const HallBStudy& s = hall_b();
    const std::string svg = room_map_figure(s.result, s.scene, s.robot).svg;
    for (const ConfigurationResult& c : s.result.configurations) {
        const std::string group =
            "<g data-label=\"" + std::string(to_string(c.configuration)) + " route\">";
        const std::size_t begin = svg.find(group);
        ASSERT_NE(begin, std::string::npos) << group;
        const std::size_t line = svg.find("<polyline points=\"", begin);
        ASSERT_NE(line, std::string::npos);
        const std::size_t end = svg.find('"', line + 18);
        const std::string points = svg.substr(line + 18, end - line - 18);
        std::size_t drawn = 1 + std::count(points.begin(), points.end(), ' ');
        std::size_t expected = 1;
        for (const DrivenPath& leg : c.legs) expected += leg.points.size() - 1;
        EXPECT_EQ(drawn, expected) << group;
    }
    EXPECT_NE(svg.find("along the driven path"), std::string::npos);
    EXPECT_EQ(svg.find("straight segments"), std::string::npos);
}

}  // namespace
}  // namespace deltaseek
