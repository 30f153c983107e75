#include <cmath>
#include <cstdio>
#include <cstring>
#include <set>
#include <sstream>

#include "deltaseek/comparison.h"
#include "io/rounded.h"

namespace deltaseek {
namespace {

const char* kShareKeys[4] = {"25%", "50%", "75%", "100%"};

double rounded(double x, int digits) { return rounded_to(x, digits); }

std::string fixed(double x, int digits) {
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", digits, rounded(x, digits));
    return text;
}

}  // namespace

std::string comparison_table(const ComparisonResult& result) {
    std::ostringstream out;
    out << "# Planner comparison: " << result.scene << "\n\n";
    out << "Budget " << fixed(result.budget, 1) << " m, start ("
        << fixed(result.start.x(), 3) << ", " << fixed(result.start.y(), 3) << "), "
        << result.positions << " positions, " << result.base_poses << " base poses.\n\n";
    out << "| arm | distance | seed | planner | spent | found";
    for (const double share : kCompareShares) {
        out << " | <= " << fixed(result.budget * share, 1) << " m";
    }
    out << " |\n|---|---|---:|---|---:|---:|---:|---:|---:|---:|\n";
    std::set<int> counts;
    for (const ComparisonRun& run : result.runs) {
        out << "| " << to_string(run.arm) << " | " << to_string(run.distance) << " | "
            << run.seed << " | " << run.planner << " | " << fixed(run.spent, 1) << " | "
            << run.found;
        for (const int n : run.at_budget) out << " | " << n;
        out << " |\n";
        counts.insert(run.deviations);
    }
    if (counts.size() == 1) {
        out << "\n(of " << *counts.begin() << " injected deviations)\n";
    } else {
        out << "\n(of";
        for (const int n : counts) out << " " << n;
        out << " injected deviations, depending on the seed)\n";
    }
    out << "\n| arm | distance | planner | final mean % | final SD %";
    const bool spread = !result.summary.empty() && result.summary[0].tie_spread;
    if (spread) out << " | ties min % | ties median % | ties max %";
    out << " |\n|---|---|---|---:|---:" << (spread ? "|---:|---:|---:" : "") << "|\n";
    for (const ComparisonSummary& s : result.summary) {
        out << "| " << to_string(s.arm) << " | " << to_string(s.distance) << " | "
            << s.planner << " | " << fixed(s.final_mean, 2) << " | "
            << fixed(s.final_sd, 2);
        if (s.tie_spread) {
            out << " | " << fixed(s.tie_spread->min, 2) << " | "
                << fixed(s.tie_spread->median, 2) << " | " << fixed(s.tie_spread->max, 2);
        }
        out << " |\n";
    }
    return out.str();
}

std::string comparison_csv(const ComparisonResult& result) {
    std::ostringstream out;
    out << "planner,arm,distance,seed,tie_seed,status,spent,found,deviations,viewpoints";
    for (const char* key : kShareKeys)
        out << ",at_" << std::string(key, std::strlen(key) - 1);
    out << ",final_rate,first_bases\n";
    std::vector<const ComparisonRun*> rows;
    for (const ComparisonRun& run : result.runs) rows.push_back(&run);
    for (const ComparisonRun& run : result.tie_runs) rows.push_back(&run);
    for (const ComparisonRun* row : rows) {
        const ComparisonRun& run = *row;
        out << run.planner << "," << to_string(run.arm) << "," << to_string(run.distance)
            << "," << run.seed << "," << run.tie_seed << "," << run.status << ","
            << fixed(run.spent, 6) << "," << run.found << "," << run.deviations << ","
            << run.viewpoints;
        for (const int n : run.at_budget) out << "," << n;
        // The first three bases, "x y" each, separated by ';'.
        out << "," << fixed(run.final_rate, 4) << ",";
        for (std::size_t b = 0; b < run.bases.size() && b < 3; ++b) {
            out << (b > 0 ? ";" : "") << fixed(run.bases[b].x(), 3) << " "
                << fixed(run.bases[b].y(), 3);
        }
        out << "\n";
    }
    return out.str();
}

}  // namespace deltaseek
