#include "deltaseek/mesh_io.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

#include <Eigen/Geometry>

#include "deltaseek/error.h"
#include "io/atomic_file.h"

namespace deltaseek {
namespace {

template <typename T>
void put(std::string& out, T value) {
    static_assert(std::endian::native == std::endian::little,
                  "PLY writer assumes little endian");
    char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    out.append(bytes, sizeof(T));
}

enum class PlyType {
    kInt8,
    kUint8,
    kInt16,
    kUint16,
    kInt32,
    kUint32,
    kFloat32,
    kFloat64
};

bool parse_type(const std::string& name, PlyType& type) {
    static const std::pair<const char*, PlyType> kTypes[] = {
        {"char", PlyType::kInt8},      {"int8", PlyType::kInt8},
        {"uchar", PlyType::kUint8},    {"uint8", PlyType::kUint8},
        {"short", PlyType::kInt16},    {"int16", PlyType::kInt16},
        {"ushort", PlyType::kUint16},  {"uint16", PlyType::kUint16},
        {"int", PlyType::kInt32},      {"int32", PlyType::kInt32},
        {"uint", PlyType::kUint32},    {"uint32", PlyType::kUint32},
        {"float", PlyType::kFloat32},  {"float32", PlyType::kFloat32},
        {"double", PlyType::kFloat64}, {"float64", PlyType::kFloat64}};
    for (const auto& [n, t] : kTypes) {
        if (name == n) {
            type = t;
            return true;
        }
    }
    return false;
}

int type_size(PlyType t) {
    switch (t) {
        case PlyType::kInt8:
        case PlyType::kUint8:
            return 1;
        case PlyType::kInt16:
        case PlyType::kUint16:
            return 2;
        case PlyType::kInt32:
        case PlyType::kUint32:
        case PlyType::kFloat32:
            return 4;
        case PlyType::kFloat64:
            return 8;
    }
    return 0;
}

struct Property {
    std::string name;
    PlyType type = PlyType::kFloat32;
    bool is_list = false;
    PlyType count_type = PlyType::kUint8;
};

struct PlyElement {
    std::string name;
    long count = 0;
    std::vector<Property> properties;
};

// Reads values one at a time from the body in the file's format.
class Reader {
  public:
    Reader(const std::string& path, const std::string& body, std::size_t offset,
           int format)
        : path_(path), body_(body), pos_(offset), format_(format) {
        if (format_ == 0) text_.str(body_.substr(offset));
    }

    double read(PlyType type) {
        if (format_ == 0) {
            double value;
            if (!(text_ >> value)) throw InputError(path_, "ascii PLY body ends early");
            return value;
        }
        const int n = type_size(type);
        if (pos_ + static_cast<std::size_t>(n) > body_.size()) {
            throw InputError(path_,
                             "PLY file is shorter than its header says (truncated)");
        }
        unsigned char bytes[8];
        std::memcpy(bytes, body_.data() + pos_, static_cast<std::size_t>(n));
        pos_ += static_cast<std::size_t>(n);
        const bool swap = (format_ == 2) == (std::endian::native == std::endian::little);
        if (swap) std::reverse(bytes, bytes + n);
        switch (type) {
            case PlyType::kInt8:
                return static_cast<std::int8_t>(bytes[0]);
            case PlyType::kUint8:
                return bytes[0];
            case PlyType::kInt16: {
                std::int16_t v;
                std::memcpy(&v, bytes, 2);
                return v;
            }
            case PlyType::kUint16: {
                std::uint16_t v;
                std::memcpy(&v, bytes, 2);
                return v;
            }
            case PlyType::kInt32: {
                std::int32_t v;
                std::memcpy(&v, bytes, 4);
                return v;
            }
            case PlyType::kUint32: {
                std::uint32_t v;
                std::memcpy(&v, bytes, 4);
                return v;
            }
            case PlyType::kFloat32: {
                float v;
                std::memcpy(&v, bytes, 4);
                return v;
            }
            case PlyType::kFloat64: {
                double v;
                std::memcpy(&v, bytes, 8);
                return v;
            }
        }
        return 0.0;
    }

  private:
    const std::string& path_;
    const std::string& body_;
    std::size_t pos_;
    int format_;  // 0 ascii, 1 binary little endian, 2 binary big endian
    std::istringstream text_;
};

}  // namespace

double TriangleMesh::area() const {
    double total = 0.0;
    for (const Eigen::Vector3i& t : triangles) {
        total += 0.5 * (vertices[t[1]] - vertices[t[0]])
                           .cross(vertices[t[2]] - vertices[t[0]])
                           .norm();
    }
    return total;
}

std::string ply_bytes(const TriangleMesh& mesh) {
    std::string out =
        "ply\nformat binary_little_endian 1.0\ncomment deltaseek mesh: metres, world "
        "frame, z "
        "up\nelement vertex " +
        std::to_string(mesh.vertices.size()) +
        "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
        std::to_string(mesh.triangles.size()) +
        "\nproperty list uchar int vertex_indices\nend_header\n";
    out.reserve(out.size() + mesh.vertices.size() * 12 + mesh.triangles.size() * 13);
    for (const Eigen::Vector3d& v : mesh.vertices) {
        for (int k = 0; k < 3; ++k) put(out, static_cast<float>(v[k]));
    }
    for (const Eigen::Vector3i& t : mesh.triangles) {
        put(out, static_cast<std::uint8_t>(3));
        for (int k = 0; k < 3; ++k) put(out, static_cast<std::int32_t>(t[k]));
    }
    return out;
}

void write_ply(const std::string& path, const TriangleMesh& mesh) {
    write_file_atomically(path, ply_bytes(mesh));
}

TriangleMesh read_ply(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "cannot open the mesh file");
    std::ostringstream buffer;
    buffer << in.rdbuf();
    const std::string body = buffer.str();
    if (body.compare(0, 4, "ply\n") != 0 && body.compare(0, 5, "ply\r\n") != 0) {
        throw InputError(path, 1, "not a PLY file (it must start with 'ply')");
    }
    const std::size_t end = body.find("end_header");
    if (end == std::string::npos) throw InputError(path, "PLY header has no end_header");
    const std::size_t data = body.find('\n', end);
    if (data == std::string::npos) throw InputError(path, "PLY header has no end_header");

    std::istringstream header(body.substr(0, end));
    std::string line;
    int format = -1;
    int line_number = 0;
    std::vector<PlyElement> elements;
    while (std::getline(header, line)) {
        ++line_number;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        std::istringstream words(line);
        std::string word;
        words >> word;
        if (word == "format") {
            std::string kind;
            words >> kind;
            if (kind == "ascii")
                format = 0;
            else if (kind == "binary_little_endian")
                format = 1;
            else if (kind == "binary_big_endian")
                format = 2;
            else
                throw InputError(path, line_number, "unknown PLY format " + quote_value(kind));
        } else if (word == "element") {
            PlyElement e;
            words >> e.name >> e.count;
            if (!words || e.count < 0)
                throw InputError(path, line_number, "bad element line");
            elements.push_back(e);
        } else if (word == "property") {
            if (elements.empty())
                throw InputError(path, line_number, "property before element");
            Property p;
            std::string type;
            words >> type;
            if (type == "list") {
                std::string count_type, item_type;
                words >> count_type >> item_type >> p.name;
                p.is_list = true;
                if (!parse_type(count_type, p.count_type) ||
                    !parse_type(item_type, p.type)) {
                    throw InputError(path, line_number, "unknown PLY list type");
                }
            } else {
                words >> p.name;
                if (!parse_type(type, p.type)) {
                    throw InputError(path, line_number,
                                     "unknown PLY type " + quote_value(type));
                }
            }
            elements.back().properties.push_back(p);
        }
    }
    if (format < 0) throw InputError(path, "PLY header has no format line");

    TriangleMesh mesh;
    Reader reader(path, body, data + 1, format);
    for (const PlyElement& e : elements) {
        int ix = -1, iy = -1, iz = -1, faces = -1;
        for (int k = 0; k < static_cast<int>(e.properties.size()); ++k) {
            const std::string& n = e.properties[static_cast<std::size_t>(k)].name;
            if (n == "x") ix = k;
            if (n == "y") iy = k;
            if (n == "z") iz = k;
            if (n == "vertex_indices" || n == "vertex_index") faces = k;
        }
        if (e.name == "vertex" && (ix < 0 || iy < 0 || iz < 0)) {
            throw InputError(path, "PLY vertex element needs x, y and z");
        }
        for (long row = 0; row < e.count; ++row) {
            Eigen::Vector3d v = Eigen::Vector3d::Zero();
            for (int k = 0; k < static_cast<int>(e.properties.size()); ++k) {
                const Property& p = e.properties[static_cast<std::size_t>(k)];
                if (!p.is_list) {
                    const double value = reader.read(p.type);
                    if (k == ix) v.x() = value;
                    if (k == iy) v.y() = value;
                    if (k == iz) v.z() = value;
                    continue;
                }
                const long n = static_cast<long>(reader.read(p.count_type));
                std::vector<int> polygon(static_cast<std::size_t>(std::max(0L, n)));
                for (long i = 0; i < n; ++i)
                    polygon[i] = static_cast<int>(reader.read(p.type));
                if (e.name != "face" || k != faces) continue;
                for (long i = 1; i + 1 < n; ++i) {
                    mesh.triangles.emplace_back(polygon[0], polygon[i], polygon[i + 1]);
                }
            }
            if (e.name == "vertex") mesh.vertices.push_back(v);
        }
    }
    for (const Eigen::Vector3i& t : mesh.triangles) {
        for (int k = 0; k < 3; ++k) {
            if (t[k] < 0 || t[k] >= static_cast<int>(mesh.vertices.size())) {
                throw InputError(
                    path, "PLY face index " + std::to_string(t[k]) + " out of range (" +
                              std::to_string(mesh.vertices.size()) + " vertices)");
            }
        }
    }
    return mesh;
}

}  // namespace deltaseek
