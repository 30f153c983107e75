#include "deltaseek/atomic_file.h"

#include <unistd.h>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "deltaseek/error.h"

namespace deltaseek {

void write_file_atomically(const std::string& path, const std::string& content) {
    namespace fs = std::filesystem;
    const fs::path target(path);
    const fs::path folder =
        target.has_parent_path() ? target.parent_path() : fs::path(".");
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) {
        throw InputError(path,
                         "cannot write: folder '" + folder.string() + "' does not exist");
    }
    const fs::path temporary =
        folder / ("." + target.filename().string() + ".tmp" + std::to_string(::getpid()));
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        if (!out) {
            throw InputError(path, std::string("cannot write: ") + std::strerror(errno));
        }
        out.write(content.data(), static_cast<std::streamsize>(content.size()));
        out.flush();
        if (!out) {
            fs::remove(temporary, ec);
            throw InputError(path, "cannot write: short write");
        }
    }
    fs::rename(temporary, target, ec);
    if (ec) {
        fs::remove(temporary, ec);
        throw InputError(path, "cannot write: " + ec.message());
    }
}

void write_folder_atomically(const std::string& dir, const FileSet& files) {
    namespace fs = std::filesystem;
    const fs::path target = fs::path(dir).lexically_normal();
    const fs::path parent =
        target.has_parent_path() ? target.parent_path() : fs::path(".");
    std::error_code ec;
    if (!fs::is_directory(parent, ec)) {
        throw InputError(dir,
                         "cannot write: folder '" + parent.string() + "' does not exist");
    }
    if (fs::exists(target, ec) && !fs::is_directory(target, ec)) {
        throw InputError(dir, "cannot write: exists and is not a folder");
    }
    const std::string suffix = std::to_string(::getpid());
    const fs::path staging =
        parent / ("." + target.filename().string() + ".new" + suffix);
    const fs::path retired =
        parent / ("." + target.filename().string() + ".old" + suffix);
    fs::remove_all(staging, ec);
    if (!fs::create_directory(staging, ec)) {
        throw InputError(dir, "cannot write: " + ec.message());
    }
    try {
        for (const auto& [name, content] : files) {
            write_file_atomically((staging / name).string(), content);
        }
    } catch (...) {
        fs::remove_all(staging, ec);
        throw;
    }
    const bool replacing = fs::exists(target, ec);
    if (replacing) fs::rename(target, retired, ec);
    if (!ec) fs::rename(staging, target, ec);
    if (ec) {
        if (replacing && !fs::exists(target)) fs::rename(retired, target);
        fs::remove_all(staging);
        throw InputError(dir, "cannot write: " + ec.message());
    }
    fs::remove_all(retired, ec);
}

}  // namespace deltaseek
