// The serial path end to end: SerialPendulum against
// fgcontrol-pendulum-emulator on a pseudo-terminal, including the faults a
// real USB pendulum shows (garbage, stalls, unplugging).
#include "datasources/pendulum/SerialPendulum.h"
#include "framework/FWError.h"

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

// The emulator as a child process; terminated when the test ends.
class EmulatorProcess {
public:
    explicit EmulatorProcess(const QStringList& arguments) {
        process_.setProcessChannelMode(QProcess::SeparateChannels);
        process_.start(QStringLiteral(FGC_PENDULUM_EMULATOR), arguments);
        if (!process_.waitForStarted(3000)) return;
        // It prints the slave path as its first line.
        for (int attempt = 0; attempt < 30 && !process_.canReadLine(); ++attempt) process_.waitForReadyRead(100);
        if (process_.canReadLine()) device_ = QString::fromUtf8(process_.readLine()).trimmed();
    }
    ~EmulatorProcess() {
        if (process_.state() != QProcess::NotRunning) {
            process_.terminate();
            if (!process_.waitForFinished(3000)) process_.kill();
            process_.waitForFinished(1000);
        }
    }
    const QString& device() const { return device_; }
    QProcess& process() { return process_; }

private:
    QProcess process_;
    QString device_;
};

double circularDistance(double a, double b) {
    const double d = std::fmod(std::abs(a - b), 360.0);
    return std::min(d, 360 - d);
}

bool connect(SerialPendulum& pendulum, const QString& device) {
    pendulum.setDevicePath(device);
    pendulum.open();
    return pendulum.waitForObservation(2000);
}

TEST(SerialPendulumEndToEnd, ReadsStepsAndTheAngleFollowsTheMotor) {
    EmulatorProcess emulator({"--initial-angle", "10"});
    ASSERT_FALSE(emulator.device().isEmpty()) << "the emulator printed no device path";
    SerialPendulum pendulum;
    ASSERT_TRUE(connect(pendulum, emulator.device())) << pendulum.status().toStdString();
    EXPECT_EQ(pendulum.status(), "ok");

    pendulum.setRecording(true);
    for (int i = 0; i < 20; ++i) {
        pendulum.step();
        EXPECT_TRUE(pendulum.lastStepObserved()) << pendulum.status().toStdString();
    }
    EXPECT_EQ(pendulum.recordedSteps(), 20);
    // Released at 10 degrees, it swings about the bottom.
    for (int i = 0; i < 20; ++i)
        EXPECT_LT(circularDistance(pendulum.recorded(i, PendulumBaseModel::AngleColumn), 0), 12.0);

    // Half torque holds it near asin(0.075 / 0.098) = 50 degrees.
    pendulum.setMotorCommand(0.5);
    for (int i = 0; i < 30; ++i) pendulum.step();
    const PendulumBaseModel::Observation held = pendulum.currentObservation();
    EXPECT_GT(held.angleDegrees, 25.0);
    EXPECT_LT(held.angleDegrees, 75.0);
    EXPECT_EQ(held.motorCommand, 0.5);
    EXPECT_EQ(pendulum.recorded(pendulum.recordedSteps() - 1, PendulumBaseModel::MotorColumn), 0.5);

    // Reversing the torque sends it the other way, with negative speed on the way.
    pendulum.setMotorCommand(-0.5);
    bool turnedBack = false;
    for (int i = 0; i < 10; ++i) {
        pendulum.step();
        if (pendulum.currentObservation().speedDegreesPerSecond < -20) turnedBack = true;
    }
    EXPECT_TRUE(turnedBack);
    EXPECT_GT(pendulum.framesReceived(), 1000u);
    pendulum.close();
}

TEST(SerialPendulumEndToEnd, GarbageBytesAreSkipped) {
    EmulatorProcess emulator({"--garbage-every", "3", "--seed", "11"});
    ASSERT_FALSE(emulator.device().isEmpty());
    SerialPendulum pendulum;
    ASSERT_TRUE(connect(pendulum, emulator.device()));
    pendulum.setRecording(true);
    for (int i = 0; i < 20; ++i) {
        pendulum.step();
        ASSERT_TRUE(pendulum.lastStepObserved()) << pendulum.status().toStdString();
        EXPECT_LT(circularDistance(pendulum.currentObservation().angleDegrees, 0), 0.5);
        EXPECT_LT(std::abs(pendulum.currentObservation().speedDegreesPerSecond), 5.0);
    }
    EXPECT_EQ(pendulum.recordedSteps(), 20);
    EXPECT_GT(pendulum.bytesDiscarded(), 100u);
}

// The device stops sending (frozen with SIGSTOP by the test, not by a
// timer in the emulator: the test decides when, so a loaded machine cannot
// move the stall past the steps that look for it) and later resumes.
TEST(SerialPendulumEndToEnd, AStallIsReportedAndRecovers) {
    EmulatorProcess emulator({});
    ASSERT_FALSE(emulator.device().isEmpty());
    SerialPendulum pendulum;
    pendulum.setStallTimeoutMilliseconds(100);
    ASSERT_TRUE(connect(pendulum, emulator.device()));
    pendulum.setRecording(true);
    for (int i = 0; i < 5; ++i) pendulum.step();
    ASSERT_EQ(pendulum.status(), "ok");
    ::kill(static_cast<pid_t>(emulator.process().processId()), SIGSTOP);
    bool stallSeen = false;
    int recordedBeforeStall = 0;
    // 100 ms without a frame is 2 steps; 40 steps (2 s) is ample.
    for (int i = 0; i < 40 && !stallSeen; ++i) {
        pendulum.step();
        if (pendulum.status().startsWith("no data for")) {
            stallSeen = true;
            recordedBeforeStall = pendulum.recordedSteps();
        }
    }
    ASSERT_TRUE(stallSeen) << pendulum.status().toStdString();
    EXPECT_TRUE(pendulum.status().contains(" ms")) << pendulum.status().toStdString();
    EXPECT_FALSE(pendulum.lastStepObserved());
    EXPECT_TRUE(pendulum.isOpen());
    // Frozen steps record nothing stale.
    for (int i = 0; i < 5; ++i) pendulum.step();
    EXPECT_EQ(pendulum.recordedSteps(), recordedBeforeStall);
    ::kill(static_cast<pid_t>(emulator.process().processId()), SIGCONT);
    bool recovered = false;
    for (int i = 0; i < 40 && !recovered; ++i) {
        pendulum.step();
        recovered = pendulum.status() == "ok";
    }
    EXPECT_TRUE(recovered) << pendulum.status().toStdString();
    EXPECT_TRUE(pendulum.lastStepObserved());
}

TEST(SerialPendulumEndToEnd, TheDeviceDisappearingMidRunKeepsTheTrace) {
    EmulatorProcess emulator({"--exit-after-ms", "900"});
    ASSERT_FALSE(emulator.device().isEmpty());
    SerialPendulum pendulum;
    ASSERT_TRUE(connect(pendulum, emulator.device()));
    pendulum.setRecording(true);
    for (int i = 0; i < 60 && pendulum.isOperational(); ++i) pendulum.step();
    EXPECT_FALSE(pendulum.isOperational());
    EXPECT_TRUE(pendulum.status().startsWith("disconnected")) << pendulum.status().toStdString();
    const int kept = pendulum.recordedSteps();
    EXPECT_GT(kept, 5);
    EXPECT_TRUE(pendulum.status().contains(QString::number(kept))) << pendulum.status().toStdString();
    // Everything keeps working without the device, and nothing is lost;
    // exploring refuses to start.
    pendulum.setMotorCommand(0.3);
    pendulum.step();
    EXPECT_THROW(pendulum.explore(10), FWError);
    EXPECT_EQ(pendulum.recordedSteps(), kept);
    EXPECT_THROW(pendulum.open(), FWError);  // the pseudo-terminal is gone
    EXPECT_EQ(pendulum.recordedSteps(), kept);
}

TEST(SerialPendulumEndToEnd, ExplorationOverTheSerialLine) {
    EmulatorProcess emulator({});
    ASSERT_FALSE(emulator.device().isEmpty());
    SerialPendulum pendulum;
    ASSERT_TRUE(connect(pendulum, emulator.device()));
    pendulum.setExplorationChangeProbability(0.5);
    EXPECT_EQ(pendulum.explore(20), 20);
    EXPECT_EQ(pendulum.recordedSteps(), 20);
}

// The error of a run on a dead device, and the points it says it recorded.
struct DeadDevice {
    std::string message;
    int recorded = -1;  // "(N of M data points recorded)"
};

DeadDevice exploreUntilItFails(SerialPendulum& pendulum, int steps) {
    DeadDevice dead;
    try {
        pendulum.explore(steps);
        dead.message = "(no error)";
        return dead;
    } catch (const FWError& e) {
        dead.message = e.what();
    }
    const std::size_t at = dead.message.find(" data points recorded");
    const std::size_t open = dead.message.rfind('(', at);
    if (at != std::string::npos && open != std::string::npos)
        dead.recorded = std::atoi(dead.message.c_str() + open + 1);
    return dead;
}

// Steps with recording on, so that a trace exists before the fault.
void recordSteps(SerialPendulum& pendulum, int steps) {
    pendulum.setRecording(true);
    for (int i = 0; i < steps; ++i) pendulum.step();
    pendulum.setRecording(false);
}

bool contains(const std::string& text, const char* part) { return text.find(part) != std::string::npos; }

TEST(SerialPendulumEndToEnd, ExplorationStopsWithAnErrorWhenTheDataStalls) {
    EmulatorProcess emulator({});
    ASSERT_FALSE(emulator.device().isEmpty());
    SerialPendulum pendulum;
    pendulum.setStallTimeoutMilliseconds(100);
    ASSERT_TRUE(connect(pendulum, emulator.device())) << pendulum.status().toStdString();
    recordSteps(pendulum, 10);
    const int before = pendulum.recordedSteps();
    ASSERT_GE(before, 1);
    // The device stops sending now (SIGSTOP; the test decides when). 1000
    // steps would take 50 s: the stall ends the exploration long before.
    ::kill(static_cast<pid_t>(emulator.process().processId()), SIGSTOP);
    const DeadDevice dead = exploreUntilItFails(pendulum, 1000);
    ::kill(static_cast<pid_t>(emulator.process().processId()), SIGCONT);
    EXPECT_TRUE(contains(dead.message, "exploration stopped at step")) << dead.message;
    EXPECT_TRUE(contains(dead.message, "s into the phase: no data for")) << dead.message;
    EXPECT_TRUE(contains(dead.message, "SerialPendulum")) << dead.message;
    // What was recorded stays, the message counts it right, and the motor is off.
    ASSERT_GE(dead.recorded, 0) << dead.message;
    EXPECT_LT(dead.recorded, 1000);
    EXPECT_EQ(pendulum.recordedSteps(), before + dead.recorded);
    EXPECT_FALSE(pendulum.isRecording());
    EXPECT_EQ(pendulum.motorCommand(), 0.0);
    EXPECT_TRUE(pendulum.isOpen());
}

TEST(SerialPendulumEndToEnd, ExplorationStopsWithAnErrorWhenTheDeviceVanishes) {
    EmulatorProcess emulator({"--exit-after-ms", "2000"});
    ASSERT_FALSE(emulator.device().isEmpty());
    SerialPendulum pendulum;
    ASSERT_TRUE(connect(pendulum, emulator.device())) << pendulum.status().toStdString();
    recordSteps(pendulum, 10);
    const int before = pendulum.recordedSteps();
    const DeadDevice dead = exploreUntilItFails(pendulum, 1000);
    EXPECT_TRUE(contains(dead.message, "exploration")) << dead.message;
    EXPECT_TRUE(contains(dead.message, "disconnected")) << dead.message;
    ASSERT_GE(dead.recorded, 0) << dead.message;
    EXPECT_EQ(pendulum.recordedSteps(), before + dead.recorded);
    EXPECT_FALSE(pendulum.isOperational());
}

TEST(SerialPendulumEndToEnd, AGarbageOnlyStreamIsRefused) {
    // Bytes flow all the time, but never a frame (a wrong baud rate looks so).
    EmulatorProcess emulator({"--garbage-after-ms", "0", "--seed", "5"});
    ASSERT_FALSE(emulator.device().isEmpty());
    SerialPendulum pendulum;
    pendulum.setStallTimeoutMilliseconds(100);
    pendulum.setDevicePath(emulator.device());
    pendulum.open();
    EXPECT_FALSE(pendulum.waitForObservation(300));
    const DeadDevice dead = exploreUntilItFails(pendulum, 100);
    EXPECT_TRUE(contains(dead.message, "exploration stopped at step")) << dead.message;
    EXPECT_TRUE(contains(dead.message, "no data for")) << dead.message;
    EXPECT_TRUE(contains(dead.message, "no valid frame")) << dead.message;
    // Random bytes form a false frame about once in 10^7 bytes (a few
    // thousand a second arrive here): at most one stray point, never a trace.
    EXPECT_LE(pendulum.recordedSteps(), 1) << dead.message;
    EXPECT_EQ(pendulum.recordedSteps(), std::max(dead.recorded, 0)) << dead.message;
    EXPECT_GT(pendulum.bytesDiscarded(), 1000u);
}

TEST(SerialPendulumEndToEnd, ASecondOpenOfABusyDeviceIsRefused) {
    EmulatorProcess emulator({});
    ASSERT_FALSE(emulator.device().isEmpty());
    SerialPendulum first;
    first.setDevicePath(emulator.device());
    first.open();
    SerialPendulum second;
    second.setDevicePath(emulator.device());
    try {
        second.open();
        FAIL() << "the second open succeeded";
    } catch (const FWError& e) {
        EXPECT_NE(std::string(e.what()).find("busy"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(second.isOpen());
    EXPECT_TRUE(first.waitForObservation(2000));
    first.close();
    second.open();  // free again
    EXPECT_TRUE(second.isOpen());
}

TEST(SerialPendulum, AMissingDeviceIsAClearError) {
    SerialPendulum pendulum;
    pendulum.setDevicePath("/dev/fgcontrol-no-such-pendulum");
    try {
        pendulum.open();
        FAIL();
    } catch (const FWError& e) {
        EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("/dev/fgcontrol-no-such-pendulum"), std::string::npos) << e.what();
    }
    EXPECT_EQ(pendulum.status(), "not connected");
    pendulum.step();  // not connected: no observation, no crash
    EXPECT_FALSE(pendulum.lastStepObserved());
}

TEST(SerialPendulum, AFileThatIsNoSerialPortIsRefused) {
    QTemporaryDir dir;
    const QString path = dir.filePath("plain-file");
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.close();
    SerialPendulum pendulum;
    pendulum.setDevicePath(path);
    EXPECT_THROW(pendulum.open(), FWError);
    EXPECT_FALSE(pendulum.isOpen());
    pendulum.setDevicePath("/dev/null");
    try {
        pendulum.setBaudRate(12345);
        FAIL();
    } catch (const FWError& e) {
        EXPECT_NE(std::string(e.what()).find("baud"), std::string::npos) << e.what();
    }
}

TEST(SerialPendulum, PermissionDeniedIsAClearError) {
    QTemporaryDir dir;
    const QString path = dir.filePath("locked");
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.close();
    file.setPermissions(QFileDevice::Permissions());
    auto deniedMessage = [&]() -> std::string {
        SerialPendulum pendulum;
        pendulum.setDevicePath(path);
        try {
            pendulum.open();
        } catch (const FWError& e) {
            return e.what();
        }
        return "(opened)";
    };
    if (::geteuid() != 0) {
        const std::string m = deniedMessage();
        EXPECT_NE(m.find("permission denied"), std::string::npos) << m;
        return;
    }
    // Root may open anything (CI runs as root): try as the unprivileged user
    // `nobody` in a child process instead; it may enter the directory but
    // not open the file.
    ASSERT_TRUE(QFile::setPermissions(dir.path(), QFileDevice::ReadOwner | QFileDevice::WriteOwner |
                                                      QFileDevice::ExeOwner | QFileDevice::ExeGroup |
                                                      QFileDevice::ExeOther));
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        if (::setgid(65534) != 0 || ::setuid(65534) != 0) ::_exit(3);
        const std::string m = deniedMessage();
        if (m.find("permission denied") != std::string::npos) ::_exit(0);
        std::fprintf(stderr, "as nobody: %s\n", m.c_str());
        ::_exit(1);
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << "as user nobody, opening a file without permissions did not say "
                                         "'permission denied' (3: could not drop privileges)";
}

}  // namespace
