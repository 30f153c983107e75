// Merging the parts of a sharded sweep: every check that makes the merge exact, then
// the parts appended in shard order.
#include <stdexcept>

#include "deltaseek/error.h"
#include "study/part_json.h"
#include "study/sweep_parts.h"

namespace deltaseek {
std::vector<ChangeLabel> change_labels(const Scenario& scenario) {
    std::vector<ChangeLabel> labels;
    labels.reserve(scenario.changes.size());
    for (const Change& change : scenario.changes)
        labels.push_back({change.id, change.observability_class, to_string(change.type)});
    return labels;
}

MergedSweep merge_sweep_parts(const std::vector<std::string>& paths,
                              const std::vector<SweepPartFile>& parts) {
    if (paths.size() != parts.size()) {
        throw std::invalid_argument("merge_sweep_parts: " + std::to_string(paths.size()) +
                                    " paths for " + std::to_string(parts.size()) +
                                    " parts");
    }
    std::vector<const PartHeader*> heads;
    for (const SweepPartFile& part : parts) heads.push_back(&part);
    const std::vector<std::size_t> file_of_shard = part_json::order_parts(paths, heads);

    const std::size_t first = file_of_shard[0];
    const SweepPartFile& head = parts[first];
    MergedSweep merged{head.provenance, head.changes, {}, 0.0};
    for (std::size_t k = 0; k < file_of_shard.size(); ++k) {
        const std::size_t i = file_of_shard[k];
        const SweepPartFile& part = parts[i];
        if (part.changes != head.changes || part.parts.size() != head.parts.size() ||
            part.base_poses != head.base_poses) {
            throw InputError(paths[i], "its changes or embodiments differ from " +
                                           paths[first] + "'s");
        }
        merged.seconds += part.seconds;
        if (k == 0) {
            merged.parts = part.parts;
            for (const SweepPart& p : merged.parts) {
                if (p.first_base == 0) continue;
                throw InputError(paths[i], std::string("the ") + to_string(p.sensor) +
                                               " base poses start at " +
                                               std::to_string(p.first_base) + ", not 0");
            }
            continue;
        }
        for (std::size_t e = 0; e < part.parts.size(); ++e) {
            try {
                merged.parts[e].append(part.parts[e]);
            } catch (const std::invalid_argument& error) {
                std::string what = error.what();
                const std::string prefix = "SweepPart::append: ";
                if (what.rfind(prefix, 0) == 0) what = what.substr(prefix.size());
                throw InputError(paths[i], part_json::part_name(part) +
                                               " does not follow part " +
                                               std::to_string(k) + " (" + what +
                                               "): the ranges overlap or leave a gap");
            }
        }
    }
    for (std::size_t e = 0; e < merged.parts.size(); ++e) {
        const SweepPart& p = merged.parts[e];
        if (p.end_base == head.base_poses[e]) continue;
        throw InputError(paths[file_of_shard.back()],
                         std::string("the ") + to_string(p.sensor) +
                             " base poses end at " + std::to_string(p.end_base) +
                             ", not at " + std::to_string(head.base_poses[e]));
    }
    return merged;
}

}  // namespace deltaseek
