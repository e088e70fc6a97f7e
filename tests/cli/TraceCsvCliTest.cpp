// `fgcontrol-cli import-csv` and `export-csv`: the round trip, refused
// files (one line with the place, nothing written), clamping. The format's
// every rule is tested on the reader itself (tests/datasources/TraceCsvTest).
#include "CliTestUtil.h"

#include "datasources/DataModel.h"
#include "datasources/DataVariable.h"
#include "framework/FWSetupFile.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace CliTest;

namespace {

class TraceCsvCli : public ::testing::Test {
protected:
    void SetUp() override { ASSERT_TRUE(dir_.isValid()); }
    std::string example(const std::string& name) {
        const std::string copy = copyExample(dir_.path(), name);
        EXPECT_FALSE(copy.empty()) << name;
        return copy;
    }
    std::string path(const std::string& name) const { return dir_.filePath(q(name)).toStdString(); }
    static DataModel* model(FWRoot& root) {
        return static_cast<DataModel*>(root.findByType(QStringLiteral("DataModel")).front());
    }
    QTemporaryDir dir_;
};

TEST_F(TraceCsvCli, ExportThenImportGivesTheSameTrace) {
    for (const char* name : {"pendulum-d", "katana-ik"}) {
        const std::string base = path(name);
        const std::string setup = example(name);
        if (std::string(name) == "pendulum-d") {
            // The explored speeds leave S's +-350 deg/s (they would need --clamp);
            // this test is about the numbers, so S covers them all.
            auto root = FWSetupFile::open(q(setup)).root;
            model(*root)->variable(QStringLiteral("S"))->setRange(-3000, 3000);
            FWSetupFile::save(*root, q(setup), FWSetupFile::dataPathFor(q(setup)));
        }
        ASSERT_EQ(cli({q("explore"), q(setup), q("--points"), q("150"), q("--save"), q(base + "-explored.xml")}).rc, 0);
        CliResult r = cli({q("export-csv"), q(base + "-explored.xml"), q(base + ".csv")});
        ASSERT_EQ(r.rc, 0) << r.err;
        EXPECT_EQ(r.out, "wrote " + base + ".csv (150 steps of '" +
                             model(*FWSetupFile::open(q(setup)).root)->name().toStdString() + "')\n");
        // Into the example as shipped (no trace), saved elsewhere.
        r = cli({q("import-csv"), q(setup), q(base + ".csv"), q("--save"), q(base + "-imported.xml")});
        ASSERT_EQ(r.rc, 0) << r.err;
        EXPECT_NE(r.out.find("steps\t150\n"), std::string::npos) << r.out;
        auto exported = FWSetupFile::open(q(base + "-explored.xml")).root;
        auto imported = FWSetupFile::open(q(base + "-imported.xml")).root;
        EXPECT_EQ(model(*imported)->trace(), model(*exported)->trace()) << name;
        ASSERT_EQ(cli({q("export-csv"), q(base + "-imported.xml"), q(base + "-again.csv")}).rc, 0);
        EXPECT_EQ(readAll(base + ".csv"), readAll(base + "-again.csv")) << name;
    }
}

TEST_F(TraceCsvCli, ABadFileIsRefusedWithOneLineAndNothingIsWritten) {
    const std::string setup = example("pendulum-d");
    writeAll(path("bad.csv"), "angle,speed,motor\n10,20,0.5\n10,fast,0.5\n");
    const CliResult r = cli({q("import-csv"), q(setup), q(path("bad.csv")), q("--save"), q(path("out.xml"))});
    EXPECT_EQ(r.rc, 2);
    EXPECT_EQ(r.err,
              "fgcontrol-cli import-csv: " + path("bad.csv") + ":3:4: 'fast' is not a number (column 'speed')\n");
    EXPECT_TRUE(r.out.empty());
    EXPECT_FALSE(QFileInfo::exists(q(path("out.xml"))));
    EXPECT_FALSE(QFileInfo::exists(q(path("out.data"))));
}

TEST_F(TraceCsvCli, OutOfRangeValuesAreRefusedOrClampedOnRequest) {
    // pendulum-d: S covers +-350 degrees per second.
    const std::string setup = example("pendulum-d");
    writeAll(path("fast.csv"), "angle,speed,motor\n10,20,0.5\n10,900,0.5\n10,-1000,0.5\n");
    CliResult r = cli({q("import-csv"), q(setup), q(path("fast.csv"))});
    EXPECT_EQ(r.rc, 2);
    EXPECT_EQ(r.err, "fgcontrol-cli import-csv: " + path("fast.csv") +
                         ":3:4: speed = 900 lies outside the range [-350, 350] of data variable 'S' (clamping was "
                         "not asked for)\n");
    r = cli({q("import-csv"), q(setup), q(path("fast.csv")), q("--clamp"), q("--save"), q(path("clamped.xml"))});
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_EQ(r.err, "fgcontrol-cli import-csv: warning: " + path("fast.csv") +
                         ": clamped 2 value(s) into their variables' ranges (the first: line 3, column 4, speed = "
                         "900 -> 350)\n");
    EXPECT_NE(r.out.find("clamped\t2\n"), std::string::npos) << r.out;
    auto root = FWSetupFile::open(q(path("clamped.xml"))).root;
    EXPECT_EQ(model(*root)->trace(), (std::vector<double>{10, 20, 0.5, 10, 350, 0.5, 10, -350, 0.5}));
}

TEST_F(TraceCsvCli, SeveralModelsNeedAName) {
    const std::string setup = example("pendulum-f");
    writeAll(path("t.csv"), "angle,speed,motor\n1,2,0\n");
    CliResult r = cli({q("import-csv"), q(setup), q(path("t.csv"))});
    EXPECT_EQ(r.rc, 2);
    EXPECT_NE(r.err.find("choose one with --model NAME"), std::string::npos) << r.err;
    const QString name = model(*FWSetupFile::open(q(setup)).root)->name();
    r = cli({q("import-csv"), q(setup), q("--model"), name, q(path("t.csv"))});
    EXPECT_EQ(r.rc, 0) << r.err;
    r = cli({q("export-csv"), q(setup), q("--model"), q("no such model"), q(path("x.csv"))});
    EXPECT_EQ(r.rc, 2);
    EXPECT_NE(r.err.find("no DataModel named 'no such model'"), std::string::npos) << r.err;
}

}  // namespace
