// The only file that includes assimp (style.md).
#include "deltaseek/ifc_import.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>
#include <new>
#include <set>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/version.h>
#include <assimp/Importer.hpp>

#include "deltaseek/error.h"
#include "deltaseek/version.h"
#include "scene/class_rgba.h"
#include "scene/ifc_child_process.h"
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

// Bounds on what assimp may return, checked before anything is stored: far more
// than a building needs (the reference building is about 10,000 triangles), and
// within int indices.
constexpr std::uint64_t kMaxVertices = 50'000'000;
constexpr std::uint64_t kMaxTriangles = 50'000'000;
// A coordinate beyond 1e6 m is refused, as the scenario reader refuses moves that
// far: Embree traces in single precision, which resolves only 6 cm there (a
// georeferenced model must be moved near the origin first).
constexpr double kMaxCoordinate = 1e6;

struct Product {
    std::string id, ifc_class;
    Eigen::Matrix3d world_from_local = Eigen::Matrix3d::Identity();  // rotation
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // local origin, world
    TriangleMesh mesh;                                 // world, metres
};

class SceneWalker {
  public:
    SceneWalker(const aiScene& scene, const IfcStepInfo& info, const std::string& path,
                const Eigen::Affine3d& world_from_assimp)
        : scene_(scene),
          info_(info),
          path_(path),
          world_from_assimp_(world_from_assimp) {}

    void walk(const aiNode& node, const Eigen::Affine3d& parent) {
        const Eigen::Affine3d assimp_from_node = parent * to_eigen(node.mTransformation);
        const std::string name = node.mName.C_Str();
        const StepProduct* step = product_of(name);
        if (step && !is_structure(step->step_class)) {
            Product p;
            p.id = name.substr(name.size() - 22);
            const std::size_t underscore = name.find('_');
            p.ifc_class = name.substr(0, underscore);
            const Eigen::Affine3d world_from_node = world_from_assimp_ * assimp_from_node;
            const Eigen::Matrix3d linear = world_from_node.linear();
            p.world_from_local = clean_rotation(linear / std::cbrt(linear.determinant()));
            p.origin = world_from_node.translation();
            if (!p.world_from_local.allFinite() || !p.origin.allFinite()) {
                throw InputError(path_, step->line,
                                 step->step_class +
                                     ": its placement is not a finite rotation and "
                                     "translation");
            }
            collect(node, world_from_node, *step, p.mesh);
            products_.push_back(std::move(p));
        }
        for (unsigned i = 0; i < node.mNumChildren; ++i) {
            if (node.mChildren && node.mChildren[i])
                walk(*node.mChildren[i], assimp_from_node);
        }
    }

    std::vector<Product>& products() { return products_; }

  private:
    const StepProduct* product_of(const std::string& node_name) const {
        // Class_Name_GlobalId; the GlobalId (22 characters) may itself hold '_' and '$'.
        if (node_name.size() < 24 || node_name[node_name.size() - 23] != '_')
            return nullptr;
        const auto it = info_.products.find(node_name.substr(node_name.size() - 22));
        return it == info_.products.end() ? nullptr : &it->second;
    }

    // The node's meshes and those of its mapped items (children that are not
    // products, nor the $RelVoidsElement / $RelAggregates groups below it). Indices
    // assimp gives are checked, and the totals bounded before anything is added.
    void collect(const aiNode& node, const Eigen::Affine3d& world_from_node,
                 const StepProduct& step, TriangleMesh& out) {
        for (unsigned i = 0; i < node.mNumMeshes; ++i) {
            if (!node.mMeshes || node.mMeshes[i] >= scene_.mNumMeshes) continue;
            const aiMesh* mesh = scene_.mMeshes[node.mMeshes[i]];
            if (!mesh || !mesh->mVertices || !mesh->mFaces) continue;
            vertices_ += mesh->mNumVertices;
            triangles_ += mesh->mNumFaces;  // one per face after aiProcess_Triangulate
            if (vertices_ > kMaxVertices || triangles_ > kMaxTriangles) {
                throw InputError(path_, step.line,
                                 step.step_class + ": assimp returned more than " +
                                     std::to_string(kMaxVertices / 1000000) +
                                     " million vertices or triangles for the file "
                                     "(more than deltaseek imports)");
            }
            const int base = static_cast<int>(out.vertices.size());
            for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
                const aiVector3D& p = mesh->mVertices[v];
                const Eigen::Vector3d world =
                    world_from_node * Eigen::Vector3d(p.x, p.y, p.z);
                if (!world.allFinite() || world.cwiseAbs().maxCoeff() > kMaxCoordinate) {
                    throw InputError(path_, step.line,
                                     step.step_class + " has a vertex at (" +
                                         format_number(world.x()) + ", " +
                                         format_number(world.y()) + ", " +
                                         format_number(world.z()) +
                                         ") m, not a number or beyond 1e6 m from the "
                                         "origin (single-precision "
                                         "ray tracing: move the model near the origin)");
                }
                out.vertices.push_back(world);
            }
            for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
                const aiFace& face = mesh->mFaces[f];
                if (!face.mIndices) continue;
                for (unsigned k = 1; k + 1 < face.mNumIndices; ++k) {
                    const unsigned a = face.mIndices[0], b = face.mIndices[k],
                                   c = face.mIndices[k + 1];
                    if (a >= mesh->mNumVertices || b >= mesh->mNumVertices ||
                        c >= mesh->mNumVertices) {
                        continue;
                    }
                    out.triangles.emplace_back(base + static_cast<int>(a),
                                               base + static_cast<int>(b),
                                               base + static_cast<int>(c));
                }
            }
        }
        for (unsigned i = 0; i < node.mNumChildren; ++i) {
            if (!node.mChildren || !node.mChildren[i]) continue;
            const aiNode& child = *node.mChildren[i];
            const std::string name = child.mName.C_Str();
            if (name.rfind("$Rel", 0) == 0 || product_of(name)) continue;
            collect(child, world_from_node * to_eigen(child.mTransformation), step, out);
        }
    }

    const aiScene& scene_;
    const IfcStepInfo& info_;
    std::string path_;
    Eigen::Affine3d world_from_assimp_;
    std::vector<Product> products_;
    std::uint64_t vertices_ = 0, triangles_ = 0;
};

// What the child process sends back: the products assimp gave, in world
// coordinates, and two numbers for the progress line and the notes.
struct AssimpReading {
    unsigned meshes = 0;
    double assimp_scale = 1.0;
    std::vector<Product> products;
};

class Writer {
  public:
    template <typename T>
    void put(const T& value) {
        static_assert(std::is_trivially_copyable_v<T>);
        bytes_.append(reinterpret_cast<const char*>(&value), sizeof value);
    }
    void put(const std::string& s) {
        put(static_cast<std::uint64_t>(s.size()));
        bytes_ += s;
    }
    std::string take() { return std::move(bytes_); }

  private:
    std::string bytes_;
};

// Reads a Writer's bytes; every count is checked against the bytes left before
// anything is allocated. A short reply is a fault of deltaseek, not of the input.
class Reader {
  public:
    explicit Reader(const std::string& bytes) : bytes_(bytes) {}
    template <typename T>
    T get() {
        static_assert(std::is_trivially_copyable_v<T>);
        need(sizeof(T));
        T value;
        std::memcpy(&value, bytes_.data() + pos_, sizeof value);
        pos_ += sizeof value;
        return value;
    }
    std::string get_string() {
        const std::size_t n = count(1);
        std::string s = bytes_.substr(pos_, n);
        pos_ += n;
        return s;
    }
    // A count of items of `item_bytes` each that the bytes left can hold.
    std::size_t count(std::size_t item_bytes) {
        const auto n = get<std::uint64_t>();
        if (n > (bytes_.size() - pos_) / item_bytes) fail();
        return static_cast<std::size_t>(n);
    }
    bool done() const { return pos_ == bytes_.size(); }

  private:
    void need(std::size_t n) const {
        if (bytes_.size() - pos_ < n) fail();
    }
    [[noreturn]] static void fail() {
        throw std::runtime_error("the assimp process sent back a malformed reply");
    }
    const std::string& bytes_;
    std::size_t pos_ = 0;
};

std::string serialise(const AssimpReading& r) {
    Writer w;
    w.put(r.meshes);
    w.put(r.assimp_scale);
    w.put(static_cast<std::uint64_t>(r.products.size()));
    for (const Product& p : r.products) {
        w.put(p.id);
        w.put(p.ifc_class);
        for (int i = 0; i < 9; ++i) w.put(p.world_from_local.data()[i]);
        for (int i = 0; i < 3; ++i) w.put(p.origin[i]);
        w.put(static_cast<std::uint64_t>(p.mesh.vertices.size()));
        for (const Eigen::Vector3d& v : p.mesh.vertices) {
            for (int i = 0; i < 3; ++i) w.put(v[i]);
        }
        w.put(static_cast<std::uint64_t>(p.mesh.triangles.size()));
        for (const Eigen::Vector3i& t : p.mesh.triangles) {
            for (int i = 0; i < 3; ++i) w.put(static_cast<std::int32_t>(t[i]));
        }
    }
    return w.take();
}

AssimpReading deserialise(const std::string& bytes) {
    Reader r(bytes);
    AssimpReading out;
    out.meshes = r.get<unsigned>();
    out.assimp_scale = r.get<double>();
    out.products.resize(r.count(2 * sizeof(std::uint64_t)));
    for (Product& p : out.products) {
        p.id = r.get_string();
        p.ifc_class = r.get_string();
        for (int i = 0; i < 9; ++i) p.world_from_local.data()[i] = r.get<double>();
        for (int i = 0; i < 3; ++i) p.origin[i] = r.get<double>();
        p.mesh.vertices.resize(r.count(3 * sizeof(double)));
        for (Eigen::Vector3d& v : p.mesh.vertices) {
            for (int i = 0; i < 3; ++i) v[i] = r.get<double>();
        }
        p.mesh.triangles.resize(r.count(3 * sizeof(std::int32_t)));
        for (Eigen::Vector3i& t : p.mesh.triangles) {
            for (int i = 0; i < 3; ++i) {
                t[i] = r.get<std::int32_t>();
                if (t[i] < 0 || static_cast<std::size_t>(t[i]) >= p.mesh.vertices.size())
                    throw std::runtime_error(
                        "the assimp process sent back a triangle with a bad index");
            }
        }
    }
    if (!r.done()) throw std::runtime_error("the assimp process sent back extra bytes");
    return out;
}

// The line of the entity assimp's message names ("(entity #106) type error ..."), from
// the scanner's table; 0 when it names none or one the file does not define.
int entity_line(const std::string& error, const IfcStepInfo& info) {
    const std::string tag = "(entity #";
    const std::size_t at = error.find(tag);
    if (at == std::string::npos) return 0;
    long id = 0;
    std::size_t i = at + tag.size();
    int digits = 0;
    for (; i < error.size() && std::isdigit(static_cast<unsigned char>(error[i])) &&
           digits < 18;
         ++i, ++digits) {
        id = id * 10 + (error[i] - '0');
    }
    if (digits == 0) return 0;
    const auto found = info.entity_lines.find(id);
    return found == info.entity_lines.end() ? 0 : found->second;
}

// Runs in the child process: assimp reads the file, the walker turns its scene into
// products. Throws InputError (with the product's line where known) or
// std::bad_alloc; nothing here starts a thread.
std::string read_with_assimp(const std::string& path, const IfcStepInfo& info) {
    Assimp::Importer importer;
    importer.SetPropertyBool(AI_CONFIG_IMPORT_IFC_SKIP_SPACE_REPRESENTATIONS, true);
    const aiScene* scene =
        importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
    if (!scene || !scene->mRootNode) {
        const std::string error = importer.GetErrorString();
        if (error.find("bad_alloc") != std::string::npos) throw std::bad_alloc();
        std::string line = "assimp could not read the file: " + error;
        std::replace(line.begin(), line.end(), '\n', ' ');
        throw InputError(path, entity_line(error, info), line);
    }
    // assimp applies an SI prefix (MILLI) itself but not a conversion-based unit
    // (FOOT): measure what it applied at the root and make up the rest.
    AssimpReading reading;
    const Eigen::Matrix3d root = to_eigen(scene->mRootNode->mTransformation).linear();
    reading.assimp_scale = std::cbrt(root.determinant());
    reading.meshes = scene->mNumMeshes;
    if (!std::isfinite(reading.assimp_scale) || !(reading.assimp_scale > 0.0)) {
        throw InputError(path, "assimp's root transform is not a positive scale");
    }
    Eigen::Affine3d world_from_assimp = Eigen::Affine3d::Identity();
    world_from_assimp.linear() =
        (info.metres_per_unit / reading.assimp_scale) * zup_from_yup();
    SceneWalker walker(*scene, info, path, world_from_assimp);
    walker.walk(*scene->mRootNode, Eigen::Affine3d::Identity());
    reading.products = std::move(walker.products());
    return serialise(reading);
}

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

    // assimp is untrusted code (style.md): it reads in a child process, so that a
    // crash, a hang or a blow-up there is an InputError here.
    ChildLimits limits;
    limits.wall_clock_s = options.assimp_timeout_s;
    limits.extra_address_space_bytes = options.assimp_address_space_bytes;
    AssimpReading reading = deserialise(run_in_child(
        path, "assimp", limits, [&] { return read_with_assimp(path, info); }));
    const double assimp_scale = reading.assimp_scale;
    const double scale = info.metres_per_unit / assimp_scale;
    progress("assimp " + std::to_string(aiGetVersionMajor()) + "." +
             std::to_string(aiGetVersionMinor()) + "." +
             std::to_string(aiGetVersionPatch()) + ": " + std::to_string(reading.meshes) +
             " meshes; root scale " + format_number(assimp_scale) + ", applying " +
             format_number(scale, 10) + " and y-up -> z-up");
    std::set<std::string> seen;
    for (const Product& p : reading.products) seen.insert(p.id);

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
        if (p.has_body && !is_structure(p.step_class) && !seen.count(id)) {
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
    for (Product& p : reading.products) {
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
        item.element.name = info.products.at(p.id).name;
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
    notes << "Imported by deltaseek " << DELTASEEK_VERSION_STRING << " with assimp "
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
           std::to_string(aiGetVersionMinor()) + "." +
           std::to_string(aiGetVersionPatch());
}

}  // namespace deltaseek
