// The one writer of every file FGControl writes: the target is replaced
// whole or not at all, and failures name the file.
#include "storage/AtomicFile.h"

#include "framework/FWError.h"

#include <gtest/gtest.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <random>
#include <string>

namespace fs = std::filesystem;

namespace {

// A fresh directory under the system's temporary directory, removed at the end.
class TemporaryDirectory {
public:
    TemporaryDirectory() {
        std::random_device random;
        path_ = fs::temp_directory_path() / ("fgc-atomicfile-" + std::to_string(random()));
        fs::create_directories(path_);
    }
    ~TemporaryDirectory() {
        std::error_code ignored;
        fs::remove_all(path_, ignored);
    }
    std::string file(const std::string& name) const { return (path_ / name).string(); }
    std::size_t entries() const { return static_cast<std::size_t>(std::distance(fs::directory_iterator(path_), {})); }

private:
    fs::path path_;
};

std::string readAll(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string messageOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const FWError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(AtomicFile, ReplacesTheFileAndLeavesNoTemporaryFile) {
    TemporaryDirectory dir;
    const std::string path = dir.file("a.txt");
    writeFileAtomically(path, "first");
    writeFileAtomically(path, "second");
    EXPECT_EQ(readAll(path), "second");
    EXPECT_EQ(dir.entries(), 1u);
}

TEST(AtomicFile, AnUncommittedWriteChangesNothing) {
    TemporaryDirectory dir;
    const std::string path = dir.file("a.txt");
    writeFileAtomically(path, "kept");
    {
        AtomicFile file(path);
        file.write("half of something");
    }  // destroyed without commit, as after an exception
    EXPECT_EQ(readAll(path), "kept");
    EXPECT_EQ(dir.entries(), 1u);
}

TEST(AtomicFile, KeepsTheModeOfTheFileItReplaces) {
    TemporaryDirectory dir;
    const std::string path = dir.file("script.sh");
    writeFileAtomically(path, "one");
    fs::permissions(path, fs::perms::owner_read | fs::perms::owner_write | fs::perms::owner_exec);
    writeFileAtomically(path, "two");
    EXPECT_NE(fs::status(path).permissions() & fs::perms::owner_exec, fs::perms::none);
}

TEST(AtomicFile, AMissingDirectoryIsNamed) {
    TemporaryDirectory dir;
    const std::string path = dir.file("nowhere/a.txt");
    const std::string m = messageOf([&] { writeFileAtomically(path, "x"); });
    EXPECT_NE(m.find(path), std::string::npos) << m;
    EXPECT_NE(m.find("no such directory"), std::string::npos) << m;
}

TEST(AtomicFile, DiskFullIsSaidInWords) {
    EXPECT_EQ(describeFileError(ENOSPC), "disk full");
    EXPECT_EQ(describeFileError(EDQUOT), "disk full");
}

}  // namespace
