#pragma once

#include <string>
#include <vector>

#include "deltaseek/from_string.h"
#include "deltaseek/study.h"

namespace deltaseek {

// The paper's statement on continuous sensing, as a study reads it: it holds, it does
// not hold, or there is nothing to recover (the stations already observe every change).
enum class SensingVerdict { kHolds, kDoesNotHold, kNothingToRecover };
const char* to_string(SensingVerdict verdict);  // "holds", "does not hold", ...
template <>
SensingVerdict from_string<SensingVerdict>(std::string_view text);

// Continuous sensing beside the stations-only result of the same route, for the
// summary, study.md and the distance figure (one reading, three views).
struct ClassComparison {
    std::string name;  // observability class, "unclassified" when none is given
    int changes = 0;
    int stations = 0;    // observed at stations
    int continuous = 0;  // observed by continuous sensing
};

struct SensingComparison {
    Configuration configuration = Configuration::kChassis;
    int samples = 0;
    int stations = 0;
    int continuous = 0;
    std::vector<ClassComparison> classes;  // first-appearance order
    std::vector<int> recovered;            // changes seen continuously, not at stations
    std::vector<int> earlier;  // seen both ways, continuously at a shorter distance
    // The paper's statement: continuous sensing recovers one incidence-class change
    // and leaves the height result unchanged.
    bool paper_claim_holds() const;
    // kNothingToRecover when the stations already observe every change.
    SensingVerdict verdict() const;
    int gained(const std::string& observability_class) const;
};

// One entry per configuration that sensed continuously; empty for a stations-only
// study.
std::vector<SensingComparison> compare_sensing(const StudyResult& study);

}  // namespace deltaseek
