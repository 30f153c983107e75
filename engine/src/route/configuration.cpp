#include "deltaseek/configuration.h"

namespace deltaseek {

const char* to_string(Configuration configuration) {
    switch (configuration) {
        case Configuration::kChassis:
            return "chassis";
        case Configuration::kWrist:
            return "wrist";
        case Configuration::kBoth:
            return "both";
    }
    return "unknown";
}

bool uses(Configuration configuration, Sensor sensor) {
    return configuration == Configuration::kBoth ||
           (configuration == Configuration::kChassis) == (sensor == Sensor::kChassis);
}

}  // namespace deltaseek
