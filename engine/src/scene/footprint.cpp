#include "deltaseek/footprint.h"

#include <cmath>

namespace deltaseek {

VerticalExtent vertical_extent(const Element& element) {
    const Eigen::Matrix3d rotation = rotation_from_rpy(element.pose.rpy);
    const Eigen::Vector3d half = 0.5 * element.box_size();
    const double half_z = rotation.row(2).cwiseAbs().dot(half);
    return {element.pose.xyz.z() - half_z, element.pose.xyz.z() + half_z};
}

bool blocks_driving(const Element& element) {
    const VerticalExtent z = vertical_extent(element);
    return z.top > kBlockingMinTop && z.bottom < kBlockingMaxBottom;
}

bool is_in_inflated_footprint(const Element& element, const Eigen::Vector2d& xy,
                              double inflation) {
    const double yaw = element.pose.rpy.z();
    const Eigen::Vector2d d = xy - element.pose.xyz.head<2>();
    // Into the element's own yaw frame.
    const double local_x = std::cos(yaw) * d.x() + std::sin(yaw) * d.y();
    const double local_y = -std::sin(yaw) * d.x() + std::cos(yaw) * d.y();
    const Eigen::Vector3d size = element.box_size();
    return std::abs(local_x) <= 0.5 * size.x() + inflation &&
           std::abs(local_y) <= 0.5 * size.y() + inflation;
}

Eigen::Vector2d floor_half_extents_aabb(const Element& element) {
    const Eigen::Matrix2d rotation =
        rotation_from_rpy(element.pose.rpy).topLeftCorner<2, 2>();
    return rotation.cwiseAbs() * (0.5 * element.box_size().head<2>());
}

}  // namespace deltaseek
