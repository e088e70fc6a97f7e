#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

// Replacing a file so that a reader sees either the whole old file or the
// whole new one, whatever happens during the save: a full disk, an I/O
// error, or the process killed at any instant. Qt-free (POSIX), so that the
// engine's file formats use the same writer as the setups.
//
// The new contents go to a temporary file beside the target (same directory,
// so the final rename cannot cross file systems); every write is checked, the
// data are flushed to the device (fdatasync), the temporary file is closed
// (checked: some file systems report errors only there), renamed over the
// target, and the directory is synced so that the rename itself survives a
// crash. Any failure removes the temporary file, leaves the target as it was,
// and throws FWError naming the target; a full disk reads "disk full".
//
// A symbolic link as the target is followed: the file it points to is
// replaced, the link stays. A new file gets mode 0666 minus the umask; a
// replaced file keeps its mode.
class AtomicFile {
public:
    // `nameForMessages` (default: path) is the file errors name, for a
    // helper file that stands in for the one the user asked for.
    explicit AtomicFile(std::string path, std::string nameForMessages = std::string());
    ~AtomicFile();  // discards the temporary file unless commit() succeeded
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    void write(const char* data, std::size_t size);
    void write(std::string_view bytes) { write(bytes.data(), bytes.size()); }

    // Syncs and renames the temporary file over the target. After a throw the
    // target is unchanged; commit() must not be called twice.
    void commit();

    // True once the rename over the target happened (commit() may still
    // throw afterwards, when the directory cannot be synced).
    bool replaced() const { return committed_; }

    // The target as given.
    const std::string& path() const { return path_; }

private:
    [[noreturn]] void fail(const std::string& action, int error);
    void discard();

    std::string path_;        // as given
    std::string name_;        // for messages
    std::string targetPath_;  // with a symbolic link resolved
    std::string tempPath_;
    int fd_ = -1;
    bool committed_ = false;
};

// Replaces `path` with `bytes` (an AtomicFile written in one go).
void writeFileAtomically(const std::string& path, std::string_view bytes);

// Renames `from` over `to` and syncs the directory of `to`: the rename
// survives a crash. Throws FWError naming `to`.
void renameDurably(const std::string& from, const std::string& to);

// "disk full", "permission denied", ...: the text FGControl shows for errno.
std::string describeFileError(int error);
