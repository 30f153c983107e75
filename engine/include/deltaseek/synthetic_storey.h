#pragma once

#include <cstdint>
#include <string>

#include "deltaseek/scene.h"

namespace deltaseek {

// The door opening of every corridor wall: jambs beside it, a lintel from here up.
inline constexpr double kStoreyDoorHeight = 2.1;

// The synthetic storey's options, with the reference generator's defaults
// (reference-pipeline.md §5). Lengths in metres.
struct StoreyOptions {
    long long seed = 0;
    std::string world_name = "deltaseek_synthetic_storey";
    int rooms_per_side = 4;
    double room_width = 6.0;
    double room_depth = 5.0;
    double corridor_width = 2.6;
    double wall_height = 3.0;
    double wall_thickness = 0.2;
    double door_width = 1.3;
    int equipment_per_room = 3;
};

// The storey's random stream (§5): a 64-bit LCG, a = 6364136223846793005,
// c = 1442695040888963407, mod 2^64, started at seed * a + c; each draw advances the
// state and returns its top 53 bits over 2^53, in [0, 1). Seed 1 draws
// 0.5094074428837206, 0.6483593939634306, 0.3828633905082601.
class StoreyRandom {
  public:
    explicit StoreyRandom(long long seed);
    double next();
    double uniform(double lo, double hi) { return lo + (hi - lo) * next(); }

  private:
    std::uint64_t state_;
};

// The corridor-and-rooms storey of reference-pipeline.md §5, element for element:
// rooms down both sides of a corridor open at its west end, each corridor wall a
// door opening (jambs and a lintel at 2.1 m), contents at varied heights, services
// overhead and columns along the corridor. Ids SYN-{class}-{k:04d}, one counter per
// class, in emission order; numbers rounded to 6 decimals as the reference's
// round(x, 6). With 3 items a room there are 26 n + 6 elements for n rooms a side
// (110 by default). Deterministic: the same options give the same scene, bit for bit.
// Throws InputError naming the option ("--door-width: ...") for rooms per side outside
// 1..1000, equipment per room outside 0..100, a size that is not positive and finite
// or over 1000 m, a door not narrower than a room, a wall not higher than the door,
// or an empty world name.
Scene generate_storey(const StoreyOptions& options);

}  // namespace deltaseek
