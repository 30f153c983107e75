#include "io/build_info.h"

#include <Eigen/Core>

#include "build_commit.h"  // generated at build time: DELTASEEK_COMMIT
#include "deltaseek/ifc_import.h"
#include "deltaseek/kernels/occlusion_kernel.h"
#include "deltaseek/version.h"

namespace deltaseek {

const BuildInfo& build_info() {
    static const BuildInfo info{DELTASEEK_VERSION_STRING, DELTASEEK_COMMIT,
                                kernels::ray_tracer_version(), ifc_reader_version(),
                                "Eigen " + std::to_string(EIGEN_WORLD_VERSION) + "." +
                                    std::to_string(EIGEN_MAJOR_VERSION) + "." +
                                    std::to_string(EIGEN_MINOR_VERSION)};
    return info;
}

std::string version_text() {
    const BuildInfo& info = build_info();
    return "deltaseek " + info.version + "\ncommit " + info.commit + "\n" +
           info.ray_tracer + ", " + info.ifc_reader + ", " + info.eigen + "\n";
}

}  // namespace deltaseek
