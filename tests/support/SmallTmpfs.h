#pragma once

// A small tmpfs for disk-full tests: mounted in a fresh temporary directory
// (root only, which CI is), filled up on request, unmounted at the end.
// Where mounting is not possible, mounted() is false and whyNot() says why,
// so that the test can skip with a visible message.

#include <QDir>
#include <QFile>
#include <QString>
#include <QTemporaryDir>

#include <cerrno>
#include <cstring>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/mount.h>
#include <unistd.h>

class SmallTmpfs {
public:
    explicit SmallTmpfs(std::size_t bytes) {
        if (!dir_.isValid()) {
            whyNot_ = "no temporary directory";
            return;
        }
        const std::string options = "size=" + std::to_string(bytes);
        if (::mount("tmpfs", dir_.path().toLocal8Bit().constData(), "tmpfs", MS_NOSUID | MS_NODEV,
                    options.c_str()) != 0) {
            whyNot_ = std::string("cannot mount a tmpfs (") + std::strerror(errno) +
                      "): the disk-full test needs root, as in CI";
            return;
        }
        mounted_ = true;
    }
    ~SmallTmpfs() {
        if (mounted_) ::umount2(dir_.path().toLocal8Bit().constData(), MNT_DETACH);
    }
    SmallTmpfs(const SmallTmpfs&) = delete;
    SmallTmpfs& operator=(const SmallTmpfs&) = delete;

    bool mounted() const { return mounted_; }
    const std::string& whyNot() const { return whyNot_; }
    QString filePath(const QString& name) const { return dir_.filePath(name); }
    std::string path(const std::string& name) const { return filePath(QString::fromStdString(name)).toStdString(); }

    // Writes a filler file until the file system is full.
    void fill() {
        const int fd = ::open(path("filler").c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
        if (fd < 0) return;
        const std::vector<char> block(4096, 'x');
        while (::write(fd, block.data(), block.size()) > 0) {
        }
        const char one = 'x';  // the last partial page
        while (::write(fd, &one, 1) > 0) {
        }
        ::close(fd);
    }

private:
    QTemporaryDir dir_;
    bool mounted_ = false;
    std::string whyNot_;
};
