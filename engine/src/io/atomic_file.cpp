#include "io/atomic_file.h"

#include <unistd.h>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "deltaseek/error.h"

namespace deltaseek {
namespace {

namespace fs = std::filesystem;

fs::path temporary_beside(const fs::path& target) {
    return target.parent_path() /
           ("." + target.filename().string() + ".tmp" + std::to_string(::getpid()));
}

// Writes `content` to `temporary` in full, or throws naming `target` (the file the
// user asked for) with the system's reason.
void write_whole(const fs::path& temporary, const fs::path& target,
                 const std::string& content) {
    errno = 0;
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) {
        const int error = errno;
        throw InputError(target.string(),
                         "cannot write: " + std::string(error ? std::strerror(error)
                                                              : "cannot create a file in "
                                                                "its folder"));
    }
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
        const int error = errno;
        out.close();
        std::error_code ec;
        fs::remove(temporary, ec);
        throw InputError(
            target.string(),
            "cannot write: " + std::string(error ? std::strerror(error) : "short write"));
    }
}

void require_folder(const fs::path& folder, const std::string& what) {
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) {
        throw InputError(what,
                         "cannot write: folder '" + folder.string() + "' does not exist");
    }
}

void require_not_folder(const fs::path& target) {
    std::error_code ec;
    if (fs::is_directory(target, ec)) {
        throw InputError(target.string(), "cannot write: is a folder, expected a file");
    }
}

// A relative name that stays inside the output folder.
void require_inside(const std::string& dir, const std::string& name) {
    const fs::path relative = fs::path(name).lexically_normal();
    if (name.empty() || relative.is_absolute() || *relative.begin() == "..") {
        throw InputError(dir,
                         "cannot write '" + name + "': not a name inside the folder");
    }
}

// Undoes a partly written folder: removes the temporaries, then the folders this
// run created (deepest first), and only while they are empty.
struct Staging {
    std::vector<std::pair<fs::path, fs::path>> files;  // temporary, final
    std::vector<fs::path> created_folders;

    void roll_back() {
        std::error_code ec;
        for (const auto& file : files) fs::remove(file.first, ec);
        for (auto it = created_folders.rbegin(); it != created_folders.rend(); ++it) {
            fs::remove(*it, ec);  // fails, harmlessly, on a folder that is not empty
        }
    }

    void create_folder(const fs::path& folder, const std::string& what) {
        std::error_code ec;
        if (fs::is_directory(folder, ec)) return;
        if (fs::exists(folder, ec)) {
            throw InputError(folder.string(), "cannot write: exists and is not a folder");
        }
        if (!fs::create_directory(folder, ec) || ec) {
            throw InputError(
                what, "cannot create folder '" + folder.string() + "': " + ec.message());
        }
        created_folders.push_back(folder);
    }
};

}  // namespace

void write_file_atomically(const std::string& path, const std::string& content) {
    // One file is a stream of one piece: the writer's checks, temporary and rename
    // (and on any error the temporary removed by its destructor).
    AtomicFileWriter out(path);
    out.append(content);
    out.commit();
}

AtomicFileWriter::AtomicFileWriter(std::string path) : path_(std::move(path)) {
    const fs::path target(path_);
    const fs::path folder =
        target.has_parent_path() ? target.parent_path() : fs::path(".");
    require_folder(folder, path_);
    require_not_folder(target);
    temporary_ = temporary_beside(folder / target.filename()).string();
    errno = 0;
    out_.open(temporary_, std::ios::binary | std::ios::trunc);
    if (!out_) {
        const int error = errno;
        throw InputError(path_,
                         "cannot write: " + std::string(error ? std::strerror(error)
                                                              : "cannot create a file in "
                                                                "its folder"));
    }
}

AtomicFileWriter::~AtomicFileWriter() {
    if (committed_) return;
    out_.close();
    std::error_code ec;
    fs::remove(temporary_, ec);
}

void AtomicFileWriter::append(std::string_view piece) {
    if (committed_) throw std::logic_error("AtomicFileWriter::append after commit");
    errno = 0;
    out_.write(piece.data(), static_cast<std::streamsize>(piece.size()));
    if (!out_) {
        const int error = errno;
        throw InputError(
            path_,
            "cannot write: " + std::string(error ? std::strerror(error) : "short write"));
    }
}

void AtomicFileWriter::commit() {
    if (committed_) throw std::logic_error("AtomicFileWriter::commit twice");
    errno = 0;
    out_.flush();
    out_.close();
    if (!out_) {
        const int error = errno;
        throw InputError(
            path_,
            "cannot write: " + std::string(error ? std::strerror(error) : "short write"));
    }
    std::error_code ec;
    fs::rename(temporary_, path_, ec);
    if (ec) throw InputError(path_, "cannot write: " + ec.message());
    committed_ = true;
}

void write_folder_atomically(const std::string& dir, const FileSet& files) {
    const fs::path target = fs::path(dir).lexically_normal();
    const fs::path parent =
        target.has_parent_path() ? target.parent_path() : fs::path(".");
    require_folder(parent, dir);
    for (const auto& file : files) require_inside(dir, file.first);

    Staging staging;
    try {
        staging.create_folder(target, dir);
        for (const auto& [name, content] : files) {
            const fs::path final_path = target / fs::path(name).lexically_normal();
            fs::path folder = target;
            for (const fs::path& part :
                 final_path.parent_path().lexically_relative(target)) {
                if (part == ".") continue;
                folder /= part;
                staging.create_folder(folder, dir);
            }
            require_not_folder(final_path);
            const fs::path temporary = temporary_beside(final_path);
            staging.files.emplace_back(temporary, final_path);
            write_whole(temporary, final_path, content);
        }
        for (const auto& [temporary, final_path] : staging.files) {
            std::error_code ec;
            fs::rename(temporary, final_path, ec);
            if (ec)
                throw InputError(final_path.string(), "cannot write: " + ec.message());
        }
    } catch (...) {
        staging.roll_back();
        throw;
    }
}

}  // namespace deltaseek
