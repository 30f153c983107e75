#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "deltaseek/candidate_poses.h"
#include "deltaseek/change_sampler.h"
#include "deltaseek/configuration.h"
#include "deltaseek/robot.h"
#include "deltaseek/scene_bundle.h"
#include "deltaseek/travel_costs.h"
#include "deltaseek/visibility.h"

namespace deltaseek {

// Which arm postures the viewpoints use (reference-pipeline §11 `--fixed-sensor`): all
// of the robot's, or `forward` only (the "arm frozen" baseline).
enum class ArmSetting { kAll, kForward };
const char* to_string(ArmSetting arm);  // "all", "forward"

// How ties between equally good candidates are broken: index order (PlanningProblem's
// default), or in addition K seeded random orders whose spread is reported.
enum class TieBreak { kIndex, kRandom };

// The budget shares of the §11 table, of the absolute budget (shared by all planners).
inline constexpr double kCompareShares[4] = {0.25, 0.5, 0.75, 1.0};
inline constexpr int kCurvePoints = 121;  // linspace(0, budget, 121)

// `deltaseek compare` (docs/compare.md): every planner on every seed's scenario.
struct ComparisonOptions {
    // true: each seed samples a scenario from the nominal scene (`generate scenario`
    // with `sampler`, its seed replaced); false: one run per planner on the bundle's
    // own scenario (seeds ignored; the run's seed is the scenario's).
    bool sample_scenarios = true;
    std::vector<int> seeds{5, 6, 7, 8, 9};
    SamplerOptions sampler = [] {
        SamplerOptions o;
        o.density = 0.2;
        o.unexpected_rate = 0.05;
        return o;
    }();
    double budget = 60.0;               // metres, the planner's (start leg included)
    CandidateOptions candidates = [] {  // room, inflation, yaws
        CandidateOptions o;
        o.spacing = 1.5;
        return o;
    }();
    CameraIntrinsics camera;  // both cameras; far 5 in the experiment
    Configuration sensors = Configuration::kBoth;
    std::vector<ArmSetting> arms{ArmSetting::kAll};
    std::vector<TravelModel> distances{TravelModel::kGrid};
    // nullopt: the base minimising (x, |y|) (§11 step 5); else the base nearest to it
    // (squared Euclidean, first on ties), which must lie in a free cell of the grid.
    std::optional<Eigen::Vector2d> start;
    std::vector<std::string> planners;  // empty: planner_names()
    TieBreak tie_break = TieBreak::kIndex;
    int tie_seeds = 20;  // K random tie orders with kRandom
    int threads = 1;     // the result does not depend on it
    VisibilityOptions visibility;
    // Called as the work goes, from the caller's thread only: the stage ("pose
    // visibility", "scenarios", "runs") and done of total in it. Does not change the
    // result.
    std::function<void(const std::string& stage, std::int64_t done, std::int64_t total)>
        progress;
};

struct ComparisonRun {
    std::string planner;
    ArmSetting arm = ArmSetting::kAll;
    TravelModel distance = TravelModel::kGrid;
    int seed = 0;
    int tie_seed = 0;    // 0: index order; k: the random tie order of tie seed k
    std::string status;  // to_string(PlanStatus)
    double spent = 0.0;  // the planner's budget_used, start leg included
    int found = 0;       // detected changes
    int deviations = 0;  // the scenario's changes
    int viewpoints = 0;  // stations of the route
    int at_budget[4] = {0, 0, 0, 0};  // detections at distance <= budget * share + 1e-9
    // 100 * #{distance_at_detection <= g} / deviations at g = linspace(0, budget, 121);
    // distances exclude the start leg and use the planner's travel model.
    std::vector<double> curve;
    double final_rate = 0.0;  // 100 * round(found / deviations, 6)
    // The distinct bases in visiting order (consecutive repeats merged): the first is
    // where the route starts, the second its first move.
    std::vector<Eigen::Vector2d> bases;
};

struct TieSpread {
    double min = 0.0, median = 0.0, max = 0.0;  // percent, of final_mean over seeds
};

struct ComparisonSummary {
    std::string planner;
    ArmSetting arm = ArmSetting::kAll;
    TravelModel distance = TravelModel::kGrid;
    double final_mean = 0.0;                   // percent, over seeds
    double final_sd = 0.0;                     // population SD
    std::vector<double> grid;                  // kCurvePoints budgets
    std::vector<double> curve_mean, curve_sd;  // per grid point, percent
    std::optional<TieSpread> tie_spread;       // with TieBreak::kRandom
};

struct ComparisonResult {
    std::string scene;
    std::vector<int> seeds;  // as run (the scenario's seed without sampling)
    double budget = 0.0;
    Eigen::Vector2d start = Eigen::Vector2d::Zero();
    int positions = 0, base_poses = 0;
    std::vector<ComparisonRun> runs;  // arm, distance, planner, seed order
    // With TieBreak::kRandom: the runs of every random tie order (tie seed 1..K within
    // each seed); not in the JSON, in the CSV.
    std::vector<ComparisonRun> tie_runs;
    std::vector<ComparisonSummary> summary;  // arm, distance, planner order
};

// The scene source `--storey-seed N`: the synthetic storey of `generate storey --seed N`
// (default StoreyOptions) as nominal and actual scene, no changes, named
// "storey_seed_N"; run_comparison samples the scenarios.
SceneBundle storey_scene(long long seed);

// The tie order of tie seed k (1-based): a Fisher-Yates permutation of 0..n-1 drawn
// with std::mt19937_64(k) (j = rng() % (i + 1), i from n-1 down), as a rank per index.
std::vector<int> tie_order(int n, int seed);

// Runs the comparison. The pose set, planner visibility (nominal model) and travel
// costs are built once per arm setting and shared by every planner and seed; each
// seed's scenario changes only the actual scene. Each route becomes a trajectory of its
// viewpoints' active cameras (wrist before chassis) replayed with detect_along against
// the actual scene (reference-pipeline §8, §10). Throws InputError for an unknown
// planner ("--planners: ..."), no seed, a budget <= 0, a start in no free cell, a
// scene with no free base position. Deterministic at any thread count.
ComparisonResult run_comparison(const SceneBundle& bundle, const Robot& robot,
                                const ComparisonOptions& options);

// Fills result.summary from result.runs and result.tie_runs (`ties` random tie orders
// per run, 0 with TieBreak::kIndex), as run_comparison does: how the merge of a
// sharded comparison (one share of the seeds per shard) summarises the runs of all
// seeds. Throws std::invalid_argument when the run counts do not fit the seeds.
void summarize_comparison(ComparisonResult& result, int ties);

// The seeds a comparison runs: options.seeds when it samples scenarios, else the seed
// of the bundle's one scenario.
std::vector<int> comparison_seeds(const SceneBundle& bundle,
                                  const ComparisonOptions& options);

// Random tie orders per run: options.tie_seeds with TieBreak::kRandom, else 0.
int random_tie_orders(const ComparisonOptions& options);

// Output: the §11 table (markdown) and a CSV of runs. The JSON of docs/compare.md,
// with its provenance header, is comparison_json() in deltaseek/comparison_report.h.
std::string comparison_table(const ComparisonResult& result);
std::string comparison_csv(const ComparisonResult& result);

}  // namespace deltaseek
