#include "datasources/katana/SerialKatana.h"

#include "datasources/katana/KatanaWireAssumptions.h"
#include "datasources/serial/SerialLine.h"
#include "framework/FWError.h"
#include "framework/FWParameterCheck.h"
#include "framework/FWParameterSynchronizationInterface.h"
#include "framework/FWSerializableFactory.h"

#include <libserial/SerialPort.h>

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <thread>

REGISTER_SERIALIZABLE(SerialKatana, KatanaBaseModel)

namespace {
constexpr int maximumReplyTimeoutMilliseconds = 60000;
// After a failed reply the line must be quiet this long before the retry,
// so that the rest of a broken reply does not pass for the next one.
constexpr auto settleTime = std::chrono::milliseconds(10);

int remainingMilliseconds(std::chrono::steady_clock::time_point deadline) {
    const auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    return static_cast<int>(std::max<long long>(0, left.count()));
}
}  // namespace

SerialKatana::SerialKatana(const QString& name, FWSerializable* parent) : KatanaBaseModel(name, parent) {}

SerialKatana::~SerialKatana() {
    try {
        SerialLine::release(port_);
    } catch (...) {
        // A destructor must not throw; the port is gone either way.
    }
}

void SerialKatana::serializeParameters(FWParameterSynchronizationInterface& archive) {
    KatanaBaseModel::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("SerialKatana")) == ARCHIVE_OK) {
        QString path = devicePath_;
        int timeout = replyTimeoutMilliseconds_;
        archive.synchronize(QStringLiteral("devicePath"), path);
        archive.synchronize(QStringLiteral("replyTimeoutMilliseconds"), timeout,
                            FWParameterOptions::range(1, maximumReplyTimeoutMilliseconds));
        archive.closeSection();
        if (archive.isLoading()) {
            setDevicePath(path);
            setReplyTimeoutMilliseconds(timeout);
        }
    }
}

void SerialKatana::setDevicePath(const QString& path) {
    FWParameterCheck::notEmpty(*this, "devicePath", "the serial device path", path);
    FWParameterCheck::assign(*this, devicePath_, path);
}

void SerialKatana::setReplyTimeoutMilliseconds(int milliseconds) {
    FWParameterCheck::inRange(*this, "replyTimeoutMilliseconds", "the reply timeout", milliseconds, 1,
                              maximumReplyTimeoutMilliseconds);
    FWParameterCheck::assign(*this, replyTimeoutMilliseconds_, milliseconds);
}

std::string SerialKatana::describe() const { return SerialLine::describe(devicePath_.toStdString()); }

bool SerialKatana::isOpen() const { return port_ && port_->IsOpen(); }

double SerialKatana::elapsedSeconds() const {
    if (!isOpen()) return secondsBeforeThisConnection_;
    return secondsBeforeThisConnection_ + std::chrono::duration<double>(Clock::now() - connectedAt_).count();
}

void SerialKatana::connectDevice() {
    if (isOpen()) return;
    port_ = SerialLine::open(devicePath_.toStdString(), KatanaProtocol::baudRate,
                             "is the Katana's controller box switched on and connected?", errorLocation("devicePath"));
    connectedAt_ = Clock::now();
    stepClockRunning_ = false;
    hasObservation_ = false;
    lastStepObserved_ = false;
    status_ = QStringLiteral("connected, checking that a Katana answers");
    const auto refuse = [this](const std::string& what) {
        const std::string why = status_.toStdString();
        SerialLine::release(port_);
        status_ = QStringLiteral("not connected");
        // `why` names the device and the request that failed.
        throw FWError(what + ": " + why, errorLocation("devicePath"));
    };
    KatanaProtocol::Bytes payload;
    if (transact(KatanaProtocol::handshakeRequest(), KatanaWireAssumptions::handshakeCommand, payload) !=
        Outcome::Answered)
        refuse("no Katana answers");
    if (readPositions() != Outcome::Answered) refuse("the Katana does not report its pose");
    try {
        stop();
    } catch (const FWError&) {
        refuse("the Katana does not take a target");
    }
    status_ = QStringLiteral("ok");
}

void SerialKatana::disconnectDevice() {
    if (!port_) return;
    if (isOpen() && readPositions() == Outcome::Answered) {
        try {
            stop();
        } catch (const FWError&) {
            // Closing is all that is left to do.
        }
    }
    secondsBeforeThisConnection_ = elapsedSeconds();
    SerialLine::release(port_);
    hasObservation_ = false;
    stepClockRunning_ = false;
    status_ = QStringLiteral("closed");
}

void SerialKatana::disconnect(const std::string& why) {
    secondsBeforeThisConnection_ = elapsedSeconds();
    SerialLine::release(port_);
    hasObservation_ = false;
    status_ = QString::fromStdString("disconnected from " + describe() + ": " + why + "; the " +
                                     std::to_string(recordedSteps()) + " recorded data points are kept");
}

void SerialKatana::discardPendingInput(std::chrono::milliseconds quiet) {
    const int fd = port_->GetFileDescriptor();
    std::uint8_t buffer[512];
    // Never wait longer than one reply may take, whatever keeps arriving.
    const Clock::time_point limit = Clock::now() + std::chrono::milliseconds(replyTimeoutMilliseconds_);
    for (;;) {
        const ssize_t got = ::read(fd, buffer, sizeof buffer);
        if (got > 0) {
            bytesDiscarded_ += static_cast<std::uint64_t>(got);
            continue;
        }
        if (got < 0 && errno == EINTR) continue;
        // Nothing more now (or a dead line, which the request then finds).
        if (quiet.count() == 0 || Clock::now() >= limit) return;
        pollfd request{fd, POLLIN, 0};
        const int wait = static_cast<int>(std::min<long long>(quiet.count(), remainingMilliseconds(limit)));
        if (::poll(&request, 1, wait) <= 0 || !(request.revents & POLLIN)) return;
    }
}

bool SerialKatana::writeRequest(const KatanaProtocol::Bytes& request, Clock::time_point deadline) {
    const int fd = port_->GetFileDescriptor();
    std::size_t sent = 0;
    while (sent < request.size()) {
        const ssize_t wrote = ::write(fd, request.data() + sent, request.size() - sent);
        if (wrote > 0) {
            sent += static_cast<std::size_t>(wrote);
            continue;
        }
        if (wrote < 0 && errno == EINTR) continue;
        if (wrote < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
            // The line's buffer is full: the device does not read.
            pollfd ready{fd, POLLOUT, 0};
            const int left = remainingMilliseconds(deadline);
            if (left > 0 && ::poll(&ready, 1, left) > 0 && (ready.revents & POLLOUT)) continue;
            if (ready.revents & (POLLHUP | POLLERR)) {
                disconnect("the device hung up (unplugged?)");
                return false;
            }
            return false;  // timed out: the caller reports it
        }
        disconnect(std::string("writing a request failed: ") + (wrote < 0 ? std::strerror(errno) : "nothing written"));
        return false;
    }
    return true;
}

SerialKatana::Outcome SerialKatana::attempt(const KatanaProtocol::Bytes& request, std::uint8_t command,
                                            KatanaProtocol::Reply& reply, std::string& problem) {
    using KatanaProtocol::ReplyStatus;
    const Clock::time_point deadline = Clock::now() + std::chrono::milliseconds(replyTimeoutMilliseconds_);
    if (!writeRequest(request, deadline)) {
        if (!isOpen()) return Outcome::Disconnected;
        problem = "the request could not be sent within " + std::to_string(replyTimeoutMilliseconds_) + " ms";
        return Outcome::Failed;
    }
    const int fd = port_->GetFileDescriptor();
    KatanaProtocol::Bytes received;
    reply = KatanaProtocol::checkReply(command, received);
    while (reply.status == ReplyStatus::Incomplete) {
        const int left = remainingMilliseconds(deadline);
        if (left == 0) break;
        pollfd ready{fd, POLLIN, 0};
        const int events = ::poll(&ready, 1, left);
        if (events < 0 && errno == EINTR) continue;
        if (events < 0) {
            disconnect(std::string("waiting for a reply failed: ") + std::strerror(errno));
            return Outcome::Disconnected;
        }
        if (events == 0) continue;
        if (ready.revents & POLLIN) {
            std::uint8_t buffer[64];
            const ssize_t got = ::read(fd, buffer, sizeof buffer);
            if (got > 0) {
                received.insert(received.end(), buffer, buffer + got);
                reply = KatanaProtocol::checkReply(command, received);
                continue;
            }
            if (got < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) continue;
            // End of file or an I/O error: the other end is gone (the USB
            // adapter unplugged, the emulator ended).
            disconnect(got == 0 ? std::string("the device closed the connection")
                                : std::string("reading a reply failed: ") + std::strerror(errno));
            return Outcome::Disconnected;
        }
        if (ready.revents & (POLLHUP | POLLERR | POLLNVAL)) {
            disconnect("the device hung up (unplugged?)");
            return Outcome::Disconnected;
        }
    }
    if (reply.status == ReplyStatus::Complete) {
        // Bytes beyond the reply: a reply of the wrong length.
        bytesDiscarded_ += received.size() - reply.expectedSize;
        return Outcome::Answered;
    }
    const std::string within = " within " + std::to_string(replyTimeoutMilliseconds_) + " ms";
    if (reply.status != ReplyStatus::Incomplete)
        problem = KatanaProtocol::describeProblem(command, reply);
    else if (received.empty())
        problem = "no reply" + within;
    else
        problem = "a short reply (" + std::to_string(received.size()) + " of " + std::to_string(reply.expectedSize) +
                  " bytes" + within + ")";
    bytesDiscarded_ += received.size();
    return Outcome::Failed;
}

SerialKatana::Outcome SerialKatana::transact(const KatanaProtocol::Bytes& request, std::uint8_t command,
                                             KatanaProtocol::Bytes& payload) {
    if (!isOpen()) return Outcome::Disconnected;
    // Whatever is in the line now answers an earlier request (one that
    // timed out, a surplus byte): it must not pass for this reply.
    discardPendingInput(std::chrono::milliseconds(0));
    std::string problem;
    KatanaProtocol::Reply reply;
    for (int attemptNumber = 1; attemptNumber <= 2; ++attemptNumber) {
        const Outcome outcome = attempt(request, command, reply, problem);
        if (outcome == Outcome::Answered) {
            payload = std::move(reply.payload);
            return outcome;
        }
        if (outcome == Outcome::Disconnected) return outcome;
        // The arm refused: asking again gets the same answer.
        if (reply.status == KatanaProtocol::ReplyStatus::ErrorReply) {
            status_ = QString::fromStdString(KatanaProtocol::commandName(command) + " to " + describe() +
                                             " was refused: " + problem);
            return Outcome::Failed;
        }
        if (attemptNumber == 1) {
            ++retries_;
            discardPendingInput(settleTime);
            if (!isOpen()) return Outcome::Disconnected;
        }
    }
    status_ = QString::fromStdString(KatanaProtocol::commandName(command) + " to " + describe() +
                                     " failed twice: " + problem);
    return Outcome::Failed;
}

SerialKatana::Outcome SerialKatana::readPositions() {
    KatanaProtocol::Bytes payload;
    const Outcome outcome = transact(KatanaProtocol::readPositionsRequest(), KatanaProtocol::readPositionsCommand, payload);
    if (outcome != Outcome::Answered) return outcome;
    const auto encoders = KatanaProtocol::decodePositions(payload);
    for (int j = 0; j < katana::jointCount; ++j)
        observed_[j] = katana::angleOfEncoder(j, encoders[KatanaWireAssumptions::slaveIdOfJoint(j) - 1]);
    hasObservation_ = true;
    return outcome;
}

void SerialKatana::step() {
    const auto stepLength = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(stepSeconds()));
    const Clock::time_point now = Clock::now();
    // One call per step: wait for this step's turn; a caller slower than
    // the step simply calls at once.
    if (!stepClockRunning_ || now > nextStepDue_) nextStepDue_ = now;
    std::this_thread::sleep_until(nextStepDue_);
    nextStepDue_ += stepLength;
    stepClockRunning_ = true;
    lastStepObserved_ = false;
    if (!isOpen()) {
        if (status_ == QStringLiteral("ok")) status_ = QStringLiteral("not connected");
        return;
    }
    if (readPositions() != Outcome::Answered) return;
    status_ = QStringLiteral("ok");
    lastStepObserved_ = true;
    recordObservation();
}

bool SerialKatana::isMoving() const {
    return isOpen() && hasObservation_ && katana::largestChange(observed_, targetAngles()) > arrivalToleranceRadians;
}

void SerialKatana::sendTargetAngles(const katana::JointAngles& target) {
    if (!isOpen())
        throw FWError("cannot move the arm: " + describe() + " is not connected (" + status_.toStdString() + ")",
                      errorLocation("devicePath"));
    for (int j = 0; j < katana::jointCount; ++j) {
        KatanaProtocol::Bytes payload;
        const auto request =
            KatanaProtocol::moveMotorRequest(KatanaWireAssumptions::slaveIdOfJoint(j), katana::encoderOf(j, target[j]));
        if (transact(request, KatanaProtocol::moveMotorCommand, payload) != Outcome::Answered)
            throw FWError("the target of " + std::string(katana::joints()[j].name) + " was not taken: " +
                              status_.toStdString(),
                          errorLocation("devicePath"));
    }
}
