#include "matrix_gather.h"

#include <mpi.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace deltaseek::cli {
namespace {

namespace fs = std::filesystem;

constexpr int kChunk = 1 << 20;  // bytes per message
constexpr int kData = 1, kEnd = 2, kFailed = 3;

// Reads a rows file section by section, handing each section to `sink` in chunks.
class SectionReader {
  public:
    explicit SectionReader(const RankRows& rows)
        : rows_(rows), in_(rows.path(), std::ios::binary), buffer_(kChunk) {
        in_.seekg(static_cast<std::streamoff>(rows.header_bytes()));
    }

    // Section `s`: rows()[s] lines, or the rest of the file for the last section (the
    // wrist rows may hold posture names with quoted line breaks; the chassis rows are
    // numbers only). Returns false when the file cannot be read.
    bool next(std::size_t s, const std::function<void(std::string_view)>& sink) {
        if (!in_) return false;
        const bool last = s + 1 == rows_.rows().size();
        std::int64_t lines_left = rows_.rows()[s];
        while (last || lines_left > 0) {
            const std::streamoff at = in_.tellg();
            in_.read(buffer_.data(), kChunk);
            const std::streamsize got = in_.gcount();
            if (got == 0) break;
            std::size_t take = static_cast<std::size_t>(got);
            if (!last) {
                for (std::size_t i = 0; i < take; ++i) {
                    if (buffer_[i] == '\n' && --lines_left == 0) {
                        take = i + 1;
                        break;
                    }
                }
            }
            sink(std::string_view(buffer_.data(), take));
            in_.clear();
            in_.seekg(at + static_cast<std::streamoff>(take));
        }
        in_.clear();
        return last ? in_.peek() == std::char_traits<char>::eof() : lines_left == 0;
    }

  private:
    const RankRows& rows_;
    std::ifstream in_;
    std::vector<char> buffer_;
};

}  // namespace

std::string rank_rows_path(const std::string& matrix, int rank) {
    const fs::path target(matrix);
    const std::string name = "." + target.filename().string() + ".rank" +
                             std::to_string(rank) + "." + std::to_string(::getpid());
    return (target.has_parent_path() ? target.parent_path() / name : fs::path(name))
        .string();
}

RankRows::~RankRows() {
    std::error_code ec;
    fs::remove(path_, ec);
}

int gather_matrix(int rank, int ranks, const RankRows& mine, AtomicFileWriter* out,
                  std::string& error) {
    SectionReader reader(mine);
    const std::size_t sections = mine.rows().size();
    if (rank != 0) {
        for (std::size_t s = 0; s < sections; ++s) {
            const bool read = reader.next(s, [](std::string_view chunk) {
                MPI_Send(chunk.data(), static_cast<int>(chunk.size()), MPI_CHAR, 0, kData,
                         MPI_COMM_WORLD);
            });
            MPI_Send(nullptr, 0, MPI_CHAR, 0, read ? kEnd : kFailed, MPI_COMM_WORLD);
        }
        return 0;
    }

    int status = 0;
    // After a failure, what arrives is received and dropped.
    const auto append = [&](std::string_view chunk) {
        if (status != 0) return;
        try {
            out->append(chunk);
        } catch (const InputError& e) {
            status = 2;
            error = e.what();
        }
    };
    const auto unreadable = [&](int from) {
        if (status != 0) return;
        status = 1;
        error = "deltaseek-mpi: error: rank " + std::to_string(from) +
                " could not read back its matrix rows";
    };
    {
        std::ifstream in(mine.path(), std::ios::binary);
        std::string header(mine.header_bytes(), '\0');
        if (!in.read(header.data(), static_cast<std::streamsize>(header.size()))) {
            unreadable(0);
        }
        append(header);
    }
    std::string buffer(kChunk, '\0');
    for (std::size_t s = 0; s < sections; ++s) {
        if (!reader.next(s, append)) unreadable(0);
        for (int from = 1; from < ranks; ++from) {
            for (;;) {
                MPI_Status message;
                MPI_Recv(buffer.data(), kChunk, MPI_CHAR, from, MPI_ANY_TAG,
                         MPI_COMM_WORLD, &message);
                if (message.MPI_TAG == kFailed) unreadable(from);
                if (message.MPI_TAG != kData) break;
                int length = 0;
                MPI_Get_count(&message, MPI_CHAR, &length);
                append(std::string_view(buffer.data(), static_cast<std::size_t>(length)));
            }
        }
    }
    if (status == 0) {
        try {
            out->commit();
        } catch (const InputError& e) {
            status = 2;
            error = e.what();
        }
    }
    return status;
}

}  // namespace deltaseek::cli
