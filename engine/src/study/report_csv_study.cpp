#include <cstdio>
#include <string>

#include "deltaseek/study_report.h"
#include "text_cells.h"

namespace deltaseek {
namespace {

using textfmt::csv_cell;
using textfmt::fixed;

int admissible_poses(const StudyResult& result, Configuration configuration, int change) {
    int sum = 0;
    const auto add = [&](const Capability& capability) {
        if (change < static_cast<int>(capability.admissible_counts.size())) {
            sum += capability.admissible_counts[change];
        }
    };
    if (configuration != Configuration::kWrist) add(result.chassis_capability);
    if (configuration != Configuration::kChassis) add(result.wrist_capability);
    return sum;
}

}  // namespace

std::string study_csv(const StudyResult& result, const SceneBundle& /*bundle*/,
                      const Robot& /*robot*/) {
    std::string csv =
        "configuration,deviation,class,type,detected,distance_m,resolved_by,"
        "best_visible_fraction,miss,admissible_poses\n";
    for (const ConfigurationResult& r : result.configurations) {
        for (int c = 0; c < static_cast<int>(r.outcomes.size()); ++c) {
            const ChangeOutcome& o = r.outcomes[c];
            csv += std::string(to_string(r.configuration)) + "," + csv_cell(o.change_id) +
                   "," + csv_cell(o.observability_class) + "," + to_string(o.type) + "," +
                   (o.detected ? "true" : "false") + "," +
                   (o.distance ? fixed(*o.distance, 4) : "") + "," +
                   (o.resolved_by ? to_string(*o.resolved_by) : "") + "," +
                   fixed(o.best_visibility, 4) + "," +
                   (o.miss ? to_string(*o.miss) : "") + "," +
                   std::to_string(admissible_poses(result, r.configuration, c)) + "\n";
        }
    }
    return csv;
}

}  // namespace deltaseek
