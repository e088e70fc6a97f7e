#include "datasources/pendulum/SerialPendulum.h"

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
#include <cmath>
#include <cstring>
#include <thread>
#include <vector>

REGISTER_SERIALIZABLE(SerialPendulum, PendulumBaseModel)

namespace {
constexpr double maximumSpeedFilterSeconds = 10;
constexpr int maximumStallTimeoutMilliseconds = 3600000;

// The signed difference b - a of two angles, in (-180, 180].
double angleDifference(double a, double b) {
    double d = std::fmod(b - a, 360.0);
    if (d > 180) d -= 360;
    if (d <= -180) d += 360;
    return d;
}

// Frames further apart than this (wall clock) do not form a derivative: the
// line stalled, and the angle change spans an unknown time.
constexpr auto derivativeGapLimit = std::chrono::milliseconds(50);
// A sequence jump beyond this many frames is not trusted as a time base.
constexpr int sequenceGapLimit = 50;
}  // namespace

SerialPendulum::SerialPendulum(const QString& name, FWSerializable* parent) : PendulumBaseModel(name, parent) {}

SerialPendulum::~SerialPendulum() {
    try {
        close();
    } catch (...) {
        // A destructor must not throw; the port is gone either way.
    }
}

void SerialPendulum::serializeParameters(FWParameterSynchronizationInterface& archive) {
    PendulumBaseModel::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("SerialPendulum")) == ARCHIVE_OK) {
        QString path = devicePath_;
        int baud = baudRate_;
        PotentiometerAngleDecoder::Calibration c = calibration_;
        double speedFilter = speedFilterSeconds_;
        int stallTimeout = stallTimeoutMilliseconds_;
        archive.synchronize(QStringLiteral("devicePath"), path);
        archive.synchronize(QStringLiteral("baudRate"), baud, FWParameterOptions::range(1, 4000000));
        archive.synchronize(QStringLiteral("potentiometerAOffsetDegrees"), c.offsetADegrees,
                            FWParameterOptions::range(-360, 360));
        archive.synchronize(QStringLiteral("potentiometerBOffsetDegrees"), c.offsetBDegrees,
                            FWParameterOptions::range(-360, 360));
        archive.synchronize(QStringLiteral("electricalRangeDegrees"), c.electricalRangeDegrees,
                            FWParameterOptions::range(180, 360));
        archive.synchronize(QStringLiteral("fullScaleReading"), c.fullScaleReading,
                            FWParameterOptions::range(1, PendulumProtocol::maximumReading));
        archive.synchronize(QStringLiteral("switchMarginDegrees"), c.switchMarginDegrees,
                            FWParameterOptions::range(0, 180));
        archive.synchronize(QStringLiteral("hysteresisDegrees"), c.hysteresisDegrees,
                            FWParameterOptions::range(0, 180));
        archive.synchronize(QStringLiteral("speedFilterSeconds"), speedFilter,
                            FWParameterOptions::range(0, maximumSpeedFilterSeconds));
        archive.synchronize(QStringLiteral("stallTimeoutMilliseconds"), stallTimeout,
                            FWParameterOptions::range(1, maximumStallTimeoutMilliseconds));
        archive.closeSection();
        if (archive.isLoading()) {
            setDevicePath(path);
            setBaudRate(baud);
            setCalibration(c);
            setSpeedFilterSeconds(speedFilter);
            setStallTimeoutMilliseconds(stallTimeout);
        }
    }
}

void SerialPendulum::setDevicePath(const QString& path) {
    FWParameterCheck::notEmpty(*this, "devicePath", "the serial device path", path);
    if (path == devicePath_) return;
    devicePath_ = path;
    contentsChanged();
}

void SerialPendulum::setBaudRate(int baud) {
    if (!SerialLine::isSupportedBaudRate(baud))
        throw FWError("unsupported baud rate " + std::to_string(baud) + " (supported: " + SerialLine::supportedBaudRates() +
                          "; use 115200 or faster: the stream needs 70000 baud)",
                      errorLocation("baudRate"));
    if (baud == baudRate_) return;
    baudRate_ = baud;
    contentsChanged();
}

void SerialPendulum::setCalibration(const PotentiometerAngleDecoder::Calibration& c) {
    FWParameterCheck::inRange(*this, "potentiometerAOffsetDegrees", "the offset of potentiometer A",
                              c.offsetADegrees, -360, 360);
    FWParameterCheck::inRange(*this, "potentiometerBOffsetDegrees", "the offset of potentiometer B",
                              c.offsetBDegrees, -360, 360);
    FWParameterCheck::inRange(*this, "electricalRangeDegrees", "the electrical range", c.electricalRangeDegrees, 180,
                              360);
    FWParameterCheck::inRange(*this, "fullScaleReading", "the full-scale reading", c.fullScaleReading, 1,
                              PendulumProtocol::maximumReading);
    FWParameterCheck::inRange(*this, "switchMarginDegrees", "the switching margin", c.switchMarginDegrees, 0, 180);
    FWParameterCheck::inRange(*this, "hysteresisDegrees", "the hysteresis", c.hysteresisDegrees, 0, 180);
    if (const char* problem = PotentiometerAngleDecoder::problemWith(c); *problem)
        throw FWError(std::string("unusable potentiometer calibration: ") + problem, errorLocation("calibration"));
    const PotentiometerAngleDecoder::Calibration& o = calibration_;
    if (c.offsetADegrees == o.offsetADegrees && c.offsetBDegrees == o.offsetBDegrees &&
        c.electricalRangeDegrees == o.electricalRangeDegrees && c.fullScaleReading == o.fullScaleReading &&
        c.switchMarginDegrees == o.switchMarginDegrees && c.hysteresisDegrees == o.hysteresisDegrees)
        return;
    calibration_ = c;
    contentsChanged();
}

void SerialPendulum::setSpeedFilterSeconds(double seconds) {
    FWParameterCheck::inRange(*this, "speedFilterSeconds", "the speed filter's time constant", seconds, 0,
                              maximumSpeedFilterSeconds);
    if (seconds == speedFilterSeconds_) return;
    speedFilterSeconds_ = seconds;
    contentsChanged();
}

void SerialPendulum::setStallTimeoutMilliseconds(int milliseconds) {
    FWParameterCheck::inRange(*this, "stallTimeoutMilliseconds", "the stall timeout", milliseconds, 1,
                              maximumStallTimeoutMilliseconds);
    if (milliseconds == stallTimeoutMilliseconds_) return;
    stallTimeoutMilliseconds_ = milliseconds;
    contentsChanged();
}

std::string SerialPendulum::describe() const { return SerialLine::describe(devicePath_.toStdString()); }

bool SerialPendulum::isOpen() const { return port_ && port_->IsOpen(); }

void SerialPendulum::open() {
    if (isOpen()) throw FWError(describe() + " is already open", errorLocation("devicePath"));
    // The path is not empty, the calibration usable and the baud rate
    // supported: their setters see to that.
    port_ = SerialLine::open(devicePath_.toStdString(), baudRate_, "is the pendulum plugged in?",
                             errorLocation("devicePath"));

    decoder_.reset();
    angleDecoder_ = PotentiometerAngleDecoder(calibration_);
    hasObservation_ = false;
    haveLastFrame_ = false;
    speed_ = 0;
    framesLost_ = 0;
    discardedAtLastFrame_ = decoder_.bytesDiscarded();
    lastFrameTime_ = Clock::now();
    stepClockRunning_ = false;
    lastStepObserved_ = false;
    status_ = QStringLiteral("connected, waiting for data");
    commanded_ = 0;
    sendCommand();
}

void SerialPendulum::releasePort() { SerialLine::release(port_); }

void SerialPendulum::close() {
    if (port_) {
        try {
            if (port_->IsOpen()) {
                const auto stop = PendulumProtocol::encodeMotorCommand(0);
                port_->Write(LibSerial::DataBuffer(stop.begin(), stop.end()));
            }
        } catch (const std::exception&) {
            // The device may be gone already; closing is all that is left.
        }
        releasePort();
        status_ = QStringLiteral("closed");
    }
    hasObservation_ = false;
    stepClockRunning_ = false;
}

void SerialPendulum::disconnect(const std::string& why) {
    releasePort();
    hasObservation_ = false;
    status_ = QString::fromStdString("disconnected from " + describe() + ": " + why + "; the " +
                                     std::to_string(recordedSteps()) + " recorded data points are kept");
}

void SerialPendulum::sendCommand() {
    if (!isOpen()) return;
    const auto frame = PendulumProtocol::encodeMotorCommand(commanded_);
    try {
        port_->Write(LibSerial::DataBuffer(frame.begin(), frame.end()));
    } catch (const std::exception& e) {
        disconnect(std::string("sending a motor command failed: ") + e.what());
    }
}

void SerialPendulum::setMotorCommand(double command) {
    commanded_ = std::isfinite(command) ? std::clamp(command, -1.0, 1.0) : 0.0;
    sendCommand();
}

SerialPendulum::Observation SerialPendulum::currentObservation() const {
    Observation o;
    o.angleDegrees = angle_;
    o.speedDegreesPerSecond = speed_;
    o.motorCommand = commanded_;
    return o;
}

void SerialPendulum::handleReading(const PendulumProtocol::SensorReading& reading) {
    const Clock::time_point now = Clock::now();
    const double angle = angleDecoder_.decode(reading.potentiometerA, reading.potentiometerB);
    if (haveLastFrame_ && now - lastFrameTime_ <= derivativeGapLimit) {
        // The microcontroller's sequence is the time base (1 ms per frame);
        // the PC's clock only sees the bursts in which the driver delivers.
        int gap = static_cast<std::uint8_t>(reading.sequence - lastSequence_);
        if (gap == 0) gap = 1;
        if (gap <= sequenceGapLimit) {
            framesLost_ += static_cast<std::uint64_t>(gap - 1);
            const double dt = static_cast<double>(gap) / PendulumProtocol::framesPerSecond;
            const double derivative = angleDifference(lastAngle_, angle) / dt;
            // First-order low-pass of the derivative (§3.2.1), exact for a
            // step of dt: alpha = 1 - exp(-dt / tau).
            const double alpha = speedFilterSeconds_ > 0 ? 1 - std::exp(-dt / speedFilterSeconds_) : 1.0;
            speed_ += alpha * (derivative - speed_);
        }
    } else if (!haveLastFrame_) {
        speed_ = 0;
    }
    angle_ = angle;
    lastAngle_ = angle;
    lastSequence_ = reading.sequence;
    lastFrameTime_ = now;
    haveLastFrame_ = true;
    hasObservation_ = true;
    discardedAtLastFrame_ = decoder_.bytesDiscarded();
}

void SerialPendulum::readAvailable() {
    const int fd = port_->GetFileDescriptor();
    std::uint8_t buffer[4096];
    for (;;) {
        const ssize_t got = ::read(fd, buffer, sizeof buffer);
        if (got > 0) {
            decoder_.feed(buffer, static_cast<std::size_t>(got));
            PendulumProtocol::SensorReading reading;
            while (decoder_.nextSensorReading(reading)) handleReading(reading);
            if (static_cast<std::size_t>(got) < sizeof buffer) return;
            continue;
        }
        if (got < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return;
        if (got < 0 && errno == EINTR) continue;
        // End of file or an I/O error: the other end is gone (a USB adapter
        // unplugged, the emulator ended).
        disconnect(got == 0 ? std::string("the device closed the connection")
                            : std::string("read failed: ") + std::strerror(errno));
        return;
    }
}

void SerialPendulum::pump(Clock::time_point deadline, bool stopEarly) {
    while (isOpen()) {
        const Clock::time_point now = Clock::now();
        if (now >= deadline) return;
        const auto remaining = std::chrono::ceil<std::chrono::milliseconds>(deadline - now).count();
        pollfd request{port_->GetFileDescriptor(), POLLIN, 0};
        const int ready = ::poll(&request, 1, static_cast<int>(std::max<long long>(1, remaining)));
        if (ready < 0) {
            if (errno == EINTR) continue;
            disconnect(std::string("waiting for data failed: ") + std::strerror(errno));
            return;
        }
        if (ready == 0) continue;
        if (request.revents & POLLIN) readAvailable();
        if (!isOpen()) return;
        if (request.revents & (POLLHUP | POLLERR | POLLNVAL)) {
            disconnect("the device hung up (unplugged?)");
            return;
        }
        if (stopEarly && hasObservation_) return;
    }
    // Disconnected: keep the step's timing anyway, a controller loop must
    // not spin.
    std::this_thread::sleep_until(deadline);
}

void SerialPendulum::updateStallStatus() {
    if (!isOpen()) {
        if (status_.startsWith(QStringLiteral("ok")) || status_.startsWith(QStringLiteral("no data")) ||
            status_.startsWith(QStringLiteral("connected")))
            status_ = QStringLiteral("not connected");
        return;
    }
    const auto silent =
        std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - lastFrameTime_).count();
    if (silent > stallTimeoutMilliseconds_) {
        status_ = QStringLiteral("no data for %1 ms from %2").arg(silent).arg(devicePath_);
        // Bytes that arrive without forming a frame: not silence, garbage.
        const std::uint64_t garbage = decoder_.bytesDiscarded() - discardedAtLastFrame_;
        if (garbage > 0)
            status_ += QStringLiteral(": %1 bytes arrived but no valid frame (a garbled line or the wrong baud rate?)")
                           .arg(garbage);
    } else if (!hasObservation_) {
        status_ = QStringLiteral("connected, waiting for data");
    } else {
        status_ = QStringLiteral("ok");
    }
}

bool SerialPendulum::waitForObservation(int milliseconds) {
    if (!isOpen()) return false;
    pump(Clock::now() + std::chrono::milliseconds(milliseconds), true);
    updateStallStatus();
    return hasObservation_;
}

void SerialPendulum::step() {
    const auto fresh = [this] {
        return isOpen() && hasObservation_ &&
               Clock::now() - lastFrameTime_ <= std::chrono::milliseconds(stallTimeoutMilliseconds_);
    };
    if (fresh()) recordObservation(currentObservation());
    const auto stepLength = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(stepSeconds()));
    const Clock::time_point now = Clock::now();
    if (!stepClockRunning_)
        nextStepDue_ = now + stepLength;
    else if (now > nextStepDue_)
        nextStepDue_ = now;  // the caller is slower than the data step: take what has arrived
    if (isOpen())
        pump(nextStepDue_, false);
    else
        std::this_thread::sleep_until(nextStepDue_);
    nextStepDue_ += stepLength;
    stepClockRunning_ = true;
    updateStallStatus();
    lastStepObserved_ = fresh();
}
