#pragma once

// Not installed (engine/src is private): a library user has deltaseek/version.h.

#include <string>

namespace deltaseek {

// What this deltaseek is and what it was built with, for --version and for the
// "deltaseek" block every JSON output starts with.
struct BuildInfo {
    std::string version;     // "0.2.0", DELTASEEK_VERSION_STRING
    std::string commit;      // git commit of the source tree, "+dirty", or "unknown"
    std::string ray_tracer;  // "Embree 3.13.5"
    std::string ifc_reader;  // "assimp 5.2.5"
    std::string eigen;       // "Eigen 3.4.0"
};

const BuildInfo& build_info();

// The text of `deltaseek --version`: the version, then the commit and the libraries,
// one per line.
std::string version_text();

}  // namespace deltaseek
