#pragma once

// What every part file of a sharded run starts with (sweep_parts.h for sweeps,
// comparison_part.h for comparisons): which share it is, what it was computed from,
// and the build that wrote it. CLI plumbing, not installed (engine/src is private).
#include <string>

#include "deltaseek/provenance.h"
#include "deltaseek/tiled_sweep.h"

namespace deltaseek {

struct PartHeader {
    Share share;               // index from 0 (the file says K = index + 1) of count
    std::string content_hash;  // of the inputs and options below (docs/sweep.md)
    std::string deltaseek_version;
    std::string deltaseek_commit;
    Provenance provenance;
    std::string backend;  // sweeps: in the hash, not in the document; comparisons: ""
};

}  // namespace deltaseek
