#pragma once

namespace deltaseek {

// Which cameras a route may use (docs/model.md §7).
enum class Configuration { kChassis, kWrist, kBoth };
const char* to_string(Configuration configuration);

}  // namespace deltaseek
