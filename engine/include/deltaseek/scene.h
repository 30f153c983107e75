#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "deltaseek/pose.h"

namespace deltaseek {

enum class GeometryType { kBox, kCylinder, kSphere, kMesh };

// "box", "cylinder", "sphere", "mesh": the manifest's geometry.type.
const char* to_string(GeometryType type);

// Element geometry as the manifest gives it. Paper mode uses box_size() for every
// type (docs/model.md §2: cylinders become [2r, 2r, length], spheres [2r, 2r, 2r]).
struct Geometry {
    GeometryType type = GeometryType::kBox;
    Eigen::Vector3d size = Eigen::Vector3d::Zero();  // box: full extents, metres
    double radius = 0.0;                             // cylinder, sphere
    double length = 0.0;                             // cylinder, along local z
    std::string mesh_file;  // mesh: path relative to the manifest's folder
    // mesh: where the file's vertices (world frame, as written) stand now, as an affine
    // map world <- file. Identity as loaded; apply_scenario moves it with the element.
    Eigen::Matrix4d world_from_file = Eigen::Matrix4d::Identity();
};

struct Element {
    std::string id;  // IFC GlobalId or a made-up id; unique within a scene
    std::string ifc_class;
    std::string name;
    Pose pose;  // box centre and orientation, world frame
    Geometry geometry;
    Eigen::Vector4d rgba{0.7, 0.7, 0.7, 1.0};
    bool is_static = true;
    bool collision = true;
    int line = 0;  // 1-based line in the file it came from; 0 when made in code

    // Full box extents in the element's own frame (paper mode).
    Eigen::Vector3d box_size() const;
};

// Where a scene came from: the manifest's `source` block, kept so a scene can be
// written back out (the IFC importer fills it).
struct SceneRoom {
    std::string id;
    std::array<double, 4> bounds{};   // x0 y0 x1 y1
    std::array<double, 2> z_range{};  // z0 z1
    int parent_elements = 0;
};

struct SceneSource {
    std::string type;  // "ifc", "manual", "synthetic", ...
    std::string file;
    std::string generator;          // synthetic scenes: the program that made them
    std::optional<long long> seed;  // synthetic scenes: the generator's seed
    std::string layout;             // synthetic scenes: what the generator laid out
    std::string ifc_schema;
    std::string units = "metre";
    std::string geometry_approximation;
    Eigen::Vector3d origin_offset = Eigen::Vector3d::Zero();
    int skipped_degenerate_products = 0;
    std::optional<SceneRoom> room;
    std::string notes;  // free text: what the importer did, where figures come from
};

struct Scene {
    int schema_version = 1;
    std::string path;  // file it was read from, for messages; empty when built in code
    SceneSource source;
    std::string world_name;
    std::string frame_id = "world";
    Eigen::Vector3d gravity{0.0, 0.0, -9.81};  // world.gravity, m/s^2 (SDF worlds)
    std::vector<Element> elements;

    // nullptr when no element has this id.
    const Element* find(const std::string& id) const;
    Element* find(const std::string& id);
};

}  // namespace deltaseek
