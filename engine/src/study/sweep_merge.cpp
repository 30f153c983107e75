// Merging the parts of a sharded sweep: every check that makes the merge exact, then
// the parts appended in shard order.
#include <map>
#include <stdexcept>
#include <variant>

#include <nlohmann/json.hpp>

#include "deltaseek/build_info.h"
#include "deltaseek/error.h"
#include "deltaseek/sweep_parts.h"

namespace deltaseek {
namespace {

std::string option_text(const OptionValue& value) {
    return std::visit([](const auto& v) { return nlohmann::json(v).dump(); }, value);
}

std::string roles_of(const Provenance& provenance) {
    std::string roles;
    for (const InputFile& file : provenance.inputs)
        roles += (roles.empty() ? "" : ", ") + file.role;
    return roles;
}

std::string short_hash(const std::string& sha256) { return sha256.substr(0, 12); }

// What differs between the results-changing inputs of two parts, for the message
// that refuses to merge them: "the scenario file (sha256 1a2b.. vs 3c4d..)".
std::string differences(const SweepPartFile& a, const SweepPartFile& b) {
    std::vector<std::string> found;
    if (a.backend != b.backend)
        found.push_back("the backend (" + b.backend + " vs " + a.backend + ")");
    if (a.provenance.command != b.provenance.command) {
        found.push_back("the command (" + b.provenance.command + " vs " +
                        a.provenance.command + ")");
    }
    const auto& fa = a.provenance.inputs;
    const auto& fb = b.provenance.inputs;
    bool same_roles = fa.size() == fb.size();
    for (std::size_t i = 0; same_roles && i < fa.size(); ++i)
        same_roles = fa[i].role == fb[i].role;
    if (!same_roles) {
        found.push_back("the input files (" + roles_of(b.provenance) + " vs " +
                        roles_of(a.provenance) + ")");
    } else {
        for (std::size_t i = 0; i < fa.size(); ++i) {
            if (fa[i].sha256 == fb[i].sha256) continue;
            found.push_back("the " + fb[i].role + " file " + fb[i].path + " (sha256 " +
                            short_hash(fb[i].sha256) + " vs " + short_hash(fa[i].sha256) +
                            ")");
        }
    }
    std::map<std::string, std::string> options_a;
    for (const auto& [name, value] : a.provenance.options)
        options_a[name] = option_text(value);
    for (const auto& [name, value] : b.provenance.options) {
        const auto other = options_a.find(name);
        const std::string text = option_text(value);
        if (other == options_a.end()) {
            found.push_back("option " + name + " (" + text + " vs none)");
        } else if (other->second != text) {
            found.push_back("option " + name + " (" + text + " vs " + other->second +
                            ")");
        }
        if (other != options_a.end()) options_a.erase(other);
    }
    for (const auto& [name, text] : options_a)
        found.push_back("option " + name + " (none vs " + text + ")");
    std::string text;
    for (const std::string& f : found) text += (text.empty() ? "" : ", ") + f;
    return text.empty() ? "the order of its options" : text;
}

std::string part_name(const SweepPartFile& part) {
    return "part " + std::to_string(part.share.index + 1) + " of " +
           std::to_string(part.share.count);
}

}  // namespace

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
    if (parts.empty()) throw InputError("deltaseek merge", "no part files given");
    const BuildInfo& build = build_info();
    for (std::size_t i = 0; i < parts.size(); ++i) {
        if (parts[i].deltaseek_version != build.version ||
            parts[i].deltaseek_commit != build.commit) {
            throw InputError(paths[i], "written by deltaseek " +
                                           parts[i].deltaseek_version + " (commit " +
                                           parts[i].deltaseek_commit + "), this is " +
                                           build.version + " (commit " + build.commit +
                                           "): merge with the deltaseek that swept");
        }
    }

    // Shard order, whatever the order of the files (a glob's).
    const int count = parts[0].share.count;
    std::vector<int> file_of_shard(static_cast<std::size_t>(count), -1);
    for (std::size_t i = 0; i < parts.size(); ++i) {
        const SweepPartFile& part = parts[i];
        if (part.share.count != count) {
            throw InputError(paths[i], part_name(part) + ", but " + paths[0] + " is " +
                                           part_name(parts[0]));
        }
        int& slot = file_of_shard[static_cast<std::size_t>(part.share.index)];
        if (slot >= 0) {
            throw InputError(paths[i], part_name(part) + " again (" +
                                           paths[static_cast<std::size_t>(slot)] +
                                           " is that part too)");
        }
        slot = static_cast<int>(i);
    }
    const std::size_t first =
        static_cast<std::size_t>(file_of_shard[0] < 0 ? 0 : file_of_shard[0]);
    for (std::size_t i = 0; i < parts.size(); ++i) {
        if (parts[i].content_hash == parts[first].content_hash) continue;
        throw InputError(paths[i], "content hash differs from " + paths[first] +
                                       "'s: a sweep of other inputs; differing: " +
                                       differences(parts[first], parts[i]));
    }
    for (int k = 0; k < count; ++k) {
        if (file_of_shard[static_cast<std::size_t>(k)] >= 0) continue;
        throw InputError("deltaseek merge", "part " + std::to_string(k + 1) + " of " +
                                                std::to_string(count) + " is missing");
    }

    const SweepPartFile& head = parts[first];
    MergedSweep merged{head.provenance, head.changes, {}, 0.0};
    for (int k = 0; k < count; ++k) {
        const std::size_t i =
            static_cast<std::size_t>(file_of_shard[static_cast<std::size_t>(k)]);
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
                if (p.first_base != 0) {
                    throw InputError(paths[i], std::string("the ") + to_string(p.sensor) +
                                                   " base poses start at " +
                                                   std::to_string(p.first_base) +
                                                   ", not 0");
                }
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
                throw InputError(paths[i], part_name(part) + " does not follow part " +
                                               std::to_string(k) + " (" + what +
                                               "): the ranges overlap or leave a gap");
            }
        }
    }
    for (std::size_t e = 0; e < merged.parts.size(); ++e) {
        const SweepPart& p = merged.parts[e];
        if (p.end_base == head.base_poses[e]) continue;
        const std::size_t last = static_cast<std::size_t>(file_of_shard.back());
        throw InputError(paths[last], std::string("the ") + to_string(p.sensor) +
                                          " base poses end at " +
                                          std::to_string(p.end_base) + ", not at " +
                                          std::to_string(head.base_poses[e]));
    }
    return merged;
}

}  // namespace deltaseek
