#include "storage/AtomicFile.h"

#include "framework/FWError.h"

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace {

std::string directoryOf(const std::string& path) {
    const std::size_t slash = path.find_last_of('/');
    if (slash == std::string::npos) return ".";
    if (slash == 0) return "/";
    return path.substr(0, slash);
}

// The file a symbolic link finally names (the path itself if it is no link
// or does not exist yet).
std::string resolveLinks(const std::string& path) {
    std::string current = path;
    for (int hops = 0; hops < 40; ++hops) {
        struct stat info {};
        if (::lstat(current.c_str(), &info) != 0 || !S_ISLNK(info.st_mode)) return current;
        std::vector<char> buffer(PATH_MAX + 1);
        const ssize_t n = ::readlink(current.c_str(), buffer.data(), buffer.size() - 1);
        if (n < 0) return current;
        std::string target(buffer.data(), static_cast<std::size_t>(n));
        current = (!target.empty() && target[0] == '/') ? target : directoryOf(current) + "/" + target;
    }
    return current;
}

void syncDirectory(const std::string& directory, const std::string& pathForMessages) {
    const int fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;  // not every file system lets a directory be opened: the rename is done anyway
    const int result = ::fsync(fd);
    const int error = errno;
    ::close(fd);
    // EINVAL: the file system does not sync directories (e.g. some FUSE ones).
    if (result != 0 && error != EINVAL && error != EROFS)
        throw FWError::inFile(pathForMessages, -1, "cannot make the save durable: " + describeFileError(error));
}

}  // namespace

std::string describeFileError(int error) {
    switch (error) {
        case ENOSPC:
        case EDQUOT:
            return "disk full";
        case EACCES:
        case EPERM:
            return "permission denied";
        case EROFS:
            return "read-only file system";
        case ENOENT:
            return "no such directory";
        case EISDIR:
            return "is a directory";
        default:
            return std::strerror(error);
    }
}

AtomicFile::AtomicFile(std::string path, std::string nameForMessages)
    : path_(std::move(path)), name_(nameForMessages.empty() ? path_ : std::move(nameForMessages)) {
    if (path_.empty()) throw FWError("cannot save: no file name given");
    targetPath_ = resolveLinks(path_);
    std::string pattern = targetPath_ + ".tmp-XXXXXX";
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    fd_ = ::mkostemp(name.data(), O_CLOEXEC);
    if (fd_ < 0) fail("cannot save", errno);
    tempPath_ = name.data();
    // mkostemp creates the file 0600: give it the mode the target has, or a
    // new file's default.
    struct stat info {};
    mode_t mode;
    if (::stat(targetPath_.c_str(), &info) == 0) {
        mode = info.st_mode & 07777;
    } else {
        const mode_t mask = ::umask(0);
        ::umask(mask);
        mode = 0666 & ~mask;
    }
    if (::fchmod(fd_, mode) != 0) fail("cannot save", errno);
}

AtomicFile::~AtomicFile() {
    if (!committed_) discard();
}

void AtomicFile::discard() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    if (!tempPath_.empty()) ::unlink(tempPath_.c_str());
    tempPath_.clear();
}

void AtomicFile::fail(const std::string& action, int error) {
    discard();
    throw FWError::inFile(name_, -1, action + ": " + describeFileError(error) + " (the previous file is unchanged)");
}

void AtomicFile::write(const char* data, std::size_t size) {
    if (fd_ < 0) throw FWError::inFile(name_, -1, "cannot save: the file is already closed");
    while (size > 0) {
        const ssize_t n = ::write(fd_, data, size);
        if (n < 0) {
            if (errno == EINTR) continue;
            fail("cannot save", errno);
        }
        if (n == 0) fail("cannot save", ENOSPC);  // a zero-byte write of a non-empty buffer: nothing more fits
        data += n;
        size -= static_cast<std::size_t>(n);
    }
}

void AtomicFile::commit() {
    if (fd_ < 0) throw FWError::inFile(name_, -1, "cannot save: the file is already closed");
    if (::fdatasync(fd_) != 0 && errno != EINVAL) fail("cannot save", errno);
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0 && errno != EINTR) {
        const int error = errno;
        fail("cannot save", error);
    }
    if (::rename(tempPath_.c_str(), targetPath_.c_str()) != 0) fail("cannot replace the file", errno);
    tempPath_.clear();
    committed_ = true;
    syncDirectory(directoryOf(targetPath_), name_);
}

void writeFileAtomically(const std::string& path, std::string_view bytes) {
    AtomicFile file(path);
    file.write(bytes);
    file.commit();
}

void renameDurably(const std::string& from, const std::string& to) {
    if (::rename(from.c_str(), to.c_str()) != 0)
        throw FWError::inFile(to, -1, "cannot replace the file: " + describeFileError(errno));
    syncDirectory(directoryOf(to), to);
}
