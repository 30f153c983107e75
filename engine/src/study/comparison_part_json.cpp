// The compare part file (every run of one share of the seeds, exactly) and its merge.
#include <limits>
#include <stdexcept>

#include "deltaseek/error.h"
#include "study/comparison_part.h"
#include "study/part_json.h"

namespace deltaseek {

using part_json::json;
using part_json::PartReader;

namespace {

json run_json(const ComparisonRun& run) {
    json bases = json::array();
    for (const Eigen::Vector2d& xy : run.bases) bases.push_back({xy.x(), xy.y()});
    return {{"planner", run.planner},
            {"arm", to_string(run.arm)},
            {"distance", to_string(run.distance)},
            {"seed", run.seed},
            {"tie_seed", run.tie_seed},
            {"status", run.status},
            {"spent", run.spent},
            {"found", run.found},
            {"deviations", run.deviations},
            {"viewpoints", run.viewpoints},
            {"at_budget", run.at_budget},
            {"curve", run.curve},
            {"final_rate", run.final_rate},
            {"bases", std::move(bases)}};
}

int small_whole(const PartReader& reader, const json& object, const char* key,
                const std::string& where) {
    const std::int64_t value = reader.whole(object, key, where);
    if (value > std::numeric_limits<int>::max())
        reader.fail("'" + where + key + "' is out of range");
    return static_cast<int>(value);
}

std::vector<double> numbers(const PartReader& reader, const json& object, const char* key,
                            const std::string& where) {
    std::vector<double> values;
    for (const json& x : reader.array(object, key, where)) {
        if (!x.is_number()) reader.fail("'" + where + key + "' must hold numbers");
        values.push_back(x.get<double>());
    }
    return values;
}

Eigen::Vector2d xy_of(const PartReader& reader, const json& value,
                      const std::string& name) {
    if (!value.is_array() || value.size() != 2 || !value[0].is_number() ||
        !value[1].is_number())
        reader.fail("'" + name + "' must be [x, y]");
    return {value[0].get<double>(), value[1].get<double>()};
}

ComparisonRun run_of(const PartReader& reader, const json& node,
                     const std::string& where) {
    ComparisonRun run;
    run.planner = reader.text(node, "planner", where);
    const std::string arm = reader.text(node, "arm", where);
    if (arm != "all" && arm != "forward")
        reader.fail("'" + where + "arm' must be all or forward, got '" + arm + "'");
    run.arm = arm == "all" ? ArmSetting::kAll : ArmSetting::kForward;
    try {
        run.distance = travel_model_from_string(reader.text(node, "distance", where));
    } catch (const ArgumentError& e) {
        reader.fail("'" + where + "distance': " + e.message());
    }
    run.seed = small_whole(reader, node, "seed", where);
    run.tie_seed = small_whole(reader, node, "tie_seed", where);
    run.status = reader.text(node, "status", where);
    run.spent = reader.number(node, "spent", where);
    run.found = small_whole(reader, node, "found", where);
    run.deviations = small_whole(reader, node, "deviations", where);
    run.viewpoints = small_whole(reader, node, "viewpoints", where);
    const json& at = reader.array(node, "at_budget", where);
    if (at.size() != 4) reader.fail("'" + where + "at_budget' needs 4 counts");
    for (int k = 0; k < 4; ++k)
        run.at_budget[k] = static_cast<int>(reader.whole(at[k], where + "at_budget"));
    run.curve = numbers(reader, node, "curve", where);
    if (run.curve.size() != static_cast<std::size_t>(kCurvePoints))
        reader.fail("'" + where + "curve' needs " + std::to_string(kCurvePoints) +
                    " points");
    run.final_rate = reader.number(node, "final_rate", where);
    const json& bases = reader.array(node, "bases", where);
    for (std::size_t i = 0; i < bases.size(); ++i)
        run.bases.push_back(
            xy_of(reader, bases[i], where + "bases[" + std::to_string(i) + "]"));
    return run;
}

std::vector<ComparisonRun> runs_of(const PartReader& reader, const json& result,
                                   const char* key) {
    std::vector<ComparisonRun> runs;
    const json& nodes = reader.array(result, key, "result.");
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        runs.push_back(
            run_of(reader, nodes[i],
                   std::string("result.") + key + "[" + std::to_string(i) + "]."));
    }
    return runs;
}

std::vector<int> seeds_of(const PartReader& reader, const json& object, const char* key,
                          const std::string& where) {
    std::vector<int> seeds;
    const json& nodes = reader.array(object, key, where);
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        const std::int64_t s =
            reader.whole(nodes[i], where + key + "[" + std::to_string(i) + "]");
        if (s > std::numeric_limits<int>::max())
            reader.fail("'" + where + key + "' out of range");
        seeds.push_back(static_cast<int>(s));
    }
    return seeds;
}

// The runs of `part` for settings [setting, setting + 1): seeds x (1 or ties).
template <class Out>
void append_setting(Out& out, const std::vector<ComparisonRun>& runs, std::size_t setting,
                    std::size_t per_setting) {
    out.insert(out.end(),
               runs.begin() + static_cast<std::ptrdiff_t>(setting * per_setting),
               runs.begin() + static_cast<std::ptrdiff_t>((setting + 1) * per_setting));
}

}  // namespace

std::string comparison_content_hash(const Provenance& provenance, int shard_count) {
    return part_json::content_hash(kComparisonPartFormat, kComparisonPartVersion,
                                   provenance, "", shard_count);
}

std::string comparison_part_json(const ComparisonPartFile& part) {
    json doc =
        part_json::part_header_json(kComparisonPartFormat, kComparisonPartVersion, part);
    doc["provenance"] = part_json::provenance_json(part.provenance);
    doc["seeds"] = part.seeds;
    doc["ties"] = part.ties;
    const ComparisonResult& r = part.result;
    json runs = json::array();
    for (const ComparisonRun& run : r.runs) runs.push_back(run_json(run));
    json tie_runs = json::array();
    for (const ComparisonRun& run : r.tie_runs) tie_runs.push_back(run_json(run));
    doc["result"] = {{"scene", r.scene},         {"seeds", r.seeds},
                     {"budget", r.budget},       {"start", {r.start.x(), r.start.y()}},
                     {"positions", r.positions}, {"base_poses", r.base_poses},
                     {"runs", std::move(runs)},  {"tie_runs", std::move(tie_runs)}};
    return doc.dump(2) + "\n";
}

ComparisonPartFile parse_comparison_part(const std::string& path,
                                         const std::string& text) {
    const json doc = part_json::parse(path, text);
    const PartReader reader(path);
    ComparisonPartFile part;
    static_cast<PartHeader&>(part) = part_json::read_part_header(
        reader, doc, kComparisonPartFormat, kComparisonPartVersion, "compare",
        "deltaseek compare");
    part.seeds = seeds_of(reader, doc, "seeds", "");
    part.ties = small_whole(reader, doc, "ties", "");
    const json& result = reader.field(doc, "result", "");
    ComparisonResult& r = part.result;
    r.scene = reader.text(result, "scene", "result.");
    r.seeds = seeds_of(reader, result, "seeds", "result.");
    r.budget = reader.number(result, "budget", "result.");
    r.start = xy_of(reader, reader.field(result, "start", "result."), "result.start");
    r.positions = small_whole(reader, result, "positions", "result.");
    r.base_poses = small_whole(reader, result, "base_poses", "result.");
    r.runs = runs_of(reader, result, "runs");
    r.tie_runs = runs_of(reader, result, "tie_runs");
    if (r.seeds.empty() || r.runs.size() % r.seeds.size() != 0 ||
        r.tie_runs.size() != r.runs.size() * static_cast<std::size_t>(part.ties)) {
        reader.fail("'result' holds " + std::to_string(r.runs.size()) + " runs and " +
                    std::to_string(r.tie_runs.size()) + " tie runs, which do not fit " +
                    std::to_string(r.seeds.size()) + " seeds and " +
                    std::to_string(part.ties) + " tie orders");
    }
    if (part.content_hash != comparison_content_hash(part.provenance, part.share.count))
        reader.fail("'content_hash' does not match the inputs and options it lists");
    return part;
}

ComparisonResult merge_comparison_parts(const std::vector<std::string>& paths,
                                        const std::vector<ComparisonPartFile>& parts) {
    if (paths.size() != parts.size()) {
        throw std::invalid_argument(
            "merge_comparison_parts: " + std::to_string(paths.size()) + " paths for " +
            std::to_string(parts.size()) + " parts");
    }
    std::vector<const PartHeader*> heads;
    for (const ComparisonPartFile& part : parts) heads.push_back(&part);
    const std::vector<std::size_t> file_of_shard = part_json::order_parts(paths, heads);
    const ComparisonPartFile& head = parts[file_of_shard[0]];
    const std::size_t settings = head.result.runs.size() / head.result.seeds.size();
    for (std::size_t k = 0; k < file_of_shard.size(); ++k) {
        const std::size_t i = file_of_shard[k];
        const ComparisonPartFile& part = parts[i];
        const ComparisonResult& r = part.result;
        const BaseRange range =
            range_of_share(static_cast<std::int64_t>(part.seeds.size()),
                           {static_cast<int>(k), part.share.count});
        const std::vector<int> expected(part.seeds.begin() + range.first,
                                        part.seeds.begin() + range.end);
        if (part.seeds != head.seeds || part.ties != head.ties || r.seeds != expected) {
            throw InputError(paths[i], "its seeds do not follow part " +
                                           std::to_string(k) + " of the seeds of " +
                                           paths[file_of_shard[0]]);
        }
        if (r.scene != head.result.scene || r.budget != head.result.budget ||
            r.start != head.result.start || r.positions != head.result.positions ||
            r.base_poses != head.result.base_poses ||
            r.runs.size() != settings * r.seeds.size()) {
            throw InputError(paths[i], "its scene, start or planners differ from " +
                                           paths[file_of_shard[0]] + "'s");
        }
    }
    ComparisonResult merged;
    merged.scene = head.result.scene;
    merged.seeds = head.seeds;
    merged.budget = head.result.budget;
    merged.start = head.result.start;
    merged.positions = head.result.positions;
    merged.base_poses = head.result.base_poses;
    const std::size_t ties = static_cast<std::size_t>(head.ties);
    for (std::size_t setting = 0; setting < settings; ++setting) {
        for (const std::size_t i : file_of_shard) {
            const ComparisonResult& r = parts[i].result;
            append_setting(merged.runs, r.runs, setting, r.seeds.size());
            append_setting(merged.tie_runs, r.tie_runs, setting, r.seeds.size() * ties);
        }
    }
    summarize_comparison(merged, head.ties);
    return merged;
}

}  // namespace deltaseek
