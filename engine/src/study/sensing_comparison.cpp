#include "study/sensing_comparison.h"

#include <algorithm>

#include "io/enum_names.h"

namespace deltaseek {

int SensingComparison::gained(const std::string& observability_class) const {
    for (const ClassComparison& c : classes) {
        if (c.name == observability_class) return c.continuous - c.stations;
    }
    return 0;
}

bool SensingComparison::paper_claim_holds() const {
    return gained("incidence") == 1 && gained("height") == 0;
}

const char* to_string(SensingVerdict verdict) {
    switch (verdict) {
        case SensingVerdict::kHolds:
            return "holds";
        case SensingVerdict::kDoesNotHold:
            return "does not hold";
        case SensingVerdict::kNothingToRecover:
            return "nothing to recover";
    }
    return "unknown";
}

template <>
SensingVerdict from_string<SensingVerdict>(std::string_view text) {
    return enum_from_string("SensingVerdict", text,
                            {SensingVerdict::kHolds, SensingVerdict::kDoesNotHold,
                             SensingVerdict::kNothingToRecover});
}

SensingVerdict SensingComparison::verdict() const {
    int changes = 0;
    for (const ClassComparison& c : classes) changes += c.changes;
    if (stations == changes) return SensingVerdict::kNothingToRecover;
    return paper_claim_holds() ? SensingVerdict::kHolds : SensingVerdict::kDoesNotHold;
}

std::vector<SensingComparison> compare_sensing(const StudyResult& study) {
    std::vector<SensingComparison> all;
    if (study.sensing != Sensing::kContinuous) return all;
    for (const ConfigurationResult& r : study.configurations) {
        SensingComparison c;
        c.configuration = r.configuration;
        c.samples = r.continuous_samples;
        c.stations = r.detected;
        c.continuous = r.continuous_detected;
        for (std::size_t i = 0; i < r.outcomes.size() && i < r.continuous_outcomes.size();
             ++i) {
            const ChangeOutcome& at = r.outcomes[i];
            const ChangeOutcome& along = r.continuous_outcomes[i];
            const std::string name =
                at.observability_class.empty() ? "unclassified" : at.observability_class;
            auto it =
                std::find_if(c.classes.begin(), c.classes.end(),
                             [&](const ClassComparison& k) { return k.name == name; });
            if (it == c.classes.end()) {
                c.classes.push_back({name});
                it = c.classes.end() - 1;
            }
            it->changes += 1;
            it->stations += at.detected ? 1 : 0;
            it->continuous += along.detected ? 1 : 0;
            if (along.detected && !at.detected)
                c.recovered.push_back(static_cast<int>(i));
            if (along.detected && at.detected && *along.distance < *at.distance) {
                c.earlier.push_back(static_cast<int>(i));
            }
        }
        all.push_back(std::move(c));
    }
    return all;
}

}  // namespace deltaseek
