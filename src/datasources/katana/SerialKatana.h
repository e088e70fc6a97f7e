#pragma once

#include "datasources/katana/KatanaBaseModel.h"
#include "datasources/katana/KatanaProtocol.h"

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

namespace LibSerial {
class SerialPort;
}

// The real Katana 6M180 on its controller box's serial line (libserial 1.0,
// 57600 baud 8N1, KatanaProtocol; docs/serial-protocol.md, "Katana").
//
// connectDevice() opens the port and checks that a Katana answers (the
// version handshake), reads the pose and commands the arm to hold it (a
// reconnected arm must not resume an old target). step() is one control
// call: one N request reads all motor positions (about 40 ms on the real
// arm), paced to one call per stepSeconds(); the observation is recorded
// when recording is on. moveTo() ends in one C request per joint A1–A4 with
// the target encoders.
//
// A reply with a bad checksum, garbage, a short reply or no reply within
// replyTimeoutMilliseconds is retried once (as KNI does), after the line
// has gone quiet. When the retry fails too the step observes nothing
// (lastStepObserved() false) and status() says what went wrong in one line;
// the next good reply makes it "ok" again. A vanished device (end of file,
// an I/O error, a hang-up) closes the port: status() "disconnected from
// ...; the N recorded data points are kept", isOperational() false. Steps
// never throw; moveTo() throws FWError when the arm does not take a target
// (not connected, or a C request failed twice), naming the joint and the
// reason. The recorded trace is always kept.
class SerialKatana : public KatanaBaseModel {
public:
    // The arm has arrived when every joint is this close to its target: the
    // tolerance KNI uses for the Katana 300 (rad).
    static constexpr double arrivalToleranceRadians = 0.01;

    explicit SerialKatana(const QString& name = QString(), FWSerializable* parent = nullptr);
    ~SerialKatana() override;

    QString getType() const override { return QStringLiteral("SerialKatana"); }
    void serializeParameters(FWParameterSynchronizationInterface& archive) override;

    /// @name Parameters
    /// The setters throw FWError naming this object and the parameter; they
    /// take effect at the next connectDevice() (the timeout at once).
    /// @{
    // Not empty.
    const QString& devicePath() const { return devicePath_; }
    void setDevicePath(const QString& path);
    // How long one reply may take, in [1, 60000] ms.
    int replyTimeoutMilliseconds() const { return replyTimeoutMilliseconds_; }
    void setReplyTimeoutMilliseconds(int milliseconds);
    /// @}

    /// @name KatanaBaseModel
    /// @{
    katana::JointAngles jointAngles() const override { return observed_; }
    void step() override;
    // Whether the last read angles are farther than arrivalToleranceRadians
    // from the target (false while disconnected: nothing is known to move).
    bool isMoving() const override;
    double elapsedSeconds() const override;
    bool lastStepObserved() const override { return lastStepObserved_; }
    bool isOperational() const override { return isOpen(); }
    QString status() const override { return status_; }
    bool needsConnection() const override { return true; }
    // Throws FWError naming the device when it cannot be opened or no Katana
    // answers on it.
    void connectDevice() override;
    // Commands the arm to hold where it is (when it still answers) and
    // closes the port.
    void disconnectDevice() override;
    /// @}

    bool isOpen() const;
    // Requests repeated after a failed reply, and bytes thrown away (stale
    // or surplus replies, garbage), since the start.
    std::uint64_t retries() const { return retries_; }
    std::uint64_t bytesDiscarded() const { return bytesDiscarded_; }

protected:
    void sendTargetAngles(const katana::JointAngles& target) override;

private:
    using Clock = std::chrono::steady_clock;
    enum class Outcome { Answered, Failed, Disconnected };

    // One request and its reply, retried once; on success `payload` holds
    // the reply's payload, otherwise status_ says why.
    Outcome transact(const KatanaProtocol::Bytes& request, std::uint8_t command, KatanaProtocol::Bytes& payload);
    // One attempt; `problem` describes a failed one.
    Outcome attempt(const KatanaProtocol::Bytes& request, std::uint8_t command, KatanaProtocol::Reply& reply,
                    std::string& problem);
    bool writeRequest(const KatanaProtocol::Bytes& request, Clock::time_point deadline);
    // Reads and drops what is in the line; waits until it has been quiet for
    // `quiet` first (after a failed reply, whose rest may still come).
    void discardPendingInput(std::chrono::milliseconds quiet);
    Outcome readPositions();
    void disconnect(const std::string& why);
    std::string describe() const;

    QString devicePath_ = QStringLiteral("/dev/ttyUSB0");
    int replyTimeoutMilliseconds_ = 200;
    std::unique_ptr<LibSerial::SerialPort> port_;
    katana::JointAngles observed_ = katana::homePose();
    bool hasObservation_ = false;
    bool lastStepObserved_ = false;
    QString status_ = QStringLiteral("not connected");
    std::uint64_t retries_ = 0;
    std::uint64_t bytesDiscarded_ = 0;
    Clock::time_point nextStepDue_{};
    bool stepClockRunning_ = false;
    double secondsBeforeThisConnection_ = 0;
    Clock::time_point connectedAt_{};
};
