#include "deltaseek/sdf_world.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <openssl/evp.h>

#include <Eigen/Geometry>

#include "deltaseek/mesh_io.h"
#include "deltaseek/pose.h"

namespace deltaseek {
namespace {

namespace fs = std::filesystem;

// reference-pipeline §2: a rotation with column scales is "exact" to this much.
constexpr double kOrthonormalTolerance = 1e-9;

std::string number(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.9g", value);
    return text;
}

template <typename Vector>
std::string numbers(const Vector& values) {
    std::string s;
    for (int i = 0; i < static_cast<int>(values.size()); ++i) {
        if (i > 0) s += ' ';
        s += number(values[i]);
    }
    return s;
}

// As Python's xml.etree writes text and attribute values.
std::string escaped(const std::string& text, bool attribute) {
    std::string s;
    s.reserve(text.size());
    for (const char c : text) {
        switch (c) {
            case '&':
                s += "&amp;";
                break;
            case '<':
                s += "&lt;";
                break;
            case '>':
                s += "&gt;";
                break;
            case '"':
                s += attribute ? "&quot;" : "\"";
                break;
            case '\n':
                s += attribute ? "&#10;" : "\n";
                break;
            case '\r':
                s += attribute ? "&#13;" : "\r";
                break;
            case '\t':
                s += attribute ? "&#09;" : "\t";
                break;
            default:
                s += c;
        }
    }
    return s;
}

using Attributes = std::vector<std::pair<std::string, std::string>>;

// Indented XML, two spaces a level, the layout of ElementTree's indent() + tostring().
class XmlWriter {
  public:
    void open(const std::string& tag, const Attributes& attributes = {}) {
        start(tag, attributes);
        out_ += ">\n";
        ++depth_;
    }
    void close(const std::string& tag) {
        --depth_;
        indent();
        out_ += "</" + tag + ">\n";
    }
    void leaf(const std::string& tag, const std::string& text) {
        indent();
        out_ += "<" + tag + ">" + escaped(text, false) + "</" + tag + ">\n";
    }
    void empty(const std::string& tag, const Attributes& attributes) {
        start(tag, attributes);
        out_ += " />\n";
    }
    std::string& text() { return out_; }

  private:
    void indent() { out_.append(2 * static_cast<std::size_t>(depth_), ' '); }
    void start(const std::string& tag, const Attributes& attributes) {
        indent();
        out_ += "<" + tag;
        for (const auto& [key, value] : attributes)
            out_ += " " + key + "=\"" + escaped(value, true) + "\"";
    }
    std::string out_;
    int depth_ = 0;
};

std::string sha1_hex(const std::string& bytes) {
    std::array<unsigned char, EVP_MAX_MD_SIZE> digest{};
    unsigned int size = 0;
    if (EVP_Digest(bytes.data(), bytes.size(), digest.data(), &size, EVP_sha1(),
                   nullptr) != 1) {
        throw std::runtime_error("OpenSSL SHA-1 failed");
    }
    static constexpr char kHex[] = "0123456789abcdef";
    std::string hex;
    for (unsigned int i = 0; i < size; ++i) {
        hex += kHex[digest[i] >> 4];
        hex += kHex[digest[i] & 15];
    }
    return hex;
}

// How a mesh element's file is named and placed in its model.
struct MeshPlacement {
    std::string uri;
    Eigen::Vector3d scale = Eigen::Vector3d::Ones();
    Eigen::Isometry3d model_from_mesh = Eigen::Isometry3d::Identity();
};

fs::path absolute_normal(const std::string& path) {
    return (path.empty() ? fs::current_path() : fs::absolute(path)).lexically_normal();
}

MeshPlacement place_mesh(const Element& e, const std::string& model_name,
                         const SdfOptions& options, FileSet& meshes) {
    const Eigen::Matrix4d& world_from_file = e.geometry.world_from_file;
    const Eigen::Matrix3d linear = world_from_file.topLeftCorner<3, 3>();
    const Eigen::Vector3d shift = world_from_file.topRightCorner<3, 1>();
    const Eigen::Isometry3d model_from_world = isometry_from_pose(e.pose).inverse();

    MeshPlacement placement;
    const Eigen::Vector3d scale = linear.colwise().norm().transpose();
    const Eigen::Matrix3d rotation = linear * scale.cwiseInverse().asDiagonal();
    const bool exact = scale.minCoeff() > 0.0 && rotation.determinant() > 0.0 &&
                       (rotation.transpose() * rotation - Eigen::Matrix3d::Identity())
                               .cwiseAbs()
                               .maxCoeff() < kOrthonormalTolerance;
    Eigen::Isometry3d world_from_mesh = Eigen::Isometry3d::Identity();
    if (exact) {
        placement.uri = mesh_uri(e.geometry.mesh_file, options.out_dir);
        placement.scale = scale;
        world_from_mesh.linear() = rotation;
        world_from_mesh.translation() = shift;
    } else {
        // A shear (a rotated mesh resized along its element's axes) has no SDF
        // pose-and-scale: write the moved vertices, in the world frame, beside the world.
        TriangleMesh mesh = read_ply(e.geometry.mesh_file);
        for (Eigen::Vector3d& v : mesh.vertices) v = linear * v + shift;
        const std::string name = options.mesh_folder + "/" + model_name + ".ply";
        meshes.emplace_back(name, ply_bytes(mesh));
        placement.uri = fs::path(name).generic_string();
    }
    placement.model_from_mesh = model_from_world * world_from_mesh;
    return placement;
}

void write_geometry(XmlWriter& xml, const Element& e, const MeshPlacement* mesh) {
    if (mesh != nullptr) {
        const Eigen::Isometry3d& m = mesh->model_from_mesh;
        // + 0.0 turns a computed -0 into 0.
        const Eigen::Vector3d xyz = m.translation().array() + 0.0;
        const Eigen::Vector3d rpy = rpy_from_rotation(m.linear()).array() + 0.0;
        xml.leaf("pose", numbers(xyz) + " " + numbers(rpy));
    }
    xml.open("geometry");
    const Geometry& g = e.geometry;
    switch (g.type) {
        case GeometryType::kBox:
            xml.open("box");
            xml.leaf("size", numbers(g.size));
            xml.close("box");
            break;
        case GeometryType::kCylinder:
            xml.open("cylinder");
            xml.leaf("radius", number(g.radius));
            xml.leaf("length", number(g.length));
            xml.close("cylinder");
            break;
        case GeometryType::kSphere:
            xml.open("sphere");
            xml.leaf("radius", number(g.radius));
            xml.close("sphere");
            break;
        case GeometryType::kMesh:
            xml.open("mesh");
            xml.leaf("uri", mesh->uri);
            xml.leaf("scale", numbers(mesh->scale));
            xml.close("mesh");
            break;
    }
    xml.close("geometry");
}

void write_model(XmlWriter& xml, const Element& e, const SdfOptions& options,
                 FileSet& meshes) {
    const std::string name = sdf_model_name(e.id);
    MeshPlacement placement;
    const bool is_mesh = e.geometry.type == GeometryType::kMesh;
    if (is_mesh) placement = place_mesh(e, name, options, meshes);
    const MeshPlacement* mesh = is_mesh ? &placement : nullptr;

    xml.open("model", {{"name", name}});
    xml.leaf("static", e.is_static ? "true" : "false");
    xml.leaf("pose", numbers(e.pose.xyz) + " " + numbers(e.pose.rpy));
    xml.open("link", {{"name", "link"}});
    if (e.collision) {
        xml.open("collision", {{"name", "collision"}});
        write_geometry(xml, e, mesh);
        xml.close("collision");
    }
    xml.open("visual", {{"name", "visual"}});
    write_geometry(xml, e, mesh);
    xml.open("material");
    xml.leaf("ambient", numbers(e.rgba));
    xml.leaf("diffuse", numbers(e.rgba));
    xml.close("material");
    xml.close("visual");
    xml.close("link");
    xml.close("model");
}

}  // namespace

std::string mesh_uri(const std::string& file, const std::string& dir) {
    const fs::path target = absolute_normal(file);
    const fs::path relative = target.lexically_relative(absolute_normal(dir));
    return relative.empty() ? target.generic_string() : relative.generic_string();
}

std::string sdf_model_name(const std::string& id) {
    std::string cleaned;
    bool in_run = false;
    for (const char c : id) {
        const bool kept = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') ||
                          (c >= '0' && c <= '9') || c == '_';
        if (kept) {
            cleaned += c;
            in_run = false;
        } else if (!in_run) {
            cleaned += '_';
            in_run = true;
        }
    }
    const std::size_t first = cleaned.find_first_not_of('_');
    cleaned = first == std::string::npos
                  ? std::string("element")
                  : cleaned.substr(first, cleaned.find_last_not_of('_') - first + 1);
    return "ifc_" + cleaned.substr(0, 48) + "_" + sha1_hex(id).substr(0, 8);
}

SdfWorld sdf_world(const Scene& scene, const std::vector<Element>& elements,
                   const std::string& world_name, const SdfOptions& options) {
    std::vector<const Element*> sorted;
    sorted.reserve(elements.size());
    for (const Element& e : elements) sorted.push_back(&e);
    std::stable_sort(sorted.begin(), sorted.end(),
                     [](const Element* a, const Element* b) { return a->id < b->id; });

    SdfWorld world;
    XmlWriter xml;
    xml.text().reserve(1024 + 900 * elements.size());
    xml.text() += "<?xml version=\"1.0\"?>\n";
    xml.open("sdf", {{"version", "1.10"}});
    xml.open("world", {{"name", world_name}});
    xml.open("physics", {{"name", "default_physics"}, {"type", "ignored"}});
    xml.leaf("max_step_size", "0.003");
    xml.leaf("real_time_factor", "1.0");
    xml.close("physics");
    xml.empty("plugin", {{"filename", "gz-sim-physics-system"},
                         {"name", "gz::sim::systems::Physics"}});
    xml.empty("plugin", {{"filename", "gz-sim-user-commands-system"},
                         {"name", "gz::sim::systems::UserCommands"}});
    xml.empty("plugin", {{"filename", "gz-sim-scene-broadcaster-system"},
                         {"name", "gz::sim::systems::SceneBroadcaster"}});
    // reference-pipeline §2: without Sensors a camera renders nothing; without Imu the
    // robot's EKF runs on wheel odometry alone.
    xml.open("plugin", {{"filename", "gz-sim-sensors-system"},
                        {"name", "gz::sim::systems::Sensors"}});
    xml.leaf("render_engine", "ogre2");
    xml.close("plugin");
    xml.empty("plugin",
              {{"filename", "gz-sim-imu-system"}, {"name", "gz::sim::systems::Imu"}});
    xml.leaf("gravity", numbers(scene.gravity));
    xml.open("scene");
    xml.leaf("ambient", "0.55 0.55 0.55 1");
    xml.leaf("background", "0.78 0.84 0.92 1");
    xml.leaf("shadows", "false");
    xml.close("scene");
    xml.open("light", {{"type", "directional"}, {"name", "sun"}});
    xml.leaf("cast_shadows", "false");
    xml.leaf("pose", "0 0 10 0 0 0");
    xml.leaf("diffuse", "0.9 0.9 0.9 1");
    xml.leaf("direction", "-0.4 0.2 -0.9");
    xml.close("light");
    for (const Element* e : sorted) write_model(xml, *e, options, world.meshes);
    xml.close("world");
    xml.close("sdf");
    world.sdf = std::move(xml.text());
    return world;
}

}  // namespace deltaseek
