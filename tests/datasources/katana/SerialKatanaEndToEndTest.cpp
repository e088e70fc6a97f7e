// The Katana's serial path end to end: SerialKatana against
// fgcontrol-katana-emulator on a pseudo-terminal, including the faults a
// real serial line shows (garbage, bad checksums, short replies, error
// replies, stalls, the device disappearing). The emulator answers fast
// (--reply-delay-ms) so that every test stays short; the step pacing is
// SerialKatana's own.
#include "datasources/katana/KatanaKinematics.h"
#include "datasources/katana/SerialKatana.h"
#include "framework/FWError.h"
#include "framework/FWRoot.h"
#include "support/EmulatorProcess.h"
#include "support/SetupTestSupport.h"

#include <gtest/gtest.h>

#include <ostream>
#include <string>
#include <vector>

namespace {

const std::string emulatorProgram = FGC_KATANA_EMULATOR;

// The emulator's counted faults count the requests to N and C (not the
// handshake): a connect makes five (one N and the four C of the hold
// command), so step k's N is counted request 5 + k (as long as no retry
// came before).
constexpr int countedConnectRequests = 5;

std::vector<std::string> emulatorArguments(std::vector<std::string> faults = {}) {
    std::vector<std::string> arguments{"--reply-delay-ms", "2"};
    arguments.insert(arguments.end(), faults.begin(), faults.end());
    return arguments;
}

// --faults-from-request for faults from the step-th step on (1-based).
std::string faultsFromStep(int step) { return std::to_string(countedConnectRequests + step); }

void connect(SerialKatana& arm, const EmulatorProcess& emulator) {
    arm.setDevicePath(QString::fromStdString(emulator.device()));
    arm.setReplyTimeoutMilliseconds(100);
    arm.connectDevice();
}

katana::JointAngles quantised(const katana::JointAngles& angles) {
    katana::JointAngles q{};
    for (int j = 0; j < katana::jointCount; ++j) q[j] = katana::quantised(j, angles[j]);
    return q;
}

// A reachable pose away from home, checked by the collision filter.
katana::JointAngles awayFromHome(const SerialKatana& arm) {
    katana::JointAngles target = katana::homePose();
    target[0] += 0.4;
    target[1] -= 0.3;
    target[2] += 0.2;
    target[3] -= 0.25;
    EXPECT_TRUE(arm.isSafe(target));
    return target;
}

TEST(SerialKatanaEndToEnd, ConnectsAndReadsTheHomePose) {
    EmulatorProcess emulator(emulatorProgram, emulatorArguments());
    ASSERT_FALSE(emulator.device().empty()) << "the emulator printed no device path";
    SerialKatana arm;
    EXPECT_FALSE(arm.isOperational());
    EXPECT_EQ(arm.status(), "not connected");
    connect(arm, emulator);
    EXPECT_TRUE(arm.isOperational());
    EXPECT_EQ(arm.status(), "ok");
    arm.step();
    ASSERT_TRUE(arm.lastStepObserved()) << arm.status().toStdString();
    // The emulated arm rests at home: the same encoder counts, exactly.
    const katana::JointAngles home = quantised(katana::homePose());
    for (int j = 0; j < katana::jointCount; ++j) EXPECT_DOUBLE_EQ(arm.jointAngles()[j], home[j]) << j;
    EXPECT_FALSE(arm.isMoving());
    EXPECT_EQ(arm.retries(), 0u);
    arm.disconnectDevice();
    EXPECT_FALSE(arm.isOperational());
    EXPECT_EQ(arm.status(), "closed");
}

TEST(SerialKatanaEndToEnd, MovesToATargetArrivesAndRecordsTheWay) {
    EmulatorProcess emulator(emulatorProgram, emulatorArguments());
    ASSERT_FALSE(emulator.device().empty());
    SerialKatana arm;
    connect(arm, emulator);
    arm.setRecording(true);
    const katana::JointAngles target = awayFromHome(arm);
    ASSERT_TRUE(arm.moveTo(target));
    arm.step();
    EXPECT_TRUE(arm.isMoving());
    // About 0.4 s of motion at the speed limits: 100 steps are ample.
    const katana::JointAngles expected = quantised(target);
    bool arrived = false;
    for (int i = 0; i < 100 && !arrived; ++i) {
        arm.step();
        ASSERT_TRUE(arm.lastStepObserved()) << arm.status().toStdString();
        arrived = arm.jointAngles() == expected;
    }
    ASSERT_TRUE(arrived) << "A1 at " << arm.jointAngles()[0] << ", target " << expected[0];
    EXPECT_FALSE(arm.isMoving());
    // One row per observed step, the last at the target, with the target
    // columns and the tip from KNI's formulas.
    const int rows = arm.recordedSteps();
    EXPECT_GE(rows, 3);
    EXPECT_EQ(arm.recordedAngles(rows - 1), expected);
    for (int j = 0; j < katana::jointCount; ++j)
        EXPECT_DOUBLE_EQ(arm.recorded(rows - 1, KatanaBaseModel::TargetA1Column + j), target[j]) << j;
    const katana::Point tip = katana::tipPosition(expected);
    EXPECT_DOUBLE_EQ(arm.recordedTip(rows - 1).z, tip.z);
    // On the way the angles lie between home and the target.
    const double firstA1 = arm.recorded(0, KatanaBaseModel::A1Column);
    EXPECT_GT(firstA1, katana::homePose()[0] - 1e-3);
    EXPECT_LT(firstA1, target[0] + 1e-3);
    arm.validateTrace();
}

TEST(SerialKatanaEndToEnd, RecordsReachingMovementsOverTheLine) {
    EmulatorProcess emulator(emulatorProgram, emulatorArguments());
    ASSERT_FALSE(emulator.device().empty());
    SerialKatana arm;
    connect(arm, emulator);
    EXPECT_EQ(arm.recordReachingMovements(25, 7), 25);
    EXPECT_EQ(arm.recordedSteps(), 25);
    arm.validateTrace();
}

// Every second or third reply is broken (the connect's too): the retry
// gets a good one, so every step observes and the arm reads right.
class SerialKatanaOccasionalFault : public ::testing::TestWithParam<std::vector<std::string>> {};

TEST_P(SerialKatanaOccasionalFault, IsRetriedAway) {
    EmulatorProcess emulator(emulatorProgram, emulatorArguments(GetParam()));
    ASSERT_FALSE(emulator.device().empty());
    SerialKatana arm;
    connect(arm, emulator);
    arm.setRecording(true);
    for (int i = 0; i < 8; ++i) {
        arm.step();
        EXPECT_TRUE(arm.lastStepObserved()) << arm.status().toStdString();
    }
    EXPECT_EQ(arm.recordedSteps(), 8);
    EXPECT_EQ(arm.status(), "ok");
    // 13 counted requests (5 of the connect, 8 steps) meet at least 4 faults.
    EXPECT_GE(arm.retries(), 4u);
    EXPECT_GT(arm.bytesDiscarded(), 0u);
    EXPECT_EQ(arm.recordedAngles(7), quantised(katana::homePose()));
}

INSTANTIATE_TEST_SUITE_P(EveryKind, SerialKatanaOccasionalFault,
                         ::testing::Values(std::vector<std::string>{"--garbage-every", "3", "--seed", "11"},
                                           std::vector<std::string>{"--bad-crc-every", "2"},
                                           std::vector<std::string>{"--short-reply-every", "3"}));

// From step `faultyStep` on every reply has the fault: the steps before are
// recorded, the later ones observe nothing and say why in one line naming
// the device and the command; nothing throws, the trace stays.
struct PersistentFault {
    const char* option;  // the emulator's, given "1": every reply from then on
    int faultyStep;
    const char* status;  // what status() then says
    bool retried;        // an error reply is not retried, the others are
};

void PrintTo(const PersistentFault& fault, std::ostream* out) { *out << fault.option; }

class SerialKatanaPersistentFault : public ::testing::TestWithParam<PersistentFault> {};

TEST_P(SerialKatanaPersistentFault, IsAClearStatusAndKeepsTheTrace) {
    const PersistentFault& fault = GetParam();
    EmulatorProcess emulator(emulatorProgram, emulatorArguments({fault.option, "1", "--faults-from-request",
                                                                 faultsFromStep(fault.faultyStep)}));
    ASSERT_FALSE(emulator.device().empty());
    SerialKatana arm;
    connect(arm, emulator);
    arm.setRecording(true);
    for (int i = 1; i < fault.faultyStep; ++i) {
        arm.step();
        EXPECT_TRUE(arm.lastStepObserved()) << i << ": " << arm.status().toStdString();
    }
    for (int i = 0; i < 3; ++i) {
        arm.step();
        EXPECT_FALSE(arm.lastStepObserved()) << arm.status().toStdString();
    }
    const std::string status = arm.status().toStdString();
    EXPECT_NE(status.find(fault.status), std::string::npos) << status;
    EXPECT_NE(status.find("N (read positions) to serial device '" + emulator.device() + "'"), std::string::npos)
        << status;
    EXPECT_EQ(status.find('\n'), std::string::npos) << status;
    EXPECT_EQ(arm.recordedSteps(), fault.faultyStep - 1);
    EXPECT_TRUE(arm.isOperational());
    EXPECT_EQ(arm.retries(), fault.retried ? 3u : 0u);
}

INSTANTIATE_TEST_SUITE_P(
    EveryKind, SerialKatanaPersistentFault,
    ::testing::Values(PersistentFault{"--bad-crc-every", 5, "failed twice: a bad checksum", true},
                      PersistentFault{"--short-reply-every", 3, "failed twice: a short reply (14 of 15 bytes within 100 ms)",
                                      true},
                      PersistentFault{"--garbage-every", 2, "failed twice: garbage (no reply starting with 'N')", true},
                      PersistentFault{"--error-every", 2, "was refused: an error reply (code 0x02)", false}),
    [](const ::testing::TestParamInfo<PersistentFault>& info) {
        std::string name;
        for (const char* c = info.param.option + 2; *c; ++c)
            if (*c != '-') name += *c;
        return name;
    });

// The device stops answering (frozen with SIGSTOP by the test, not by a
// timer in the emulator: the test decides when) and later answers again.
TEST(SerialKatanaEndToEnd, AStallIsReportedAndRecovers) {
    EmulatorProcess emulator(emulatorProgram, emulatorArguments());
    ASSERT_FALSE(emulator.device().empty());
    SerialKatana arm;
    connect(arm, emulator);
    arm.setRecording(true);
    for (int i = 0; i < 3; ++i) arm.step();
    ASSERT_EQ(arm.recordedSteps(), 3);
    emulator.freeze();
    for (int i = 0; i < 3; ++i) {
        arm.step();
        EXPECT_FALSE(arm.lastStepObserved());
    }
    EXPECT_TRUE(arm.status().contains("failed twice: no reply within 100 ms")) << arm.status().toStdString();
    EXPECT_TRUE(arm.isOperational());
    EXPECT_EQ(arm.recordedSteps(), 3);
    // A move cannot be delivered meanwhile: moveTo says so, nothing is lost.
    EXPECT_THROW(arm.moveTo(awayFromHome(arm)), FWError);
    emulator.thaw();
    bool recovered = false;
    for (int i = 0; i < 20 && !recovered; ++i) {
        arm.step();
        recovered = arm.lastStepObserved();
    }
    EXPECT_TRUE(recovered) << arm.status().toStdString();
    EXPECT_EQ(arm.status(), "ok");
    EXPECT_GE(arm.recordedSteps(), 4);
}

TEST(SerialKatanaEndToEnd, TheDeviceDisappearingMidRunKeepsTheTrace) {
    EmulatorProcess emulator(emulatorProgram, emulatorArguments());
    ASSERT_FALSE(emulator.device().empty());
    SerialKatana arm;
    connect(arm, emulator);
    arm.setRecording(true);
    ASSERT_TRUE(arm.moveTo(awayFromHome(arm)));
    for (int i = 0; i < 5; ++i) arm.step();
    ASSERT_EQ(arm.recordedSteps(), 5);
    ASSERT_TRUE(emulator.end());
    arm.step();
    EXPECT_FALSE(arm.lastStepObserved());
    EXPECT_FALSE(arm.isOperational());
    EXPECT_FALSE(arm.isMoving());
    EXPECT_TRUE(arm.status().startsWith("disconnected from serial device")) << arm.status().toStdString();
    EXPECT_TRUE(arm.status().contains("the 5 recorded data points are kept")) << arm.status().toStdString();
    // Everything keeps working without the device, and nothing is lost.
    arm.step();
    try {
        arm.moveTo(katana::homePose());
        FAIL() << "a move without a device was accepted";
    } catch (const FWError& e) {
        EXPECT_NE(std::string(e.what()).find("not connected"), std::string::npos) << e.what();
    }
    EXPECT_THROW(arm.recordReachingMovements(10, 1), FWError);
    EXPECT_THROW(arm.connectDevice(), FWError);  // the pseudo-terminal is gone
    EXPECT_EQ(arm.recordedSteps(), 5);
}

TEST(SerialKatanaEndToEnd, ReachingMovementsStopWithAnErrorWhenTheDeviceVanishes) {
    EmulatorProcess emulator(emulatorProgram, emulatorArguments({"--exit-after-ms", "800"}));
    ASSERT_FALSE(emulator.device().empty());
    SerialKatana arm;
    connect(arm, emulator);
    try {
        arm.recordReachingMovements(1000, 3);
        FAIL() << "1000 points recorded from a vanishing device";
    } catch (const FWError& e) {
        EXPECT_NE(std::string(e.what()).find("disconnected"), std::string::npos) << e.what();
    }
    EXPECT_GT(arm.recordedSteps(), 0);
    EXPECT_LT(arm.recordedSteps(), 1000);
    EXPECT_FALSE(arm.isRecording());
    EXPECT_FALSE(arm.isOperational());
}

TEST(SerialKatanaEndToEnd, AMoveTheArmDoesNotTakeNamesTheJoint) {
    // Every reply after the connect has a bad checksum: the first C fails.
    EmulatorProcess emulator(emulatorProgram,
                             emulatorArguments({"--bad-crc-every", "1", "--faults-from-request", faultsFromStep(1)}));
    ASSERT_FALSE(emulator.device().empty());
    SerialKatana arm;
    connect(arm, emulator);
    try {
        arm.moveTo(awayFromHome(arm));
        FAIL() << "the move was accepted";
    } catch (const FWError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("the target of A1 was not taken"), std::string::npos) << m;
        EXPECT_NE(m.find("C (move a motor)"), std::string::npos) << m;
        EXPECT_NE(m.find("bad checksum"), std::string::npos) << m;
    }
    EXPECT_TRUE(arm.isOperational());
}

TEST(SerialKatanaEndToEnd, AGarbledLineIsNoKatana) {
    EmulatorProcess emulator(emulatorProgram, emulatorArguments({"--garbage-after-ms", "0", "--seed", "5"}));
    ASSERT_FALSE(emulator.device().empty());
    SerialKatana arm;
    try {
        connect(arm, emulator);
        FAIL() << "connected to a garbled line";
    } catch (const FWError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("no Katana answers: B (version) to serial device '" + emulator.device() + "' failed twice"),
                  std::string::npos)
            << m;
    }
    EXPECT_FALSE(arm.isOperational());
    EXPECT_EQ(arm.status(), "not connected");
    arm.step();  // no crash, no observation
    EXPECT_FALSE(arm.lastStepObserved());
}

TEST(SerialKatanaEndToEnd, ASecondConnectionToABusyDeviceIsRefused) {
    EmulatorProcess emulator(emulatorProgram, emulatorArguments());
    ASSERT_FALSE(emulator.device().empty());
    SerialKatana first, second;
    connect(first, emulator);
    try {
        connect(second, emulator);
        FAIL() << "the second connection succeeded";
    } catch (const FWError& e) {
        EXPECT_NE(std::string(e.what()).find("busy"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(second.isOperational());
    first.disconnectDevice();
    connect(second, emulator);  // free again
    EXPECT_TRUE(second.isOperational());
}

TEST(SerialKatana, AMissingDeviceIsAClearError) {
    SerialKatana arm;
    arm.setDevicePath("/dev/fgcontrol-no-such-katana");
    try {
        arm.connectDevice();
        FAIL();
    } catch (const FWError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("serial device '/dev/fgcontrol-no-such-katana' does not exist"), std::string::npos) << m;
    }
    EXPECT_TRUE(arm.needsConnection());
    EXPECT_FALSE(arm.isOperational());
    arm.step();
    EXPECT_FALSE(arm.lastStepObserved());
    EXPECT_EQ(arm.status(), "not connected");
    EXPECT_THROW(arm.moveTo(katana::homePose()), FWError);
}

TEST(SerialKatana, ParametersAreValidated) {
    SerialKatana arm;
    EXPECT_THROW(arm.setDevicePath(""), FWError);
    EXPECT_THROW(arm.setReplyTimeoutMilliseconds(0), FWError);
    EXPECT_THROW(arm.setReplyTimeoutMilliseconds(60001), FWError);
    arm.setReplyTimeoutMilliseconds(250);
    EXPECT_EQ(arm.replyTimeoutMilliseconds(), 250);
    EXPECT_EQ(arm.devicePath(), "/dev/ttyUSB0");
    EXPECT_EQ(arm.getType(), "SerialKatana");
}

TEST(SerialKatanaEndToEnd, SavesItsParametersAndTraceAndLoadsUnconnected) {
    EmulatorProcess emulator(emulatorProgram, emulatorArguments());
    ASSERT_FALSE(emulator.device().empty());
    FWRoot root;
    auto* arm = new SerialKatana(QStringLiteral("arm"), &root);
    connect(*arm, emulator);
    arm->setReplyTimeoutMilliseconds(321);
    arm->setRecording(true);
    for (int i = 0; i < 3; ++i) arm->step();
    ASSERT_EQ(arm->recordedSteps(), 3);
    auto loaded = roundTrip(root);
    auto* back = dynamic_cast<SerialKatana*>(loaded->findByName(QStringLiteral("arm")));
    ASSERT_NE(back, nullptr);
    EXPECT_EQ(back->devicePath(), QString::fromStdString(emulator.device()));
    EXPECT_EQ(back->replyTimeoutMilliseconds(), 321);
    EXPECT_EQ(back->trace(), arm->trace());
    EXPECT_FALSE(back->isOperational());  // a loaded arm connects when asked
    EXPECT_NE(messageOf([&] { back->setReplyTimeoutMilliseconds(0); }).find("replyTimeoutMilliseconds"),
              std::string::npos);
}

}  // namespace
