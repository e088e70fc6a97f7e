#pragma once

#include "datasources/pendulum/PendulumBaseModel.h"
#include "datasources/pendulum/PendulumFrameDecoder.h"
#include "datasources/pendulum/PotentiometerAngleDecoder.h"

#include <chrono>
#include <cstdint>
#include <memory>

namespace LibSerial {
class SerialPort;
}

// The real pendulum (§3.2.1) on a serial port (libserial 1.0): its
// microcontroller streams sensor frames with two potentiometer readings at
// 1000 Hz and takes motor command frames (docs/serial-protocol.md).
//
// Every received frame is decoded into an angle (PotentiometerAngleDecoder)
// and a speed, the first derivative of the angle low-passed with time
// constant speedFilterSeconds. step() paces the model at the data step
// (20 Hz by default): it records the current observation, then reads
// everything that arrives until the next step is due and takes the newest
// angle and speed as the next observation.
//
// Nothing on the serial path throws once open() succeeded: a stall (no
// valid frame for stallTimeoutMilliseconds) shows as status() "no data for
// N ms" (which says so when bytes did arrive but none formed a frame: a
// garbled line, a wrong baud rate), a disappearing device as "disconnected:
// ..." (the port is closed). Steps during either record nothing and report
// lastStepObserved() false, so stale values never enter the trace, and the
// recorded trace is always kept. Runs (exploration, evaluation) decide from
// that when the device is dead and stop with an error: PendulumDeviceWatch.
class SerialPendulum : public PendulumBaseModel {
public:
    explicit SerialPendulum(const QString& name = QString(), FWSerializable* parent = nullptr);
    ~SerialPendulum() override;

    QString getType() const override { return QStringLiteral("SerialPendulum"); }
    void serializeParameters(FWParameterSynchronizationInterface& archive) override;

    /// @name Parameters
    /// The setters throw FWError naming this object and the parameter for a
    /// value the pendulum cannot work with; it then stays as it was. They take
    /// effect at the next open().
    /// @{
    // Not empty.
    const QString& devicePath() const { return devicePath_; }
    void setDevicePath(const QString& path);
    // One of the rates the serial port supports (9600 ... 1000000); 1000
    // frames/s x 7 bytes needs >= 70000 baud.
    int baudRate() const { return baudRate_; }
    void setBaudRate(int baud);
    // Each field within its range (see serializeParameters) and usable
    // together (PotentiometerAngleDecoder::problemWith).
    const PotentiometerAngleDecoder::Calibration& calibration() const { return calibration_; }
    void setCalibration(const PotentiometerAngleDecoder::Calibration& calibration);
    // The time constant of the speed low-pass, in [0, 10] s (0 = none).
    double speedFilterSeconds() const { return speedFilterSeconds_; }
    void setSpeedFilterSeconds(double seconds);
    // In [1, 3600000].
    int stallTimeoutMilliseconds() const { return stallTimeoutMilliseconds_; }
    void setStallTimeoutMilliseconds(int milliseconds);
    /// @}

    /// @name Connection
    /// @{
    // Opens and locks devicePath() (exclusive: TIOCEXCL and flock, so a
    // second program cannot read half the frames), configures 8N1 raw at
    // baudRate(), sets the motor command to 0 and sends it (a reconnected
    // pendulum must not resume an old torque). Throws FWError for a missing
    // device, a busy one, denied permission or a file that is not a serial
    // port.
    void open();
    // Sends motor command 0 (when still possible) and closes the port.
    void close();
    bool isOpen() const;
    // Reads what arrives for up to `milliseconds`, returning as soon as an
    // observation is available. For start-up: the first frames take a
    // moment after open().
    bool waitForObservation(int milliseconds);
    /// @}

    /// @name PendulumBaseModel
    /// @{
    // Clamps to [-1, 1] and sends the command at once; while disconnected
    // it is only remembered.
    void setMotorCommand(double command) override;
    double motorCommand() const override { return commanded_; }
    void step() override;
    Observation currentObservation() const override;
    bool lastStepObserved() const override { return lastStepObserved_; }
    bool isOperational() const override { return isOpen(); }
    bool needsConnection() const override { return true; }
    void connectDevice() override {
        if (!isOpen()) open();
    }
    void disconnectDevice() override { close(); }
    QString status() const override { return status_; }
    /// @}

    bool hasObservation() const { return hasObservation_; }
    std::uint64_t framesReceived() const { return decoder_.framesDecoded(); }
    std::uint64_t bytesDiscarded() const { return decoder_.bytesDiscarded(); }
    // Frames the microcontroller sent that never arrived (sequence gaps).
    std::uint64_t framesLost() const { return framesLost_; }

private:
    using Clock = std::chrono::steady_clock;

    // Reads and decodes until `deadline`; returns early once `stopEarly`
    // and an observation exists.
    void pump(Clock::time_point deadline, bool stopEarly);
    void readAvailable();
    void handleReading(const PendulumProtocol::SensorReading& reading);
    void sendCommand();
    void disconnect(const std::string& why);
    // Closes and destroys the port, also when the device is already gone.
    void releasePort();
    void updateStallStatus();
    std::string describe() const;

    QString devicePath_ = QStringLiteral("/dev/ttyACM0");
    int baudRate_ = 115200;
    PotentiometerAngleDecoder::Calibration calibration_;
    double speedFilterSeconds_ = 0.02;
    int stallTimeoutMilliseconds_ = 200;
    std::unique_ptr<LibSerial::SerialPort> port_;
    PendulumFrameDecoder decoder_{PendulumProtocol::FrameKind::Sensor};
    PotentiometerAngleDecoder angleDecoder_;
    double commanded_ = 0;
    double angle_ = 0;
    double speed_ = 0;
    bool hasObservation_ = false;
    bool haveLastFrame_ = false;
    std::uint8_t lastSequence_ = 0;
    double lastAngle_ = 0;
    std::uint64_t framesLost_ = 0;
    std::uint64_t discardedAtLastFrame_ = 0;  // decoder_.bytesDiscarded() then
    Clock::time_point lastFrameTime_{};
    Clock::time_point nextStepDue_{};
    bool stepClockRunning_ = false;
    bool lastStepObserved_ = false;
    QString status_ = QStringLiteral("not connected");
};
