#include "scene/class_rgba.h"

#include <array>
#include <string_view>

namespace deltaseek {
namespace {

struct ClassColour {
    std::string_view prefix;
    std::array<double, 4> rgba;
};

// The reference's table, value for value; the demo, ERS and Hall B manifests it wrote
// carry these colours.
constexpr std::array<ClassColour, 7> kClassColours = {{
    {"IfcBeam", {0.55, 0.58, 0.62, 1.0}},
    {"IfcColumn", {0.55, 0.58, 0.62, 1.0}},
    {"IfcDoor", {0.55, 0.32, 0.14, 1.0}},
    {"IfcFlowSegment", {0.80, 0.34, 0.10, 1.0}},
    {"IfcSlab", {0.50, 0.50, 0.48, 1.0}},
    {"IfcWall", {0.72, 0.69, 0.62, 1.0}},
    {"IfcWindow", {0.25, 0.55, 0.72, 0.55}},
}};

}  // namespace

Eigen::Vector4d class_rgba(const std::string& ifc_class) {
    for (const ClassColour& c : kClassColours) {
        if (ifc_class.rfind(c.prefix, 0) == 0) {
            return {c.rgba[0], c.rgba[1], c.rgba[2], c.rgba[3]};
        }
    }
    return {0.65, 0.68, 0.72, 1.0};
}

}  // namespace deltaseek
