#include "datasources/serial/SerialLine.h"

#include <libserial/SerialPort.h>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <utility>
#include <vector>

namespace SerialLine {

namespace {
// The rates libserial supports that a device of ours can use.
const std::vector<std::pair<int, LibSerial::BaudRate>>& baudRates() {
    using LibSerial::BaudRate;
    static const std::vector<std::pair<int, BaudRate>> rates = {
        {9600, BaudRate::BAUD_9600},       {19200, BaudRate::BAUD_19200},   {38400, BaudRate::BAUD_38400},
        {57600, BaudRate::BAUD_57600},     {115200, BaudRate::BAUD_115200}, {230400, BaudRate::BAUD_230400},
        {460800, BaudRate::BAUD_460800},   {500000, BaudRate::BAUD_500000}, {576000, BaudRate::BAUD_576000},
        {921600, BaudRate::BAUD_921600},   {1000000, BaudRate::BAUD_1000000},
    };
    return rates;
}

bool toLibSerialBaudRate(int baud, LibSerial::BaudRate& out) {
    for (const auto& rate : baudRates())
        if (rate.first == baud) {
            out = rate.second;
            return true;
        }
    return false;
}

bool contains(const std::string& text, const char* part) { return text.find(part) != std::string::npos; }
}  // namespace

bool isSupportedBaudRate(int baud) {
    LibSerial::BaudRate unused{};
    return toLibSerialBaudRate(baud, unused);
}

std::string supportedBaudRates() {
    std::string list;
    for (const auto& rate : baudRates()) list += (list.empty() ? "" : ", ") + std::to_string(rate.first);
    return list;
}

std::string describe(const std::string& path) { return "serial device '" + path + "'"; }

std::unique_ptr<LibSerial::SerialPort> open(const std::string& path, int baud, const std::string& pluggedInHint,
                                            const FWError::Location& where) {
    LibSerial::BaudRate rate{};
    if (!toLibSerialBaudRate(baud, rate))
        throw FWError("unsupported baud rate " + std::to_string(baud) + " for " + describe(path) +
                          " (supported: " + supportedBaudRates() + ")",
                      where);
    // Check the two common mistakes first: they deserve a precise message
    // rather than libserial's generic "open failed".
    struct stat info{};
    if (::stat(path.c_str(), &info) != 0) {
        const int error = errno;
        if (error == ENOENT)
            throw FWError(describe(path) + " does not exist (" + pluggedInHint + ")", where);
        throw FWError("cannot access " + describe(path) + ": " + std::strerror(error), where);
    }
    if (::access(path.c_str(), R_OK | W_OK) != 0 && errno == EACCES)
        throw FWError("permission denied for " + describe(path) +
                          ": add your user to the group that owns it (often 'dialout') and log in again",
                      where);

    // The port is held from the start: when Open() fails half way (a file
    // that is no terminal fails TIOCEXCL after it was opened), release()
    // still closes it properly.
    auto port = std::make_unique<LibSerial::SerialPort>();
    try {
        port->Open(path);
    } catch (const LibSerial::OpenFailed& e) {
        release(port);
        const std::string why = e.what();
        if (contains(why, "busy")) throw FWError(describe(path) + " is busy: another program has it open", where);
        if (contains(why, "ermission")) throw FWError("permission denied for " + describe(path) + ": " + why, where);
        throw FWError("cannot open " + describe(path) + ": " + why, where);
    } catch (const std::exception& e) {
        release(port);
        throw FWError(describe(path) + " is not a usable serial port: " + e.what(), where);
    }
    // TIOCEXCL (set by libserial) does not stop root or a program that
    // opened the device earlier; an advisory lock catches every cooperating
    // reader, including a second FGControl.
    const int fd = port->GetFileDescriptor();
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
        const int error = errno;
        release(port);
        if (error == EWOULDBLOCK) throw FWError(describe(path) + " is busy: another program has it open", where);
        throw FWError("cannot lock " + describe(path) + ": " + std::strerror(error), where);
    }
    const int flags = ::fcntl(fd, F_GETFL);
    if (flags < 0 || ::fcntl(fd, F_SETFL, flags | O_NONBLOCK) != 0) {
        const int error = errno;
        release(port);
        throw FWError("cannot make reads from " + describe(path) + " non-blocking: " + std::strerror(error), where);
    }
    try {
        port->SetBaudRate(rate);
        port->SetCharacterSize(LibSerial::CharacterSize::CHAR_SIZE_8);
        port->SetFlowControl(LibSerial::FlowControl::FLOW_CONTROL_NONE);
        port->SetParity(LibSerial::Parity::PARITY_NONE);
        port->SetStopBits(LibSerial::StopBits::STOP_BITS_1);
        // Bytes from before we listened are from an unknown time.
        port->FlushIOBuffers();
    } catch (const std::exception& e) {
        release(port);
        throw FWError(describe(path) + " is not a usable serial port: " + e.what(), where);
    }
    return port;
}

void release(std::unique_ptr<LibSerial::SerialPort>& port) {
    if (!port) return;
    if (port->IsOpen()) {
        try {
            port->Close();
        } catch (const std::exception&) {
            // The device is gone: libserial's Close() fails restoring the old
            // terminal settings (EIO) and keeps the descriptor, and
            // SerialPort's destructor would try again and throw out of a
            // destructor. Put a live terminal under the descriptor number so
            // that the close goes through.
            const int spareMaster = ::posix_openpt(O_RDWR | O_NOCTTY);
            bool substituted = false;
            if (spareMaster >= 0 && ::grantpt(spareMaster) == 0 && ::unlockpt(spareMaster) == 0) {
                if (const char* spareName = ::ptsname(spareMaster)) {
                    const int spare = ::open(spareName, O_RDWR | O_NOCTTY);
                    if (spare >= 0) {
                        substituted = ::dup2(spare, port->GetFileDescriptor()) >= 0;
                        ::close(spare);
                    }
                }
            }
            bool closed = false;
            if (substituted) {
                try {
                    port->Close();
                    closed = true;
                } catch (const std::exception&) {
                    closed = false;
                }
            }
            if (spareMaster >= 0) ::close(spareMaster);
            if (!closed) {
                // Last resort (no pseudo-terminal available): abandon the
                // object rather than terminate the program.
                ::close(port->GetFileDescriptor());
                (void)port.release();
                return;
            }
        }
    }
    port.reset();
}

}  // namespace SerialLine
