#include "deltaseek/provenance.h"

#include <openssl/evp.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <memory>

#include "deltaseek/error.h"

namespace deltaseek {
namespace {

// Incremental SHA-256 through OpenSSL's EVP interface.
class Sha256 {
  public:
    Sha256() : context_(EVP_MD_CTX_new(), &EVP_MD_CTX_free) {
        if (!context_ || EVP_DigestInit_ex(context_.get(), EVP_sha256(), nullptr) != 1) {
            throw std::runtime_error("SHA-256: OpenSSL could not start a digest");
        }
    }
    void update(const char* data, std::size_t size) {
        if (EVP_DigestUpdate(context_.get(), data, size) != 1) {
            throw std::runtime_error("SHA-256: OpenSSL digest update failed");
        }
    }
    std::string hex() {
        std::array<unsigned char, EVP_MAX_MD_SIZE> digest{};
        unsigned int size = 0;
        if (EVP_DigestFinal_ex(context_.get(), digest.data(), &size) != 1) {
            throw std::runtime_error("SHA-256: OpenSSL digest final failed");
        }
        static constexpr char kDigits[] = "0123456789abcdef";
        std::string text;
        for (unsigned int i = 0; i < size; ++i) {
            text.push_back(kDigits[digest[i] >> 4]);
            text.push_back(kDigits[digest[i] & 15]);
        }
        return text;
    }

  private:
    std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> context_;
};

}  // namespace

std::string sha256_of(const std::string& bytes) {
    Sha256 digest;
    digest.update(bytes.data(), bytes.size());
    return digest.hex();
}

std::string sha256_of_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "cannot open for reading");
    Sha256 digest;
    std::array<char, 1 << 16> buffer{};
    while (in) {
        in.read(buffer.data(), buffer.size());
        digest.update(buffer.data(), static_cast<std::size_t>(in.gcount()));
    }
    if (in.bad()) throw InputError(path, "read error");
    return digest.hex();
}

std::string provenance_path(const std::string& path) {
    namespace fs = std::filesystem;
    const fs::path given = fs::path(path).lexically_normal();
    if (given.is_relative()) return given.generic_string();
    std::error_code ec;
    const fs::path cwd = fs::current_path(ec);
    if (ec) return given.generic_string();
    const fs::path inside = given.lexically_relative(cwd.lexically_normal());
    if (inside.empty() || *inside.begin() == "..") return given.generic_string();
    return inside.generic_string();
}

void Provenance::add_file(const std::string& role, const std::string& path) {
    inputs.push_back({role, provenance_path(path), sha256_of_file(path)});
}

void Provenance::add_option(const std::string& name, OptionValue value) {
    options.emplace_back(name, std::move(value));
}

Provenance provenance_of(const std::string& command, const SceneBundle& bundle,
                         const Robot& robot) {
    Provenance provenance;
    provenance.command = command;
    for (const SourceFile& file : bundle.sources)
        provenance.add_file(to_string(file.role), file.path);
    std::vector<std::string> meshes;
    for (const Scene* scene : {&bundle.nominal, &bundle.actual}) {
        for (const Element& e : scene->elements) {
            if (e.geometry.type != GeometryType::kMesh) continue;
            if (std::find(meshes.begin(), meshes.end(), e.geometry.mesh_file) !=
                meshes.end())
                continue;
            meshes.push_back(e.geometry.mesh_file);
            provenance.add_file("mesh", e.geometry.mesh_file);
        }
    }
    if (!robot.path.empty()) provenance.add_file("robot", robot.path);
    return provenance;
}

}  // namespace deltaseek
