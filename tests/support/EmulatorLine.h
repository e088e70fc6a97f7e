#pragma once

// The slave side of a device emulator's pseudo-terminal, opened raw by a
// test that reads and writes the bytes itself (no SerialPendulum or
// SerialKatana in between).
#include <fcntl.h>
#include <poll.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace emulator_line {
inline long nowMilliseconds() {
    timespec t{};
    ::clock_gettime(CLOCK_MONOTONIC, &t);
    return static_cast<long>(t.tv_sec) * 1000L + t.tv_nsec / 1000000L;
}
}  // namespace emulator_line

// The emulator's slave side opened like a serial port (the emulator has
// made the line raw already).
class RawLine {
public:
    explicit RawLine(const std::string& device) : fd_(::open(device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK)) {}
    ~RawLine() {
        if (fd_ >= 0) ::close(fd_);
    }
    RawLine(const RawLine&) = delete;
    RawLine& operator=(const RawLine&) = delete;

    bool isOpen() const { return fd_ >= 0; }
    bool hungUp() const { return hungUp_; }

    // Everything that arrives within `milliseconds` (less once the line
    // hangs up or `enough` bytes are there).
    std::vector<std::uint8_t> readFor(long milliseconds,
                                      std::size_t enough = std::numeric_limits<std::size_t>::max()) {
        std::vector<std::uint8_t> bytes;
        const long deadline = emulator_line::nowMilliseconds() + milliseconds;
        while (!hungUp_ && bytes.size() < enough) {
            const long left = deadline - emulator_line::nowMilliseconds();
            if (left <= 0) break;
            pollfd request{fd_, POLLIN, 0};
            if (::poll(&request, 1, static_cast<int>(std::min(left, 50L))) < 0 && errno != EINTR) break;
            std::uint8_t chunk[4096];
            const ssize_t got = ::read(fd_, chunk, sizeof chunk);
            if (got > 0)
                bytes.insert(bytes.end(), chunk, chunk + got);
            else if (got == 0 || (errno != EAGAIN && errno != EINTR))
                hungUp_ = true;  // EIO: the master side is gone
            else if (request.revents & POLLHUP)
                hungUp_ = true;
        }
        return bytes;
    }

    bool write(const std::uint8_t* data, std::size_t size) {
        return ::write(fd_, data, size) == static_cast<ssize_t>(size);
    }

private:
    int fd_;
    bool hungUp_ = false;
};

