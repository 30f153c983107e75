#include "deltaseek/scene.h"

#include <algorithm>
#include <utility>

namespace deltaseek {

const char* to_string(GeometryType type) {
    switch (type) {
        case GeometryType::kBox:
            return "box";
        case GeometryType::kCylinder:
            return "cylinder";
        case GeometryType::kSphere:
            return "sphere";
        case GeometryType::kMesh:
            return "mesh";
    }
    return "box";
}

Eigen::Vector3d Element::box_size() const {
    switch (geometry.type) {
        case GeometryType::kCylinder:
            return {2.0 * geometry.radius, 2.0 * geometry.radius, geometry.length};
        case GeometryType::kSphere:
            return Eigen::Vector3d::Constant(2.0 * geometry.radius);
        case GeometryType::kBox:
        case GeometryType::kMesh:
            break;
    }
    return geometry.size;
}

const Element* Scene::find(const std::string& id) const {
    const auto it = std::find_if(elements.begin(), elements.end(),
                                 [&](const Element& e) { return e.id == id; });
    return it == elements.end() ? nullptr : &*it;
}

Element* Scene::find(const std::string& id) {
    return const_cast<Element*>(std::as_const(*this).find(id));
}

}  // namespace deltaseek
