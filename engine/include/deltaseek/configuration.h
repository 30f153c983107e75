#pragma once

#include "deltaseek/sensor_poses.h"

namespace deltaseek {

// Which cameras a route may use (docs/model.md §7).
enum class Configuration { kChassis, kWrist, kBoth };
const char* to_string(Configuration configuration);
// True when a route of this configuration senses with `sensor`.
bool uses(Configuration configuration, Sensor sensor);

}  // namespace deltaseek
