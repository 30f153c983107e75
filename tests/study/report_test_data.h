#pragma once

// A small hand-made study for the report tests: four changes, one per class, three
// configurations, so every wording and figure branch shows up without run_study.

#include <algorithm>
#include <string>
#include <vector>

#include "deltaseek/scenario.h"
#include "deltaseek/scene_bundle.h"
#include "deltaseek/study.h"
#include "test_elements.h"

namespace deltaseek::test {

inline Element box_element(const std::string& id, const std::string& ifc_class,
                           Eigen::Vector3d xyz, double yaw, Eigen::Vector3d size) {
    Element e = box_element(id, xyz, size, yaw);
    e.ifc_class = ifc_class;
    e.name = id;
    return e;
}

struct ReportInputs {
    StudyResult result;
    SceneBundle bundle;
    Robot robot;
};

// Changes, scenario order:
//   T1-box           unexpected, trivial:   chassis 5/8,  wrist 9/16
//   H1-tote          unexpected, height:    chassis 0/8,  wrist 4/16 (capability miss)
//   I1-win&shift     displaced,  incidence: chassis 2/8,  wrist 6/16 (routing miss)
//   O1<behind>,rack  missing,    occluded:  chassis 3/8,  wrist 0/16
inline ReportInputs report_inputs() {
    ReportInputs in;
    Scene& nominal = in.bundle.nominal;
    nominal.world_name = "synthetic";
    nominal.elements = {
        box_element("wall-south", "IfcWallStandardCase", {2.0, 0.0, 1.25}, 0.0,
                    {4.4, 0.2, 2.5}),
        box_element("wall-north", "IfcWallStandardCase", {2.0, 3.0, 1.25}, 0.0,
                    {4.4, 0.2, 2.5}),
        box_element("win&1", "IfcWindow", {3.0, 0.0, 1.3}, 0.0, {0.6, 0.2, 1.2}),
        box_element("old<box", "IfcFurnishingElement", {3.2, 2.2, 0.4}, 0.3,
                    {0.6, 0.4, 0.8}),
        box_element("rack", "IfcFurnishingElement", {0.6, 2.2, 1.1}, 0.0,
                    {0.5, 1.0, 2.2}),
        box_element("slab", "IfcSlab", {2.0, 1.5, -0.05}, 0.0, {4.4, 3.2, 0.1}),
        box_element("ceiling", "IfcCovering", {2.0, 1.5, 2.46}, 0.0, {4.4, 3.2, 0.04}),
    };
    Scenario& scenario = in.bundle.scenario;
    scenario.id = "synthetic_changes";
    Change t1;
    t1.id = "T1-box";
    t1.type = ChangeType::kUnexpected;
    t1.observability_class = "trivial";
    t1.target = t1.id;
    t1.element = box_element(t1.id, "IfcBuildingElementProxy", {1.5, 1.2, 0.5}, 0.4,
                             {0.8, 0.6, 1.0});
    Change h1;
    h1.id = "H1-tote";
    h1.type = ChangeType::kUnexpected;
    h1.observability_class = "height";
    h1.target = h1.id;
    h1.element = box_element(h1.id, "IfcBuildingElementProxy", {0.6, 2.2, 2.3}, 0.0,
                             {0.4, 0.3, 0.16});
    Change i1;
    i1.id = "I1-win&shift";
    i1.type = ChangeType::kDisplaced;
    i1.observability_class = "incidence";
    i1.target = "win&1";
    i1.translation = {0.3, 0.0, -0.1};
    Change o1;
    o1.id = "O1<behind>,rack";
    o1.type = ChangeType::kMissing;
    o1.observability_class = "occluded";
    o1.target = "old<box";
    scenario.changes = {t1, h1, i1, o1};
    in.bundle.name = "synthetic_hall";
    in.bundle.actual = apply_scenario(nominal, scenario);

    in.robot.name = "test robot";
    in.robot.postures = {{"forward", {}}, {"raised", {}}};

    StudyResult& r = in.result;
    r.scene_name = "synthetic_hall";
    r.poses.candidates.positions = {{1.0, 1.0}, {1.0, 2.0}, {2.5, 1.0}, {2.5, 2.0}};
    r.poses.candidates.yaws = {0.0, 1.5707963};
    r.poses.candidates.start_position = 0;
    r.start = r.poses.candidates.positions[0];
    for (int b = 0; b < 8; ++b) {
        for (int k = 0; k < 2; ++k) r.poses.viewpoints.push_back({b, k});
    }
    r.budget = 25.0;
    r.chassis_capability.sensor = Sensor::kChassis;
    r.chassis_capability.poses.resize(8);
    r.chassis_capability.admissible_counts = {5, 0, 2, 3};
    r.chassis_capability.best = {0.3148, 0.0, 0.0741, 0.1111};
    r.wrist_capability.sensor = Sensor::kWrist;
    r.wrist_capability.poses.resize(16);
    r.wrist_capability.admissible_counts = {9, 4, 6, 0};
    r.wrist_capability.best = {0.3704, 0.1296, 0.0926, 0.0185};

    const auto outcome = [&](int c, bool detected, std::optional<double> distance,
                             std::optional<int> station, std::optional<Sensor> by,
                             double best, std::optional<MissReason> miss) {
        ChangeOutcome o;
        o.change_id = scenario.changes[c].id;
        o.observability_class = scenario.changes[c].observability_class;
        o.type = scenario.changes[c].type;
        o.detected = detected;
        o.distance = distance;
        o.station = station;
        o.resolved_by = by;
        o.best_visibility = best;
        o.miss = miss;
        return o;
    };
    ConfigurationResult chassis;
    chassis.configuration = Configuration::kChassis;
    // Stations: base pose 0 forward, base pose 4 raised, base pose 4 forward (same
    // place).
    chassis.route.stations = {
        {0, 0.0, 0.0, 0.35}, {9, 1.5, 1.5, 0.2}, {8, 0.0, 1.5, 0.1}};
    chassis.route.budget_used = 1.5;
    chassis.outcomes = {outcome(0, true, 0.0, 0, Sensor::kChassis, 0.31, std::nullopt),
                        outcome(1, false, {}, {}, {}, 0.0, MissReason::kCapability),
                        outcome(2, false, {}, {}, {}, 0.0186, MissReason::kRouting),
                        outcome(3, true, 1.5, 2, Sensor::kChassis, 0.11, std::nullopt)};
    chassis.detected = 2;
    ConfigurationResult wrist;
    wrist.configuration = Configuration::kWrist;
    wrist.route.stations = {{3, 1.0, 0.0, 0.4}, {13, 2.2, 2.2, 0.3}};
    wrist.route.budget_used = 3.2;
    wrist.outcomes = {outcome(0, true, 2.2, 1, Sensor::kWrist, 0.37, std::nullopt),
                      outcome(1, true, 0.0, 0, Sensor::kWrist, 0.13, std::nullopt),
                      outcome(2, true, 2.2, 1, Sensor::kWrist, 0.09, std::nullopt),
                      outcome(3, false, {}, {}, {}, 0.0, MissReason::kCapability)};
    wrist.detected = 3;
    ConfigurationResult both;
    both.configuration = Configuration::kBoth;
    both.route.stations = {{1, 0.0, 0.0, 0.5}, {12, 1.5, 1.5, 0.3}, {0, 1.8, 3.3, 0.2}};
    both.route.budget_used = 3.3;
    both.outcomes = {outcome(0, true, 0.0, 0, Sensor::kWrist, 0.37, std::nullopt),
                     outcome(1, true, 1.5, 1, Sensor::kWrist, 0.13, std::nullopt),
                     outcome(2, true, 3.3, 2, Sensor::kChassis, 0.07, std::nullopt),
                     outcome(3, true, 3.3, 2, Sensor::kChassis, 0.11, std::nullopt)};
    both.detected = 4;
    r.configurations = {chassis, wrist, both};
    r.median_chassis = 0.0;
    r.median_wrist = 2.2;

    r.paths.pairs = 6;
    r.paths.mean_ratio = 1.0412;
    r.paths.sd_ratio = 0.0317;
    r.paths.min_ratio = 1.0;
    r.paths.max_ratio = 1.1234;
    r.paths.max_pair_first = 0;
    r.paths.max_pair_second = 3;
    r.paths.resolution = 0.06;
    r.paths.inflation = 0.606;

    EnvelopeReport& env = r.envelope;
    env.far = 5.0;
    env.ceiling = 2.44;
    env.chassis = {"chassis", 0.417526, 0.17, 0.541113, 2.2382, 2.2380};
    env.wrist = {{"forward", 0.612, 0.0, 0.7227, 4.2255, 4.2250},
                 {"raised", 1.019, 0.0, 0.7227, 4.6267, 4.6265}};
    env.wrist_reach = 4.6267;
    env.band = 2.44 - 2.2382;
    env.numeric_max_error = 0.0005;
    env.height_changes = {{"H1-tote", 2.22, 2.22 - 2.2382}};
    return in;
}

// Empty when every tag of `markup` closes in order (a tiny stack-based checker):
// <!...> declarations and <?...?> are skipped, "<x/>" closes itself, and the HTML
// void elements need no end tag. Otherwise what is wrong and where.
inline std::string markup_error(const std::string& markup) {
    static const std::vector<std::string> kVoid{"meta", "img",  "br",
                                                "hr",   "link", "input"};
    std::vector<std::string> open;
    std::size_t i = 0;
    while ((i = markup.find('<', i)) != std::string::npos) {
        const std::size_t end = markup.find('>', i);
        if (end == std::string::npos) return "unterminated tag at " + std::to_string(i);
        const std::string tag = markup.substr(i + 1, end - i - 1);
        i = end + 1;
        if (tag.empty()) return "empty tag";
        if (tag[0] == '!' || tag[0] == '?') continue;
        if (tag.find('<') != std::string::npos) return "'<' inside tag: " + tag;
        const bool closing = tag[0] == '/';
        const bool self_closing = tag.back() == '/';
        const std::string body = closing ? tag.substr(1) : tag;
        const std::string name = body.substr(0, body.find_first_of(" \n/"));
        if (closing) {
            if (open.empty() || open.back() != name) {
                return "</" + name + "> closes " +
                       (open.empty() ? "nothing" : "<" + open.back() + ">");
            }
            open.pop_back();
        } else if (!self_closing &&
                   std::find(kVoid.begin(), kVoid.end(), name) == kVoid.end()) {
            open.push_back(name);
        }
    }
    return open.empty() ? "" : "<" + open.back() + "> never closed";
}

inline int count_of(const std::string& text, const std::string& needle) {
    int n = 0;
    for (std::size_t i = text.find(needle); i != std::string::npos;
         i = text.find(needle, i + needle.size())) {
        ++n;
    }
    return n;
}

}  // namespace deltaseek::test
