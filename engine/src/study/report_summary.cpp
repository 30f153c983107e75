#include <algorithm>
#include <cstdio>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "deltaseek/reports.h"
#include "study/route_stops.h"
#include "study/sensing_comparison.h"

namespace deltaseek {
namespace {

std::string format(const char* pattern, auto... args) {
    char buffer[512];
    std::snprintf(buffer, sizeof buffer, pattern, args...);
    return buffer;
}

int admissible_poses(const StudyResult& study, Configuration configuration,
                     std::size_t change) {
    int count = 0;
    if (configuration != Configuration::kWrist) {
        count += study.chassis_capability.admissible_counts[change];
    }
    if (configuration != Configuration::kChassis) {
        count += study.wrist_capability.admissible_counts[change];
    }
    return count;
}

std::size_t pose_total(const StudyResult& study, Configuration configuration) {
    std::size_t total = 0;
    if (configuration != Configuration::kWrist)
        total += study.chassis_capability.poses.size();
    if (configuration != Configuration::kChassis)
        total += study.wrist_capability.poses.size();
    return total;
}

// Continuous sensing beside the stations-only result, per configuration, and the
// paper's statement checked against it. Empty for a stations-only study.
std::string continuous_summary(const StudyResult& study, const SceneBundle& bundle) {
    const std::vector<SensingComparison> comparisons = compare_sensing(study);
    if (comparisons.empty()) return {};
    std::string text = format(
        "\ncontinuous sensing (every %.3g m of driven path, turns in steps of %.3g deg; "
        "the same routes):\n",
        study.continuous.sample_step,
        study.continuous.turn_step * 180.0 / std::numbers::pi);
    for (const SensingComparison& c : comparisons) {
        std::string line = format(
            "  %-8s stations only %d of %zu; along the path %d of %zu (%d "
            "samples); by class along the path (gain over stations only):",
            (std::string(to_string(c.configuration)) + ":").c_str(), c.stations,
            bundle.scenario.changes.size(), c.continuous, bundle.scenario.changes.size(),
            c.samples);
        for (const ClassComparison& k : c.classes) {
            line += format(" %s %d/%d (%+d)", k.name.c_str(), k.continuous, k.changes,
                           k.continuous - k.stations);
        }
        text += line + "\n";
        const ConfigurationResult& r =
            *std::find_if(study.configurations.begin(), study.configurations.end(),
                          [&](const ConfigurationResult& x) {
                              return x.configuration == c.configuration;
                          });
        for (const int i : c.recovered) {
            const ChangeOutcome& o = r.continuous_outcomes[i];
            text += format("    recovered %s (%s) at %.2f m by the %s camera\n",
                           o.change_id.c_str(),
                           o.observability_class.empty() ? "unclassified"
                                                         : o.observability_class.c_str(),
                           *o.distance, to_string(*o.resolved_by));
        }
        for (const int i : c.earlier) {
            text += format("    %s seen earlier: %.2f m instead of %.2f m\n",
                           r.continuous_outcomes[i].change_id.c_str(),
                           *r.continuous_outcomes[i].distance, *r.outcomes[i].distance);
        }
    }
    std::string verdict;
    for (const SensingComparison& c : comparisons) {
        verdict +=
            format("%s%s %s (incidence %+d, height %+d)", verdict.empty() ? "" : "; ",
                   to_string(c.configuration), to_string(c.verdict()),
                   c.gained("incidence"), c.gained("height"));
    }
    return text +
           "  the paper's \"recovers one incidence-class change, height unchanged\": " +
           verdict + "\n";
}

}  // namespace

std::string study_summary(const StudyResult& study, const SceneBundle& bundle) {
    std::string text = format(
        "deltaseek study: %s, %zu changes, %lld candidate base poses, start (%.3f, "
        "%.3f)\n",
        study.scene_name.c_str(), bundle.scenario.changes.size(),
        static_cast<long long>(study.poses.candidates.base_pose_count()), study.start.x(),
        study.start.y());
    for (const ConfigurationResult& r : study.configurations) {
        const char* name = to_string(r.configuration);
        // Per observability class, in first-appearance order.
        std::vector<std::string> classes;
        std::map<std::string, std::pair<int, int>> per_class;
        for (const ChangeOutcome& o : r.outcomes) {
            const std::string key =
                o.observability_class.empty() ? "unclassified" : o.observability_class;
            if (!per_class.count(key)) classes.push_back(key);
            per_class[key].second += 1;
            per_class[key].first += o.detected ? 1 : 0;
        }
        text += format(
            "\n%s route: observes %d of %zu (%s, %.2f m driven of the %.1f m budget)\n",
            name, r.detected, r.outcomes.size(),
            stops_and_viewpoints(study, r.route).c_str(), r.route.budget_used,
            study.budget);
        std::string line = "  by class:";
        for (const std::string& c : classes) {
            line +=
                format(" %s %d/%d", c.c_str(), per_class[c].first, per_class[c].second);
        }
        text += line + "\n";
        for (std::size_t i = 0; i < r.outcomes.size(); ++i) {
            const ChangeOutcome& o = r.outcomes[i];
            if (o.detected) {
                text += format("  %-24s seen at %6.2f m by the %s camera (best V %.3f)\n",
                               o.change_id.c_str(), *o.distance,
                               to_string(*o.resolved_by), o.best_visibility);
            } else if (o.miss == MissReason::kCapability) {
                text += format(
                    "  %-24s missed: capability limit, no admissible %s pose of %zu\n",
                    o.change_id.c_str(), name, pose_total(study, r.configuration));
            } else {
                text += format(
                    "  %-24s missed: routing outcome, admissible from %d of %zu %s "
                    "poses; "
                    "the route reached none\n",
                    o.change_id.c_str(), admissible_poses(study, r.configuration, i),
                    pose_total(study, r.configuration), name);
            }
        }
    }
    text += continuous_summary(study, bundle);
    std::string seen;
    for (std::size_t i = 0; i < bundle.scenario.changes.size(); ++i) {
        if (study.chassis_capability.admissible_counts[i] > 0) {
            seen += (seen.empty() ? "" : ", ") + bundle.scenario.changes[i].id;
        }
    }
    text += format("\nchassis capability: %s\n", seen.empty() ? "none" : seen.c_str());
    if (study.median_chassis && study.median_wrist) {
        text += format(
            "median distance to first observation (changes both routes see): wrist %.1f "
            "m, chassis %.1f m\n",
            *study.median_wrist, *study.median_chassis);
    }
    if (study.paths.pairs == 0) {
        text += format(
            "drivable / straight-line distance: no reachable pair (%d unreachable)\n",
            study.paths.unreachable_pairs);
    } else if (study.paths.unreachable_pairs > 0) {
        text += format(
            "drivable / straight-line distance over the %d reachable pairs (%d "
            "unreachable "
            "left out): mean %.3f, SD %.3f, max %.2f\n",
            study.paths.pairs, study.paths.unreachable_pairs, study.paths.mean_ratio,
            study.paths.sd_ratio, study.paths.max_ratio);
    } else {
        text += format(
            "drivable / straight-line distance over %d pairs: mean %.3f, SD %.3f, max "
            "%.2f\n",
            study.paths.pairs, study.paths.mean_ratio, study.paths.sd_ratio,
            study.paths.max_ratio);
    }
    text += format("vertical reach: chassis %.3f m, wrist %.3f m",
                   study.envelope.chassis.reach, study.envelope.wrist_reach);
    if (study.envelope.ceiling) {
        text += format(", ceiling %.3f m, wrist-only band %.3f m",
                       *study.envelope.ceiling, *study.envelope.band);
    }
    return text + "\n";
}

}  // namespace deltaseek
