// `fgcontrol-cli run` on the serial example against a pendulum emulator
// whose device stalls mid-run: exit 2, one line on stderr naming the stall,
// and `--save` still writes the setup with what was recorded.
#include "CliTestUtil.h"

#include "control/PendulumEvaluation.h"
#include "control/PendulumExperiment.h"
#include "control/katana/KatanaExperiment.h"
#include "datasources/katana/SerialKatana.h"
#include "datasources/pendulum/SerialPendulum.h"
#include "framework/FWRoot.h"
#include "framework/FWSetupFile.h"
#include "support/EmulatorProcess.h"

#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace CliTest;

namespace {

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(CliRunSerial, AStallingDeviceGivesExit2OneLineAndTheSaveKeepsTheTrace) {
    // The device streams for 4 s, then stops sending (for longer than any
    // run here lasts).
    EmulatorProcess device(FGC_PENDULUM_EMULATOR, {"--stall-after-ms", "4000", "--stall-ms", "3600000"});
    ASSERT_FALSE(device.device().empty()) << "the emulator printed no device path";
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());

    // examples/pendulum-serial.xml made short: 40 training points (2.2 s of
    // exploration), then the evaluation, into which the stall falls.
    const QString example = QStringLiteral(FGC_EXAMPLES "/pendulum-serial.xml");
    std::unique_ptr<FWRoot> root = FWSetupFile::load(example, FWSetupFile::dataPathFor(example));
    auto pendulums = root->findByType(QStringLiteral("SerialPendulum"));
    auto experiments = root->findByType(QStringLiteral("PendulumExperiment"));
    ASSERT_EQ(pendulums.size(), 1u);
    ASSERT_EQ(experiments.size(), 1u);
    auto* serial = static_cast<SerialPendulum*>(pendulums[0]);
    serial->setDevicePath(QString::fromStdString(device.device()));
    serial->setStallTimeoutMilliseconds(100);
    static_cast<PendulumExperiment*>(experiments[0])->setTrainingPoints(40);
    const QString setup = dir.filePath(QStringLiteral("serial.xml"));
    FWSetupFile::save(*root, setup, FWSetupFile::dataPathFor(setup));

    const QString saved = dir.filePath(QStringLiteral("saved.xml"));
    const CliResult r = cli({QStringLiteral("run"), setup, QStringLiteral("--targets"), QStringLiteral("4"),
                             QStringLiteral("--quiet"), QStringLiteral("--save"), saved});
    EXPECT_EQ(r.rc, 2) << r.out << r.err;
    // No result: no frozen reading reported as one.
    EXPECT_FALSE(has(r.out, "average_angle_deviation_deg")) << r.out;
    const std::vector<std::string> errLines = lines(r.err);
    ASSERT_EQ(errLines.size(), 1u) << r.err;
    const std::string& line = errLines[0];
    EXPECT_TRUE(has(line, "fgcontrol-cli run: ")) << line;
    EXPECT_TRUE(has(line, "serial.xml")) << line;
    EXPECT_TRUE(has(line, " stopped at step ")) << line;
    EXPECT_TRUE(has(line, " s into the phase: no data for ")) << line;
    EXPECT_TRUE(has(line, "; the setup with the data recorded so far is saved as " + saved.toStdString())) << line;

    // The saved setup loads and holds what was recorded before the stall.
    std::unique_ptr<FWRoot> reloaded;
    ASSERT_NO_THROW(reloaded = FWSetupFile::load(saved, FWSetupFile::dataPathFor(saved)));
    auto again = reloaded->findByType(QStringLiteral("SerialPendulum"));
    ASSERT_EQ(again.size(), 1u);
    EXPECT_GT(static_cast<SerialPendulum*>(again[0])->recordedSteps(), 0);
}

TEST(CliRunSerial, AKatanaThatDisappearsGivesExit2OneLineAndTheSaveKeepsTheTrace) {
    // The arm answers for 1.5 s (replies 5 ms after each request), then
    // its device disappears, while the run still records reaching movements.
    EmulatorProcess device(FGC_KATANA_EMULATOR, {"--reply-delay-ms", "5", "--exit-after-ms", "1500"});
    ASSERT_FALSE(device.device().empty()) << "the emulator printed no device path";
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString example = QStringLiteral(FGC_EXAMPLES "/katana-serial.xml");
    std::unique_ptr<FWRoot> root = FWSetupFile::load(example, FWSetupFile::dataPathFor(example));
    auto arms = root->findByType(QStringLiteral("SerialKatana"));
    ASSERT_EQ(arms.size(), 1u);
    static_cast<SerialKatana*>(arms[0])->setDevicePath(QString::fromStdString(device.device()));
    const QString setup = dir.filePath(QStringLiteral("katana.xml"));
    FWSetupFile::save(*root, setup, FWSetupFile::dataPathFor(setup));

    const QString saved = dir.filePath(QStringLiteral("saved.xml"));
    const CliResult r = cli({QStringLiteral("run"), setup, QStringLiteral("--quiet"), QStringLiteral("--save"), saved});
    EXPECT_EQ(r.rc, 2) << r.out << r.err;
    EXPECT_FALSE(has(r.out, "median_final_error_mm")) << r.out;
    const std::vector<std::string> errLines = lines(r.err);
    ASSERT_EQ(errLines.size(), 1u) << r.err;
    const std::string& line = errLines[0];
    EXPECT_TRUE(has(line, "katana.xml")) << line;
    EXPECT_TRUE(has(line, device.device())) << line;  // names the device
    EXPECT_TRUE(has(line, "; the setup with the data recorded so far is saved as " + saved.toStdString())) << line;

    std::unique_ptr<FWRoot> reloaded;
    ASSERT_NO_THROW(reloaded = FWSetupFile::load(saved, FWSetupFile::dataPathFor(saved)));
    auto again = reloaded->findByType(QStringLiteral("SerialKatana"));
    ASSERT_EQ(again.size(), 1u);
    const int recorded = static_cast<SerialKatana*>(again[0])->recordedSteps();
    EXPECT_GT(recorded, 0);
    EXPECT_LT(recorded, 500);  // the run did not get to its 500 points
}

}  // namespace
