#include <algorithm>

#include "deltaseek/scenario.h"

namespace deltaseek {

const char* to_string(ChangeType type) {
    switch (type) {
        case ChangeType::kUnexpected: return "unexpected";
        case ChangeType::kMissing: return "missing";
        case ChangeType::kDisplaced: return "displaced";
        case ChangeType::kRotated: return "rotated";
        case ChangeType::kResized: return "resized";
    }
    return "unknown";
}

Scene apply_scenario(const Scene& nominal, const Scenario& scenario) {
    Scene actual = nominal;
    actual.path.clear();
    for (const Change& change : scenario.changes) {
        if (change.type == ChangeType::kUnexpected) {
            actual.elements.push_back(*change.element);
            continue;
        }
        Element* element = actual.find(change.target);
        if (element == nullptr) continue;  // load_scenario has checked every target
        switch (change.type) {
            case ChangeType::kMissing:
                break;  // removed below, keeping the others in order
            case ChangeType::kDisplaced:
                element->pose.xyz += change.translation;
                break;
            case ChangeType::kRotated:
                element->pose.rpy += change.rotation;
                break;
            case ChangeType::kResized:
                element->geometry.size = element->geometry.size.cwiseProduct(change.scale_factors);
                element->geometry.radius *= change.scale_factors.x();
                element->geometry.length *= change.scale_factors.z();
                break;
            case ChangeType::kUnexpected:
                break;
        }
    }
    std::erase_if(actual.elements, [&](const Element& e) {
        return std::any_of(scenario.changes.begin(), scenario.changes.end(),
                           [&](const Change& c) {
                               return c.type == ChangeType::kMissing && c.target == e.id;
                           });
    });
    return actual;
}

}  // namespace deltaseek
