#include <cctype>
#include <cstdio>
#include <limits>

#include "deltaseek/ifc_import.h"

namespace deltaseek {

bool is_sliver(const Eigen::Vector3d& full, const Eigen::Vector3d& clipped,
               double min_cut_extent) {
    for (int k = 0; k < 3; ++k) {
        // 10 um: float noise of assimp vertices far from the origin is not a cut.
        if (clipped[k] < full[k] - 1e-5 && clipped[k] < min_cut_extent) return true;
    }
    return false;
}

std::optional<Element> clip_box_to_room(const Element& element, const SceneRoom& room,
                                        double min_cut_extent) {
    const Eigen::Matrix3d world_from_local = rotation_from_rpy(element.pose.rpy);
    const Eigen::Vector3d half = element.box_size() / 2.0;
    // The room's bounding box in the element's frame: the 8 corners taken there.
    Eigen::Vector3d lo =
        Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d hi = -lo;
    for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Vector3d world(room.bounds[(corner & 1) ? 2 : 0],
                                    room.bounds[(corner & 2) ? 3 : 1],
                                    room.z_range[(corner & 4) ? 1 : 0]);
        const Eigen::Vector3d local =
            world_from_local.transpose() * (world - element.pose.xyz);
        lo = lo.cwiseMin(local);
        hi = hi.cwiseMax(local);
    }
    const Eigen::Vector3d clipped_lo = lo.cwiseMax(-half);
    const Eigen::Vector3d clipped_hi = hi.cwiseMin(half);
    // A box that only touches the room (a face on its boundary) is outside.
    constexpr double kMinExtent = 1e-6;
    if (((clipped_hi - clipped_lo).array() <= kMinExtent).any()) return std::nullopt;
    if (is_sliver(2.0 * half, clipped_hi - clipped_lo, min_cut_extent))
        return std::nullopt;
    Element clipped = element;
    clipped.pose.xyz =
        element.pose.xyz + world_from_local * ((clipped_lo + clipped_hi) / 2.0);
    clipped.geometry.size = clipped_hi - clipped_lo;
    if (clipped.geometry.type == GeometryType::kCylinder ||
        clipped.geometry.type == GeometryType::kSphere) {
        clipped.geometry.type = GeometryType::kBox;  // a clipped round body is its box
    }
    return clipped;
}

std::string mesh_file_stem(const std::string& id) {
    std::string stem;
    for (const unsigned char c : id) {
        if (std::isalnum(c) || c == '_') {
            stem += static_cast<char>(c);
        } else {
            char hex[4];
            std::snprintf(hex, sizeof hex, "-%02x", c);
            stem += hex;
        }
    }
    return stem.empty() ? "-" : stem;
}

}  // namespace deltaseek
