#pragma once

// File writing of the CLI and the library's own writers (not installed: engine/src is
// private). FileSet, which the report writers return, is public in deltaseek/file_set.h.

#include <fstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "deltaseek/file_set.h"

namespace deltaseek {

// Writes `content` to `path` through a temporary file in the same folder and a
// rename, so a reader never sees half a file and a failed run leaves nothing.
// Throws InputError naming the path when the folder is missing or not writable, or
// when `path` is a folder.
void write_file_atomically(const std::string& path, const std::string& content);

// A file written piece by piece with the guarantee of write_file_atomically: the pieces
// go to a temporary file beside `path`, renamed to `path` by commit(); destroyed
// without commit() (an error, an exception), the temporary is removed and `path` is
// untouched. The constructor checks the folder as write_file_atomically does and
// throws the same InputError; append() and commit() throw InputError naming `path`
// when the system refuses a write (a full disk).
class AtomicFileWriter {
  public:
    explicit AtomicFileWriter(std::string path);
    ~AtomicFileWriter();
    AtomicFileWriter(const AtomicFileWriter&) = delete;
    AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

    void append(std::string_view piece);
    void commit();

  private:
    std::string path_;
    std::string temporary_;
    std::ofstream out_;
    bool committed_ = false;
};

// Writes every file of `files` into `dir` (created when missing; its parent must
// exist) and touches nothing else there: files of other names, a user's notes beside
// a report, stay as they are. Every file is first written in full to a temporary
// file beside its final name; only when all are written are they renamed into place,
// so a failed run leaves `dir` as it was (and removes a `dir` it created). Throws
// InputError naming the path that could not be written.
void write_folder_atomically(const std::string& dir, const FileSet& files);

}  // namespace deltaseek
