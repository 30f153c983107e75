// The only file that includes assimp (style.md).
#include "deltaseek/ifc_import.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/version.h>
#include <assimp/Importer.hpp>

#include "deltaseek/error.h"
#include "scene/ifc_step_scan.h"
#include "scene/polygon_clip.h"

namespace deltaseek {
namespace {

// assimp's IFC loader turns z-up into y-up at the root: (x, y, z) -> (x, z, -y).
// This is the inverse.
Eigen::Matrix3d zup_from_yup() {
    Eigen::Matrix3d m;
    m << 1, 0, 0, 0, 0, -1, 0, 1, 0;
    return m;
}

// assimp's y-up turn is stored in float (cos 90 deg = -4.4e-8): entries that
// close to 0 or +-1 are snapped, then the columns made orthonormal again.
Eigen::Matrix3d clean_rotation(Eigen::Matrix3d r) {
    for (int i = 0; i < 9; ++i) {
        double& x = r.data()[i];
        if (std::abs(x) < 1e-7) x = 0.0;
        if (std::abs(std::abs(x) - 1.0) < 1e-7) x = x > 0 ? 1.0 : -1.0;
    }
    r.col(0).normalize();
    r.col(1) = (r.col(1) - r.col(0).dot(r.col(1)) * r.col(0)).normalized();
    r.col(2) = r.col(0).cross(r.col(1));
    return r;
}

Eigen::Affine3d to_eigen(const aiMatrix4x4& m) {
    Eigen::Affine3d a = Eigen::Affine3d::Identity();
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 4; ++c) a.matrix()(r, c) = m[r][c];
    }
    return a;
}

// Spatial structure, voids and spaces: not elements of a scene.
bool is_structure(const std::string& step_class) {
    static const std::set<std::string> kStructure = {
        "IFCSITE",  "IFCBUILDING",       "IFCBUILDINGSTOREY",
        "IFCSPACE", "IFCOPENINGELEMENT", "IFCPROJECT",
        "IFCGRID",  "IFCANNOTATION",     "IFCVIRTUALELEMENT"};
    return kStructure.count(step_class) > 0;
}

// The colours of the reference manifests (ers_nominal.yaml), by class.
Eigen::Vector4d class_rgba(const std::string& ifc_class) {
    if (ifc_class.rfind("IfcDoor", 0) == 0) return {0.55, 0.32, 0.14, 1.0};
    if (ifc_class.rfind("IfcWall", 0) == 0) return {0.72, 0.69, 0.62, 1.0};
    if (ifc_class.rfind("IfcSlab", 0) == 0) return {0.5, 0.5, 0.48, 1.0};
    if (ifc_class.rfind("IfcWindow", 0) == 0) return {0.25, 0.55, 0.72, 0.55};
    return {0.65, 0.68, 0.72, 1.0};
}

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

std::string format_number(double v, int digits = 6) {
    std::ostringstream s;
    s.precision(digits);
    s << v;
    return s.str();
}

struct Product {
    std::string id, ifc_class, name;
    Eigen::Matrix3d world_from_local = Eigen::Matrix3d::Identity();  // rotation
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // local origin, world
    TriangleMesh mesh;                                 // world, metres
};

class SceneWalker {
  public:
    SceneWalker(const aiScene& scene, const IfcStepInfo& info,
                const Eigen::Affine3d& world_from_assimp)
        : scene_(scene), info_(info), world_from_assimp_(world_from_assimp) {}

    void walk(const aiNode& node, const Eigen::Affine3d& parent) {
        const Eigen::Affine3d assimp_from_node = parent * to_eigen(node.mTransformation);
        const std::string name = node.mName.C_Str();
        const StepProduct* step = product_of(name);
        if (step && !is_structure(step->step_class)) {
            Product p;
            p.id = name.substr(name.size() - 22);
            const std::size_t underscore = name.find('_');
            p.ifc_class = name.substr(0, underscore);
            p.name = step->name;
            const Eigen::Affine3d world_from_node = world_from_assimp_ * assimp_from_node;
            const Eigen::Matrix3d linear = world_from_node.linear();
            p.world_from_local = clean_rotation(linear / std::cbrt(linear.determinant()));
            p.origin = world_from_node.translation();
            collect(node, world_from_node, p.mesh);
            seen_.insert(p.id);
            products_.push_back(std::move(p));
        }
        for (unsigned i = 0; i < node.mNumChildren; ++i)
            walk(*node.mChildren[i], assimp_from_node);
    }

    std::vector<Product>& products() { return products_; }
    const std::set<std::string>& seen() const { return seen_; }

  private:
    const StepProduct* product_of(const std::string& node_name) const {
        // Class_Name_GlobalId; the GlobalId (22 characters) may itself hold '_' and '$'.
        if (node_name.size() < 24 || node_name[node_name.size() - 23] != '_')
            return nullptr;
        const auto it = info_.products.find(node_name.substr(node_name.size() - 22));
        return it == info_.products.end() ? nullptr : &it->second;
    }

    // The node's meshes and those of its mapped items (children that are not
    // products, nor the $RelVoidsElement / $RelAggregates groups below it).
    void collect(const aiNode& node, const Eigen::Affine3d& world_from_node,
                 TriangleMesh& out) {
        for (unsigned i = 0; i < node.mNumMeshes; ++i) {
            const aiMesh& mesh = *scene_.mMeshes[node.mMeshes[i]];
            const int base = static_cast<int>(out.vertices.size());
            for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
                const aiVector3D& p = mesh.mVertices[v];
                out.vertices.push_back(world_from_node * Eigen::Vector3d(p.x, p.y, p.z));
            }
            for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
                const aiFace& face = mesh.mFaces[f];
                for (unsigned k = 1; k + 1 < face.mNumIndices; ++k) {
                    out.triangles.emplace_back(
                        base + static_cast<int>(face.mIndices[0]),
                        base + static_cast<int>(face.mIndices[k]),
                        base + static_cast<int>(face.mIndices[k + 1]));
                }
            }
        }
        for (unsigned i = 0; i < node.mNumChildren; ++i) {
            const aiNode& child = *node.mChildren[i];
            const std::string name = child.mName.C_Str();
            if (name.rfind("$Rel", 0) == 0 || product_of(name)) continue;
            collect(child, world_from_node * to_eigen(child.mTransformation), out);
        }
    }

    const aiScene& scene_;
    const IfcStepInfo& info_;
    Eigen::Affine3d world_from_assimp_;
    std::vector<Product> products_;
    std::set<std::string> seen_;
};

// The box of `mesh` in the frame (origin, rotation); nullopt when flat or empty.
std::optional<Pose> local_box(const TriangleMesh& mesh,
                              const Eigen::Matrix3d& world_from_local,
                              const Eigen::Vector3d& origin, Eigen::Vector3d& size) {
    if (mesh.triangles.empty()) return std::nullopt;
    Eigen::AlignedBox3d box;
    for (const Eigen::Vector3i& t : mesh.triangles) {
        for (int k = 0; k < 3; ++k) {
            box.extend(world_from_local.transpose() * (mesh.vertices[t[k]] - origin));
        }
    }
    size = box.sizes();
    if ((size.array() < 1e-6).any()) return std::nullopt;
    Pose pose;
    pose.xyz = origin + world_from_local * box.center();
    pose.rpy = rpy_from_rotation(world_from_local);
    return pose;
}

}  // namespace

IfcImportResult import_ifc(const std::string& path, const IfcImportOptions& options) {
    const auto progress = [&](const std::string& line) {
        if (options.progress) options.progress(line);
    };
    const IfcStepInfo info = scan_ifc_step(path);
    int with_body = 0;
    for (const auto& [id, p] : info.products)
        with_body += p.has_body && !is_structure(p.step_class);
    progress("scanned " + path + ": " + info.schema + ", " + std::to_string(info.lines) +
             " lines, " + std::to_string(with_body) +
             " products with a body, length unit " + info.length_unit + " = " +
             format_number(info.metres_per_unit, 10) + " m");

    Assimp::Importer importer;
    importer.SetPropertyBool(AI_CONFIG_IMPORT_IFC_SKIP_SPACE_REPRESENTATIONS, true);
    const aiScene* scene =
        importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
    if (!scene || !scene->mRootNode) {
        throw InputError(path, std::string("assimp could not read the file: ") +
                                   importer.GetErrorString());
    }
    // assimp applies an SI prefix (MILLI) itself but not a conversion-based unit
    // (FOOT): measure what it applied at the root and make up the rest.
    const Eigen::Matrix3d root = to_eigen(scene->mRootNode->mTransformation).linear();
    const double assimp_scale = std::cbrt(root.determinant());
    const double scale = info.metres_per_unit / assimp_scale;
    Eigen::Affine3d world_from_assimp = Eigen::Affine3d::Identity();
    world_from_assimp.linear() = scale * zup_from_yup();
    progress("assimp " + std::to_string(aiGetVersionMajor()) + "." +
             std::to_string(aiGetVersionMinor()) + "." +
             std::to_string(aiGetVersionPatch()) + ": " +
             std::to_string(scene->mNumMeshes) + " meshes; root scale " +
             format_number(assimp_scale) + ", applying " + format_number(scale, 10) +
             " and y-up -> z-up");

    SceneWalker walker(*scene, info, world_from_assimp);
    walker.walk(*scene->mRootNode, Eigen::Affine3d::Identity());

    IfcImportResult result;
    Scene& out = result.scene;
    out.source.type = "ifc";
    out.source.file = std::filesystem::path(path).filename().string();
    out.source.ifc_schema = info.schema;
    out.source.units = "metre";
    out.source.geometry_approximation =
        options.geometry == IfcGeometry::kObb    ? "oriented_bounding_box"
        : options.geometry == IfcGeometry::kAabb ? "axis_aligned_bounding_box"
                                                 : "triangle_mesh";
    out.world_name = "deltaseek_ifc_nominal";

    // Products assimp returned nothing for, or only a flat or empty mesh.
    std::set<std::string> excluded;
    for (const std::string& c : options.exclude_classes) excluded.insert(lower(c));
    std::vector<std::string> skipped;
    for (const auto& [id, p] : info.products) {
        if (p.has_body && !is_structure(p.step_class) && !walker.seen().count(id)) {
            skipped.push_back(id);
        }
    }
    struct Imported {
        Element element;
        TriangleMesh mesh;
        Eigen::Matrix3d world_from_local;
        Eigen::Vector3d origin;
    };
    std::vector<Imported> imported;
    int parent_elements = 0;
    for (Product& p : walker.products()) {
        if (excluded.count(lower(p.ifc_class))) continue;
        Eigen::Vector3d size;
        std::optional<Pose> pose;
        if (options.geometry == IfcGeometry::kAabb) {
            pose = local_box(p.mesh, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(),
                             size);
        } else {
            pose = local_box(p.mesh, p.world_from_local, p.origin, size);
        }
        if (!pose) {
            if (info.products.at(p.id).has_body) skipped.push_back(p.id);
            continue;
        }
        Imported item;
        item.element.id = p.id;
        item.element.ifc_class = p.ifc_class;
        item.element.name = p.name;
        item.element.pose = *pose;
        item.element.geometry.size = size;
        item.element.rgba = class_rgba(p.ifc_class);
        item.world_from_local = options.geometry == IfcGeometry::kAabb
                                    ? Eigen::Matrix3d::Identity()
                                    : p.world_from_local;
        item.origin =
            options.geometry == IfcGeometry::kAabb ? Eigen::Vector3d::Zero() : p.origin;
        if (options.geometry == IfcGeometry::kMesh) item.mesh = std::move(p.mesh);
        imported.push_back(std::move(item));
        ++parent_elements;
    }
    std::sort(skipped.begin(), skipped.end());
    for (const std::string& id : skipped) {
        const StepProduct& p = info.products.at(id);
        result.warnings.push_back(path + ":" + std::to_string(p.line) +
                                  ": warning: skipped " + p.step_class + " " + id + " '" +
                                  p.name + "': assimp could not triangulate its body");
    }
    out.source.skipped_degenerate_products = static_cast<int>(skipped.size());
    if (imported.empty()) {
        throw InputError(path, "no product with geometry assimp could triangulate (" +
                                   std::to_string(skipped.size()) + " skipped)");
    }
    progress("imported " + std::to_string(imported.size()) + " products, skipped " +
             std::to_string(skipped.size()));

    if (options.room) {
        SceneRoom room = *options.room;
        room.parent_elements = parent_elements;
        const Eigen::AlignedBox3d room_box(
            Eigen::Vector3d(room.bounds[0], room.bounds[1], room.z_range[0]),
            Eigen::Vector3d(room.bounds[2], room.bounds[3], room.z_range[1]));
        std::vector<Imported> kept;
        for (Imported& item : imported) {
            if (options.geometry == IfcGeometry::kMesh) {
                TriangleMesh clipped = clip_mesh_to_box(item.mesh, room_box);
                Eigen::Vector3d size;
                const std::optional<Pose> pose =
                    local_box(clipped, item.world_from_local, item.origin, size);
                if (!pose ||
                    is_sliver(item.element.geometry.size, size, options.min_cut_extent)) {
                    continue;
                }
                item.element.pose = *pose;
                item.element.geometry.size = size;
                item.mesh = std::move(clipped);
                kept.push_back(std::move(item));
            } else if (std::optional<Element> clipped =
                           clip_box_to_room(item.element, room, options.min_cut_extent)) {
                item.element = std::move(*clipped);
                kept.push_back(std::move(item));
            }
        }
        if (kept.empty()) {
            throw InputError(
                path, "room '" + room.id + "' (x " + format_number(room.bounds[0]) +
                          " to " + format_number(room.bounds[2]) + ", y " +
                          format_number(room.bounds[1]) + " to " +
                          format_number(room.bounds[3]) + ", z " +
                          format_number(room.z_range[0]) + " to " +
                          format_number(room.z_range[1]) + " m) holds none of the " +
                          std::to_string(parent_elements) + " elements");
        }
        progress("room '" + room.id + "': kept " + std::to_string(kept.size()) + " of " +
                 std::to_string(parent_elements) + " elements");
        imported = std::move(kept);
        out.source.room = room;
        out.world_name += "_" + room.id;
    }

    std::sort(imported.begin(), imported.end(), [](const Imported& a, const Imported& b) {
        return a.element.id < b.element.id;
    });
    for (Imported& item : imported) {
        if (options.geometry == IfcGeometry::kMesh) {
            item.element.geometry.type = GeometryType::kMesh;
            item.element.geometry.mesh_file =
                "meshes/" + mesh_file_stem(item.element.id) + ".ply";
        }
        out.elements.push_back(std::move(item.element));
        result.meshes.push_back(std::move(item.mesh));
    }
    if (options.geometry != IfcGeometry::kMesh) result.meshes.clear();

    if (!options.overlay.empty()) {
        std::vector<Element> overlay = load_overlay(options.overlay);
        for (Element& e : overlay) {
            if (const Element* twin = out.find(e.id)) {
                throw InputError(
                    options.overlay, e.line,
                    "overlay element '" + e.id + "' has the id of " +
                        (twin->ifc_class.empty() ? "an element" : twin->ifc_class) +
                        " '" + twin->name + "' from the IFC file");
            }
            out.elements.push_back(std::move(e));
            if (options.geometry == IfcGeometry::kMesh) result.meshes.emplace_back();
        }
        progress("overlay " + options.overlay + ": added " +
                 std::to_string(overlay.size()) + " elements");
    }

    std::ostringstream notes;
    notes << "Imported by deltaseek " << DELTASEEK_VERSION << " with assimp "
          << aiGetVersionMajor() << "." << aiGetVersionMinor() << "."
          << aiGetVersionPatch() << ". Length unit " << info.length_unit << " = "
          << format_number(info.metres_per_unit, 10) << " m"
          << (info.length_unit_declared ? "" : " (none declared: metre assumed)");
    if (std::abs(assimp_scale - 1.0) > 1e-9) {
        notes << " (assimp applied " << format_number(assimp_scale, 10) << " itself)";
    }
    notes << "; assimp's y-up turned back to z-up. Geometry: "
          << (options.geometry == IfcGeometry::kObb
                  ? "a box per product in its own placement frame"
              : options.geometry == IfcGeometry::kAabb
                  ? "a world-aligned box per product"
                  : "the products' triangles, with the "
                    "openings assimp cuts; size is the "
                    "box in the placement frame");
    if (options.room) {
        notes << "; clipped to room '" << options.room->id << "' ("
              << (options.geometry == IfcGeometry::kMesh ? "polygon clipping, capped"
                                                         : "each box in its own frame")
              << ")";
    }
    if (!options.exclude_classes.empty()) {
        notes << "; classes left out:";
        for (const std::string& c : options.exclude_classes) notes << " " << c;
    }
    if (!options.overlay.empty()) {
        notes << "; overlay "
              << std::filesystem::path(options.overlay).filename().string();
    }
    notes << ".";
    out.source.notes = notes.str();
    return result;
}

std::string ifc_reader_version() {
    return "assimp " + std::to_string(aiGetVersionMajor()) + "." +
           std::to_string(aiGetVersionMinor()) + "." + std::to_string(aiGetVersionPatch());
}

}  // namespace deltaseek
