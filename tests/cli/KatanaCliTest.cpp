// `fgcontrol-cli run` on a Katana experiment: the results JSON, the
// --export-trials rows (checkable with KNI's formulas alone), the --series
// traces, and bad setups (exit 2, one line naming the place).
#include "CliTestUtil.h"

#include "control/katana/KatanaEvaluation.h"
#include "control/katana/KatanaExperiment.h"
#include "datasources/DataVariable.h"
#include "datasources/katana/KatanaBaseModel.h"
#include "datasources/katana/KatanaKinematics.h"
#include "framework/FWSetupFile.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <functional>

using namespace CliTest;

namespace {

class KatanaCli : public ::testing::Test {
protected:
    void SetUp() override { ASSERT_TRUE(dir_.isValid()); }
    // The shipped example, shortened so that a run takes a second;
    // `edit` changes it further before it is saved.
    std::string setup(const std::function<void(FWRoot&)>& edit = {}) {
        auto root = FWSetupFile::open(QStringLiteral(FGC_EXAMPLES "/katana-ik.xml")).root;
        auto* e = static_cast<KatanaExperiment*>(root->findByType(QStringLiteral("KatanaExperiment")).front());
        e->setTrainingPoints(1500);
        e->setTrainingRounds(4);
        e->evaluation()->setTargetCount(4);
        if (edit) edit(*root);
        const std::string file = path("katana.xml");
        FWSetupFile::save(*root, q(file), FWSetupFile::dataPathFor(q(file)));
        return file;
    }
    std::string path(const std::string& name) const { return dir_.filePath(q(name)).toStdString(); }
    static QByteArray read(const std::string& file) {
        QFile f(q(file));
        EXPECT_TRUE(f.open(QIODevice::ReadOnly)) << file;
        return f.readAll();
    }
    QTemporaryDir dir_;
};

TEST_F(KatanaCli, RunWritesTheResultsTheTrialsAndTheTraces) {
    const std::string file = setup();
    const CliResult r = cli({q("run"), q(file), q("--quiet"), q("--results"), q(path("out.json")),
                             q("--export-trials"), q(path("trials.csv")), q("--series"), q(path("series"))});
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_NE(r.out.find("katana-ik\tmedian_final_error_mm\t"), std::string::npos) << r.out;

    const QJsonObject report =
        QJsonDocument::fromJson(read(path("out.json"))).object().value("experiments").toArray().at(0).toObject();
    EXPECT_EQ(report.value("type").toString(), "katana");
    const QJsonObject m = report.value("metrics").toObject();
    for (const char* key : {"mean_final_error_mm", "median_final_error_mm", "fraction_stopped_early",
                            "fraction_within_one_bin", "training_points", "training_seconds"})
        EXPECT_TRUE(m.contains(QLatin1String(key))) << key;
    EXPECT_EQ(m.value("training_points").toInt(), 1500);
    EXPECT_EQ(m.value("log_likelihood_per_round").toArray().size(), 4);
    const QJsonObject kdl = m.value("baseline_kdl").toObject();
    EXPECT_EQ(kdl.value("targets").toInt(), 4);
    EXPECT_TRUE(kdl.contains("median_final_error_mm"));

    for (const char* name : {"trials.csv", "trials-kdl.csv"}) {
        const std::vector<std::string> rows = lines(read(path(name)).toStdString());
        ASSERT_EQ(rows.size(), 5u) << name;
        EXPECT_EQ(rows[0], "target_x,target_y,target_z,a1,a2,a3,a4,x,y,z,stopped_early");
        for (std::size_t k = 1; k < rows.size(); ++k) {
            const std::vector<double> v = numbers(rows[k], ',');
            ASSERT_EQ(v.size(), 11u);
            // The final tip is KNI's forward kinematics of the final angles
            // (both rounded as written: 6 decimals of a radian, 3 of a mm).
            const katana::Point tip = katana::tipPosition({v[3], v[4], v[5], v[6]});
            EXPECT_LT(katana::distance(tip, {v[7], v[8], v[9]}), 0.01) << name << " row " << k;
            EXPECT_TRUE(v[10] == 0 || v[10] == 1);
        }
    }
    for (const char* name : {"series/katana-ik-trace.csv", "series/katana-ik-trace-kdl.csv"}) {
        const std::vector<std::string> rows = lines(read(path(name)).toStdString());
        ASSERT_GT(rows.size(), 4u) << name;
        EXPECT_EQ(rows[0], "seconds,target,distance_mm");
        EXPECT_EQ(numbers(rows.back(), ',')[1], 4);  // the last row belongs to the 4th target
    }
}

TEST_F(KatanaCli, ARecordedAngleOutsideItsRangeStopsTheRunNamingTheStep) {
    const std::string file = setup([](FWRoot& root) {
        auto* arm = static_cast<KatanaBaseModel*>(root.findByName(QStringLiteral("arm")));
        arm->recordReachingMovements(10, 1);
        std::vector<double> row(arm->trace().begin(), arm->trace().begin() + 11);
        row[KatanaBaseModel::A2Column] = 2.5;
        arm->appendDataPoint(row);
    });
    const CliResult r = cli({q("run"), q(file), q("--quiet"), q("--results"), q(path("out.json"))});
    EXPECT_EQ(r.rc, 2);
    EXPECT_NE(r.err.find("katana.xml"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("recorded step 10: angle A2 = 2.5 rad lies outside the joint range"), std::string::npos)
        << r.err;
    EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
    EXPECT_FALSE(QFile::exists(q(path("out.json"))));
}

TEST_F(KatanaCli, AVariableWhoseStatesDoNotMatchItsNodeIsRefused) {
    const std::string file = setup([](FWRoot& root) {
        static_cast<KatanaBaseModel*>(root.findByName(QStringLiteral("arm")))
            ->variable(QStringLiteral("Z"))
            ->setStates(12);
    });
    const CliResult r = cli({q("run"), q(file), q("--quiet")});
    EXPECT_EQ(r.rc, 2);
    EXPECT_NE(r.err.find("variable node 'Z' has 10 states, but data variable 'Z' encodes 12"), std::string::npos)
        << r.err;
    EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
}

}  // namespace
