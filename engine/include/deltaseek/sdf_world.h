#pragma once

#include <string>
#include <vector>

#include "deltaseek/file_set.h"
#include "deltaseek/scene.h"

namespace deltaseek {

// Where the world file goes, so the mesh uris in it can be relative to it.
struct SdfOptions {
    // The folder the .sdf is written to. Mesh uris are relative to it (Gazebo resolves
    // a relative uri against the world file's folder), so the output does not depend
    // on the folder deltaseek runs in. Empty: the current folder.
    std::string out_dir;
    // Subfolder of out_dir for the meshes sdf_world() transforms itself (see below).
    std::string mesh_folder = "meshes";
};

struct SdfWorld {
    std::string sdf;  // the world file
    // Transformed meshes the world names, as (path relative to out_dir, PLY bytes);
    // write them beside the world (the CLI writes them atomically with the world).
    FileSet meshes;
};

// A Gazebo SDF 1.10 world of `elements` (reference-pipeline §2, make_world_sdf):
// `<?xml version="1.0"?>`, 2-space indent, physics, the Physics, UserCommands,
// SceneBroadcaster, Sensors (ogre2) and Imu plugins, gravity from scene.gravity, scene,
// sun, then one static-or-not <model> per element sorted by id (byte order, which is
// codepoint order for UTF-8), named sdf_model_name(id), numbers as printf "%.9g".
// The same input gives the same bytes.
//
// Mesh elements: the PLY holds its vertices in the world frame and
// Geometry::world_from_file says where they stand now. When its linear part is a
// rotation times a diagonal scale (always, unless a rotated element was resized
// unevenly), the world names the PLY itself (uri relative to out_dir) with that
// <scale> and a collision/visual <pose> placing the file's frame in the model's.
// Otherwise the vertices are transformed here and written as
// mesh_folder/<model name>.ply, named with scale 1 1 1. Throws InputError when a mesh
// file cannot be read in that case.
SdfWorld sdf_world(const Scene& scene, const std::vector<Element>& elements,
                   const std::string& world_name, const SdfOptions& options = {});

// `file` as a path relative to the folder `dir` (forward slashes), as the worlds and
// the ground truth name mesh files; computed on the normalised absolute paths, without
// touching the file system. Empty `dir`: the current folder.
std::string mesh_uri(const std::string& file, const std::string& dir);

// `ifc_<cleaned[:48]>_<sha1(id)[:8]>`: cleaned is the id with each run of characters
// outside [A-Za-z0-9_] replaced by `_` and `_` stripped at both ends (`element` when
// nothing is left); the SHA-1 is of the id's UTF-8 bytes, in lower-case hex.
std::string sdf_model_name(const std::string& id);

}  // namespace deltaseek
