// `fgcontrol-cli run` on HNN experiments (--worlds, --shard, --threads,
// --export-policy) and `merge`, in-process on a small version of the
// shipped example.
#include "CliTestUtil.h"

#include "control/hnn/HnnExperiment.h"
#include "framework/FWSetupFile.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cstdio>

using namespace CliTest;

namespace {

class HnnCli : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(dir_.isValid());
        // The example with a short training, so that a run takes milliseconds.
        auto root = FWSetupFile::load(QStringLiteral(FGC_EXAMPLES "/hnn-random.xml"));
        auto* e = static_cast<HnnExperiment*>(root->findByType(QStringLiteral("HnnExperiment")).front());
        e->setWorlds(4);
        e->setTrainingSteps(600);
        e->setEvaluationInterval(200);
        e->setPhaseTwoStart(300);
        setup_ = path("hnn.xml");
        FWSetupFile::save(*root, q(setup_), FWSetupFile::dataPathFor(q(setup_)));
    }
    std::string path(const std::string& name) const { return dir_.filePath(q(name)).toStdString(); }
    static QJsonObject experimentOf(const std::string& results) {
        QFile f(q(results));
        EXPECT_TRUE(f.open(QIODevice::ReadOnly)) << results;
        return QJsonDocument::fromJson(f.readAll()).object().value(QStringLiteral("experiments")).toArray().at(0).toObject();
    }
    static QJsonObject withoutSeconds(QJsonObject metrics) {
        metrics.remove(QStringLiteral("seconds"));
        return metrics;
    }
    QTemporaryDir dir_;
    std::string setup_;
};

}  // namespace

TEST_F(HnnCli, RunWritesTheMetricsOfEveryWorld) {
    const CliResult r = cli({"run", q(setup_), "--results", q(path("r.json")), "--threads", "2", "--quiet"});
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_EQ(r.out.rfind("hnn-random\tfinal_penalty\t", 0), 0u) << r.out;
    const QJsonObject e = experimentOf(path("r.json"));
    EXPECT_EQ(e.value(QStringLiteral("type")).toString(), QStringLiteral("hnn-random"));
    const QJsonObject m = e.value(QStringLiteral("metrics")).toObject();
    for (const char* key : {"final_penalty", "final_penalty_by_distance", "runs", "runs_converged", "penalty_curves",
                            "training_steps", "seconds"})
        EXPECT_TRUE(m.contains(QLatin1String(key))) << key;
    EXPECT_EQ(m.value(QStringLiteral("runs")).toInt(), 4);
    EXPECT_EQ(m.value(QStringLiteral("training_steps")).toInt(), 600);
    const QJsonObject curves = m.value(QStringLiteral("penalty_curves")).toObject();
    EXPECT_EQ(curves.value(QStringLiteral("steps")).toArray(), (QJsonArray{200, 400, 600}));
    EXPECT_EQ(e.value(QStringLiteral("worlds")).toArray().size(), 4);
    // Diameter 16: every group of Fig. 4.8 has pairs.
    if (m.value(QStringLiteral("runs_converged")).toInt() > 0) {
        for (const char* key : {"1", "2", "3-4", "5-8", "9-12", "13-16"})
            EXPECT_TRUE(m.value(QStringLiteral("final_penalty_by_distance")).toObject().contains(QLatin1String(key))) << key;
    }
}

TEST_F(HnnCli, ShardsMergeIntoTheWholeRun) {
    ASSERT_EQ(cli({"run", q(setup_), "--results", q(path("all.json")), "--quiet"}).rc, 0);
    ASSERT_EQ(cli({"run", q(setup_), "--results", q(path("s0.json")), "--shard", "0/3", "--quiet"}).rc, 0);
    ASSERT_EQ(cli({"run", q(setup_), "--results", q(path("s1.json")), "--shard", "1/3", "--threads", "1", "--quiet"}).rc, 0);
    ASSERT_EQ(cli({"run", q(setup_), "--results", q(path("s2.json")), "--shard=2/3", "--quiet"}).rc, 0);
    EXPECT_EQ(experimentOf(path("s0.json")).value(QStringLiteral("worlds")).toArray().size(), 2);  // worlds 0 and 3
    EXPECT_EQ(experimentOf(path("s1.json")).value(QStringLiteral("shard")).toString(), QStringLiteral("1/3"));
    const CliResult merged =
        cli({"merge", q(path("merged.json")), q(path("s2.json")), q(path("s0.json")), q(path("s1.json"))});
    ASSERT_EQ(merged.rc, 0) << merged.err;
    const QJsonObject whole = experimentOf(path("all.json")), parts = experimentOf(path("merged.json"));
    EXPECT_EQ(withoutSeconds(parts.value(QStringLiteral("metrics")).toObject()),
              withoutSeconds(whole.value(QStringLiteral("metrics")).toObject()));
    EXPECT_EQ(parts.value(QStringLiteral("worlds")), whole.value(QStringLiteral("worlds")));
    EXPECT_FALSE(parts.contains(QStringLiteral("shard")));
    // A world twice is refused, naming both files.
    const CliResult twice = cli({"merge", q(path("bad.json")), q(path("s0.json")), q(path("all.json"))});
    EXPECT_EQ(twice.rc, 2);
    EXPECT_NE(twice.err.find("world 0 is also in"), std::string::npos) << twice.err;
    EXPECT_FALSE(QFile::exists(q(path("bad.json"))));
}

TEST_F(HnnCli, TheFirstWorldsOnly) {
    ASSERT_EQ(cli({"run", q(setup_), "--results", q(path("r.json")), "--worlds", "2", "--quiet"}).rc, 0);
    EXPECT_EQ(experimentOf(path("r.json")).value(QStringLiteral("metrics")).toObject().value(QStringLiteral("runs")).toInt(), 2);
}

TEST_F(HnnCli, ExportedPoliciesGiveThePenaltiesWithoutFGControl) {
    const CliResult r = cli({"run", q(setup_), "--results", q(path("r.json")), "--worlds", "2", "--export-policy",
                             q(path("policies")), "--quiet"});
    ASSERT_EQ(r.rc, 0) << r.err;
    const QJsonArray worlds = experimentOf(path("r.json")).value(QStringLiteral("worlds")).toArray();
    for (int w = 0; w < 2; ++w) {
        const std::string file = path("policies/hnn-random-world-000" + std::to_string(w) + ".json");
        QFile f(q(file));
        ASSERT_TRUE(f.open(QIODevice::ReadOnly)) << file;
        const QJsonObject doc = QJsonDocument::fromJson(f.readAll()).object();
        ASSERT_EQ(doc.value(QStringLiteral("next")).toArray().size(), 36);
        EXPECT_EQ(doc.value(QStringLiteral("noise")).toDouble(), 0.0);
        const QJsonArray policy = doc.value(QStringLiteral("policy")).toArray();
        ASSERT_EQ(policy.size(), 36);
        ASSERT_EQ(policy.at(0).toArray().size(), 36);
        ASSERT_EQ(policy.at(0).toArray().at(1).toArray().size(), 4);
        double sum = 0;
        for (const QJsonValue& p : policy.at(3).toArray().at(5).toArray()) sum += p.toDouble();
        EXPECT_NEAR(sum, 1.0, 1e-12);
        // The independent recomputation (standard-library Python) agrees.
        const std::string command = "python3 " FGC_SOURCE_DIR "/scripts/hnn-penalties.py '" + file + "'";
        FILE* pipe = popen(command.c_str(), "r");
        ASSERT_NE(pipe, nullptr);
        char line[4096] = {0};
        const bool read = std::fgets(line, sizeof line, pipe) != nullptr;
        ASSERT_EQ(pclose(pipe), 0) << command;
        ASSERT_TRUE(read);
        const std::vector<std::string> fields = split(std::string(line), '\t');
        ASSERT_EQ(fields.size(), 2u) << line;
        const double ours = worlds.at(w).toObject().value(QStringLiteral("mean_penalty")).toDouble();
        EXPECT_NEAR(std::stod(fields[1]), ours, 1e-9 * ours) << line;
    }
}

TEST_F(HnnCli, BadOptionsAreOneLineErrors) {
    for (const char* shard : {"3/3", "1", "a/2", "0/0", "-1/2"}) {
        const CliResult r = cli({"run", q(setup_), "--shard", shard});
        EXPECT_EQ(r.rc, 2) << shard;
        EXPECT_NE(r.err.find("'--shard': bad value"), std::string::npos) << r.err;
        EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
    }
    EXPECT_EQ(cli({"run", q(setup_), "--worlds", "0"}).rc, 2);
    EXPECT_EQ(cli({"run", q(setup_), "--threads", "x"}).rc, 2);
    const CliResult notResults = cli({"merge", q(path("m.json")), q(setup_)});
    EXPECT_EQ(notResults.rc, 2);
    EXPECT_NE(notResults.err.find("hnn.xml: byte"), std::string::npos) << notResults.err;
}
