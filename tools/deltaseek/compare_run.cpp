#include "compare_run.h"

#include <cstdlib>
#include <iostream>

#include <deltaseek/comparison_report.h>

#include "io/atomic_file.h"

#include "option_checks.h"
#include "scene_options.h"

namespace deltaseek::cli {
namespace {

// "5..9", "5,7,9" or "5": the seeds in order. Throws InputError for an empty range.
std::vector<int> parse_seeds(const std::string& text) {
    const auto whole = [&text](const std::string& part) {
        char* end = nullptr;
        const long long v = std::strtoll(part.c_str(), &end, 10);
        if (part.empty() || *end != '\0' || v < 0 || v > 2147483647LL) {
            throw InputError("--seeds",
                             "expected FIRST..LAST or a comma list of whole "
                             "numbers from 0 to 2147483647, got '" +
                                 text + "'");
        }
        return static_cast<int>(v);
    };
    std::vector<int> seeds;
    const std::size_t dots = text.find("..");
    if (dots != std::string::npos) {
        const int first = whole(text.substr(0, dots));
        const int last = whole(text.substr(dots + 2));
        for (long long s = first; s <= last; ++s) seeds.push_back(static_cast<int>(s));
    } else {
        std::size_t begin = 0;
        while (begin <= text.size()) {
            std::size_t end = text.find(',', begin);
            if (end == std::string::npos) end = text.size();
            seeds.push_back(whole(text.substr(begin, end - begin)));
            begin = end + 1;
        }
    }
    if (seeds.empty())
        throw InputError("--seeds", "the seed range '" + text + "' is empty");
    return seeds;
}

std::vector<std::string> split_list(const std::string& text) {
    std::vector<std::string> items;
    std::size_t begin = 0;
    while (begin <= text.size()) {
        std::size_t end = text.find(',', begin);
        if (end == std::string::npos) end = text.size();
        if (end > begin) items.push_back(text.substr(begin, end - begin));
        begin = end + 1;
    }
    return items;
}

std::string joined(const std::vector<int>& seeds) {
    std::string text;
    for (const int seed : seeds) text += (text.empty() ? "" : ",") + std::to_string(seed);
    return text;
}

}  // namespace

// What changes the comparison's runs: the scene's and robot's files, hashed, and every
// option but --threads, --out, --json and --shard (docs/compare.md).
Provenance compare_provenance(const CompareOptions& options, const SceneBundle& bundle,
                              const Robot& robot, const ComparisonOptions& compare) {
    Provenance provenance = provenance_of("compare", bundle, robot);
    provenance.add_option("source", std::string(!options.manifest.empty()    ? "manifest"
                                                : !options.scene_dir.empty() ? "scene"
                                                                             : "storey"));
    if (!options.storey_seed.empty())
        provenance.add_option("storey_seed", options.storey_seed);
    provenance.add_option("seeds", joined(comparison_seeds(bundle, compare)));
    provenance.add_option("density", options.density);
    provenance.add_option("unexpected_rate", options.unexpected_rate);
    provenance.add_option("budget", options.budget);
    provenance.add_option("spacing", options.spacing);
    provenance.add_option("far", options.far);
    provenance.add_option("sensors", options.sensors);
    provenance.add_option("arm", options.arm);
    provenance.add_option("distance", options.distance);
    if (options.start.empty()) {
        provenance.add_option("start", std::string("westmost"));
    } else {
        provenance.add_option("start", options.start);
    }
    provenance.add_option("planners", options.planners);
    provenance.add_option("tie_break", options.tie_break);
    provenance.add_option("tie_seeds", std::int64_t{options.tie_seeds});
    return provenance;
}

const char* compare_description() {
    return "Every planner on every seed's sampled scenario (reference-pipeline §11): "
           "each route replayed against the actual scene as §10 does (distance without "
           "the start leg, the planner's travel model), the table of spent, found and "
           "detections within 25/50/75/100 % of the budget, and over seeds the detection "
           "curve on 121 budget points with mean and population SD (docs/compare.md). "
           "Exit status 2 on bad input, with nothing written.\n"
           "Example (the 5-seed experiment):\n"
           "  deltaseek compare --storey-seed 1 --seeds 5..9 --sensors wrist --arm both "
           "--distance both --json";
}

void add_compare_options(CLI::App& command, CompareOptions& options) {
    command.add_option("--manifest", options.manifest,
                       "Nominal manifest YAML; with --scenario, one run per planner on "
                       "that scenario (--seeds unused)");
    command.add_option("--scenario", options.scenario, "Change scenario YAML");
    command.add_option("--scene", options.scene_dir,
                       "Scene folder: its nominal model, scenarios sampled per seed");
    command.add_option("--storey-seed", options.storey_seed,
                       "Generate the synthetic storey with this seed (`generate "
                       "storey`) and sample scenarios on it");
    command
        .add_option("--seeds", options.seeds,
                    "Scenario seeds: FIRST..LAST or a comma list")
        ->capture_default_str();
    command.add_option("--density", options.density, "Share of the elements that change")
        ->capture_default_str()
        ->check(finite_in_range(0.0, 1.0));
    command
        .add_option("--unexpected-rate", options.unexpected_rate,
                    "Unexpected objects per element")
        ->capture_default_str()
        ->check(finite_in_range(0.0, 10.0));
    command.add_option("--budget", options.budget, "Travel budget, metres (> 0)")
        ->capture_default_str();
    command.add_option("--spacing", options.spacing, "Candidate grid spacing, metres")
        ->capture_default_str()
        ->check(positive_in_range(0.01, 1000.0));
    command.add_option("--far", options.far, "Axial far cutoff of the cameras, metres")
        ->capture_default_str()
        ->check(positive_in_range(0.01, 1000.0));
    command.add_option("--sensors", options.sensors, "chassis, wrist or both")
        ->capture_default_str()
        ->check(CLI::IsMember({"chassis", "wrist", "both"}));
    command
        .add_option("--arm", options.arm,
                    "all (every posture), forward (arm frozen) or both")
        ->capture_default_str()
        ->check(CLI::IsMember({"all", "forward", "both"}));
    command.add_option("--distance", options.distance, "grid, euclidean or both")
        ->capture_default_str()
        ->check(CLI::IsMember({"grid", "euclidean", "both"}));
    command
        .add_option("--start", options.start,
                    "Start at the base nearest to X Y (default: the westmost base, "
                    "then the one nearest y = 0)")
        ->expected(2)
        ->check(finite_in_range(-kCoordinateLimit, kCoordinateLimit));
    command.add_option("--planners", options.planners,
                       "Comma list (default: deviation-seeking,coverage,frontier,"
                       "goal-directed)");
    command
        .add_option("--tie-break", options.tie_break,
                    "index, or random: also K seeded random tie orders, spread "
                    "reported")
        ->capture_default_str()
        ->check(CLI::IsMember({"index", "random"}));
    command.add_option("--tie-seeds", options.tie_seeds, "K, with --tie-break random")
        ->capture_default_str()
        ->check(CLI::Range(1, 1000));
    add_threads_option(command, options.threads);
    command.add_option(
        "--out", options.out,
        "Write the report (compare.json, compare.csv, compare.md, index.html, "
        "figure_compare_curves.svg and, with --arm both, figure_compare_arm.svg) into "
        "folder DIR, atomically (created when missing); the table or JSON still goes "
        "to stdout");
    command.add_flag("--json", options.json, "Print the JSON instead of the table");
    add_progress_options(command, options.quiet);
}

void show_comparison_progress(ProgressLine& line, ComparisonOptions& comparison) {
    if (!line.enabled()) return;
    comparison.progress = [&line](const std::string& stage, std::int64_t done,
                                  std::int64_t total) {
        line.start("compare: " + stage);
        line.update(done, total);
    };
}

CompareInputs compare_inputs(const CompareOptions& options) {
    const int sources = (options.manifest.empty() ? 0 : 1) +
                        (options.scene_dir.empty() ? 0 : 1) +
                        (options.storey_seed.empty() ? 0 : 1);
    if (sources != 1) {
        throw InputError("--storey-seed",
                         "give exactly one of --manifest with "
                         "--scenario, --scene DIR or --storey-seed N");
    }
    CompareInputs inputs;
    ComparisonOptions& compare = inputs.comparison;
    SceneBundle& bundle = inputs.bundle;
    if (!options.manifest.empty()) {
        if (options.scenario.empty())
            throw InputError("--scenario", "--manifest needs --scenario");
        bundle = load_scene_files(options.manifest, options.scenario);
        compare.sample_scenarios = false;
    } else if (!options.scene_dir.empty()) {
        bundle = load_scene_folder(options.scene_dir);
    } else {
        char* end = nullptr;
        const long long seed = std::strtoll(options.storey_seed.c_str(), &end, 10);
        if (*end != '\0' || seed < 0) {
            throw InputError("--storey-seed", "must be a whole number >= 0, got '" +
                                                  options.storey_seed + "'");
        }
        bundle = storey_scene(seed);
    }
    if (compare.sample_scenarios) compare.seeds = parse_seeds(options.seeds);
    inputs.robot =
        load_robot(bundle.robot_path.empty() ? default_robot_path() : bundle.robot_path);
    compare.sampler.density = options.density;
    compare.sampler.unexpected_rate = options.unexpected_rate;
    compare.budget = options.budget;
    compare.candidates.spacing = options.spacing;
    compare.candidates.inflation = inputs.robot.circumscribed_radius;
    compare.camera = inputs.robot.camera;
    if (!(options.far > compare.camera.near)) {
        throw InputError("--far", "must be beyond the camera's near plane at " +
                                      readable_number(compare.camera.near) + " m, got '" +
                                      readable_number(options.far) + "'");
    }
    compare.camera.far = options.far;
    compare.sensors = options.sensors == "chassis" ? Configuration::kChassis
                      : options.sensors == "wrist" ? Configuration::kWrist
                                                   : Configuration::kBoth;
    compare.arms = options.arm == "both"
                       ? std::vector{ArmSetting::kAll, ArmSetting::kForward}
                   : options.arm == "forward" ? std::vector{ArmSetting::kForward}
                                              : std::vector{ArmSetting::kAll};
    compare.distances = options.distance == "both"
                            ? std::vector{TravelModel::kGrid, TravelModel::kEuclidean}
                        : options.distance == "euclidean"
                            ? std::vector{TravelModel::kEuclidean}
                            : std::vector{TravelModel::kGrid};
    if (!options.start.empty())
        compare.start = Eigen::Vector2d(options.start[0], options.start[1]);
    compare.planners = split_list(options.planners);
    compare.tie_break =
        options.tie_break == "random" ? TieBreak::kRandom : TieBreak::kIndex;
    compare.tie_seeds = options.tie_seeds;
    compare.threads = thread_count(options.threads);

    return inputs;
}

void emit_comparison(bool json, const std::string& out, const Provenance& provenance,
                     const ComparisonResult& result) {
    const std::string text =
        json ? comparison_json(provenance, result) : comparison_table(result);
    if (!out.empty()) {
        std::string dir = out;
        while (dir.size() > 1 && dir.back() == '/') dir.pop_back();
        write_folder_atomically(dir, comparison_files(provenance, result));
    }
    std::cout << text;
}

}  // namespace deltaseek::cli
