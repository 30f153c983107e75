#include "io/atomic_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "deltaseek/error.h"
#include "test_paths.h"

namespace deltaseek {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& path) { return test::read_file(path.string()); }

fs::path fresh_folder(const std::string& name) {
    const fs::path dir =
        fs::path(test::write_temp_file(name + "/.keep", "")).parent_path();
    fs::remove(dir / ".keep");
    return dir;
}

std::string error_of(const std::string& dir, const FileSet& files) {
    try {
        write_folder_atomically(dir, files);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(WriteFolderAtomically, LeavesFilesItDidNotWriteAlone) {
    const fs::path dir = fresh_folder("atomic_keep");
    std::ofstream(dir / "thesis.tex") << "\\chapter{mine}";
    std::ofstream(dir / "study.json") << "old";
    write_folder_atomically(dir.string(),
                            {{"study.json", "new"}, {"meshes/a.ply", "ply"}});
    EXPECT_EQ(read(dir / "thesis.tex"), "\\chapter{mine}");
    EXPECT_EQ(read(dir / "study.json"), "new");
    EXPECT_EQ(read(dir / "meshes/a.ply"), "ply");
    for (const auto& entry : fs::recursive_directory_iterator(dir)) {
        EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos)
            << entry.path();
    }
}

TEST(WriteFolderAtomically, CreatesAMissingFolder) {
    const fs::path dir = fresh_folder("atomic_parent") / "report";
    write_folder_atomically(dir.string(), {{"a.txt", "a"}});
    EXPECT_EQ(read(dir / "a.txt"), "a");
}

TEST(WriteFolderAtomically, WritesIntoTheCurrentFolderNamedDot) {
    const fs::path dir = fresh_folder("atomic_dot");
    const fs::path before = fs::current_path();
    fs::current_path(dir);
    EXPECT_NO_THROW(write_folder_atomically(".", {{"a.txt", "a"}}));
    fs::current_path(before);
    EXPECT_EQ(read(dir / "a.txt"), "a");
}

TEST(WriteFolderAtomically, AFailureChangesNothing) {
    const fs::path dir = fresh_folder("atomic_fail");
    std::ofstream(dir / "study.json") << "old";
    fs::create_directory(dir / "b.svg");  // a folder where a file must go
    const std::string message = error_of(
        dir.string(), {{"study.json", "new"}, {"sub/c.txt", "c"}, {"b.svg", "b"}});
    EXPECT_NE(message.find("b.svg: cannot write: is a folder"), std::string::npos)
        << message;
    EXPECT_EQ(read(dir / "study.json"), "old");
    EXPECT_FALSE(fs::exists(dir / "sub"));
    int entries = 0;
    for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir)) ++entries;
    EXPECT_EQ(entries, 2);  // study.json and the b.svg folder, no temporaries
}

TEST(WriteFolderAtomically, RemovesAFolderItCreatedWhenItFails) {
    const fs::path dir = fresh_folder("atomic_created") / "report";
    EXPECT_NE(error_of(dir.string(), {{"a.txt", "a"}, {"../escape.txt", "x"}}), "");
    EXPECT_FALSE(fs::exists(dir));
    EXPECT_FALSE(fs::exists(dir.parent_path() / "escape.txt"));
}

TEST(WriteFolderAtomically, NamesWhatIsWrong) {
    const fs::path dir = fresh_folder("atomic_errors");
    std::ofstream(dir / "plain") << "x";
    EXPECT_EQ(error_of((dir / "plain").string(), {{"a", "a"}}),
              (dir / "plain").string() + ": cannot write: exists and is not a folder");
    EXPECT_EQ(error_of("/nonexistent/deltaseek/out", {{"a", "a"}}),
              "/nonexistent/deltaseek/out: cannot write: folder '/nonexistent/deltaseek' "
              "does not exist");
}

TEST(WriteFileAtomically, RefusesAFolderWithAReason) {
    const fs::path dir = fresh_folder("atomic_file");
    try {
        write_file_atomically(dir.string(), "x");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), dir.string() +
                                             ": cannot write: is a folder, "
                                             "expected a file");
    }
    write_file_atomically((dir / "a.json").string(), "{}");
    EXPECT_EQ(read(dir / "a.json"), "{}");
}

}  // namespace
}  // namespace deltaseek
