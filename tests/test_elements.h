#pragma once

#include <string>

#include <Eigen/Core>

#include "deltaseek/scene.h"

namespace deltaseek::test {

// A box element standing upright, turned `yaw` about z: the scene element most tests
// build by hand.
inline Element box_element(const std::string& id, const Eigen::Vector3d& centre,
                           const Eigen::Vector3d& size, double yaw = 0.0) {
    Element e;
    e.id = id;
    e.pose.xyz = centre;
    e.pose.rpy = {0.0, 0.0, yaw};
    e.geometry.type = GeometryType::kBox;
    e.geometry.size = size;
    return e;
}

}  // namespace deltaseek::test
