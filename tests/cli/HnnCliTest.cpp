// `fgcontrol-cli run` on HNN experiments (--worlds, --shard, --threads,
// --export-policy) and `merge`, in-process on a small version of the
// shipped example.
#include "CliTestUtil.h"

#include "cli/MpiWorld.h"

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
#include <cstdlib>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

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

// One rank of a two-rank launch, in this process: rank 1 keeps the text it
// sends, rank 0 receives its own and the one given.
class TwoRanks : public Cli::MpiWorld {
public:
    TwoRanks(int rank, std::string fromRankOne = std::string(), int shared = Cli::exitOk)
        : rank_(rank), fromRankOne_(std::move(fromRankOne)), shared_(shared) {}
    int rank() const override { return rank_; }
    int size() const override { return 2; }
    int localSize() const override { return 2; }
    std::vector<std::string> gatherAtRoot(const std::string& text) override {
        if (rank_ == 1) {
            sent = text;
            return {};
        }
        return {text, fromRankOne_};
    }
    int shareFromRoot(int value) override { return rank_ == 0 ? value : shared_; }
    std::string sent;

private:
    int rank_;
    std::string fromRankOne_;
    int shared_;
};

CliResult runAmong(Cli::MpiWorld& world, const QStringList& args) {
    std::ostringstream out, err;
    CliResult r;
    r.rc = Cli::runExperimentsAmong(args, out, err, world);
    r.out = out.str();
    r.err = err.str();
    return r;
}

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

TEST_F(HnnCli, RanksGiveTheWholeRun) {
    const CliResult plain = cli({"run", q(setup_), "--results", q(path("plain.json")), "--quiet"});
    ASSERT_EQ(plain.rc, 0) << plain.err;
    const QStringList args{q(setup_), "--results", q(path("ranks.json")), "--threads", "1"};
    TwoRanks one(1);
    const CliResult r1 = runAmong(one, args);
    ASSERT_EQ(r1.rc, 0) << r1.err;
    EXPECT_EQ(r1.out, "");
    EXPECT_FALSE(QFile::exists(q(path("ranks.json"))));
    EXPECT_NE(r1.err.find("   rank 1: 2 of 2 worlds done"), std::string::npos) << r1.err;  // worlds 1 and 3
    TwoRanks zero(0, one.sent);
    const CliResult r0 = runAmong(zero, args);
    ASSERT_EQ(r0.rc, 0) << r0.err;
    EXPECT_EQ(r0.out, plain.out);
    const QJsonObject whole = experimentOf(path("plain.json")), merged = experimentOf(path("ranks.json"));
    EXPECT_EQ(withoutSeconds(merged.value(QStringLiteral("metrics")).toObject()),
              withoutSeconds(whole.value(QStringLiteral("metrics")).toObject()));
    EXPECT_EQ(merged.value(QStringLiteral("worlds")), whole.value(QStringLiteral("worlds")));
    EXPECT_FALSE(merged.contains(QStringLiteral("shard")));

    // With --shard: rank r runs shard 1 + 2r of 4, and the result is shard 1/2.
    TwoRanks shardOne(1);
    ASSERT_EQ(runAmong(shardOne, {q(setup_), "--results", q(path("s.json")), "--shard", "1/2", "--quiet"}).rc, 0);
    TwoRanks shardZero(0, shardOne.sent);
    ASSERT_EQ(runAmong(shardZero, {q(setup_), "--results", q(path("s.json")), "--shard", "1/2", "--quiet"}).rc, 0);
    const QJsonObject shard = experimentOf(path("s.json"));
    EXPECT_EQ(shard.value(QStringLiteral("shard")).toString(), QStringLiteral("1/2"));
    QJsonArray odd;
    for (int w : {1, 3}) odd.append(whole.value(QStringLiteral("worlds")).toArray().at(w));
    EXPECT_EQ(shard.value(QStringLiteral("worlds")).toArray(), odd);
}

TEST_F(HnnCli, AFailedRankFailsEveryRankWithOneLine) {
    TwoRanks one(1, std::string(), Cli::exitBadInput);
    const CliResult r1 = runAmong(one, {q(path("missing.xml")), "--results", q(path("r.json")), "--quiet"});
    EXPECT_EQ(r1.rc, 2);
    EXPECT_EQ(r1.out, "");
    EXPECT_EQ(r1.err, "");
    TwoRanks zero(0, one.sent);
    const CliResult r0 = runAmong(zero, {q(setup_), "--results", q(path("r.json")), "--quiet"});
    EXPECT_EQ(r0.rc, 2);
    EXPECT_EQ(r0.out, "");
    ASSERT_EQ(lines(r0.err).size(), 1u) << r0.err;
    EXPECT_EQ(r0.err.rfind("fgcontrol-cli run: rank 1 of 2: ", 0), 0u) << r0.err;
    EXPECT_NE(r0.err.find("missing.xml"), std::string::npos) << r0.err;
    EXPECT_FALSE(QFile::exists(q(path("r.json"))));
    // A rank whose message is garbled counts as failed too.
    TwoRanks garbled(0, "not json");
    const CliResult g = runAmong(garbled, {q(setup_), "--results", q(path("r.json")), "--quiet"});
    EXPECT_EQ(g.rc, 2);
    EXPECT_NE(g.err.find("rank 1 of 2: sent no report"), std::string::npos) << g.err;
    // The usage, once.
    TwoRanks helpOne(1);
    EXPECT_EQ(runAmong(helpOne, {"--help"}).out, "");
    TwoRanks helpZero(0);
    EXPECT_NE(runAmong(helpZero, {"--help"}).out.find("mpirun -np N"), std::string::npos);
}

TEST_F(HnnCli, MpirunIsToldByTheEnvironment) {
    const char* names[] = {"OMPI_COMM_WORLD_SIZE", "OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"};
    for (const char* name : names) ASSERT_EQ(std::getenv(name), nullptr) << name << " is set: the tests run under mpirun";
    EXPECT_FALSE(Cli::mpiLaunchFromEnvironment().byMpirun);
    setenv("OMPI_COMM_WORLD_SIZE", "4", 1);
    setenv("OMPI_COMM_WORLD_RANK", "2", 1);
    Cli::MpiLaunch launch = Cli::mpiLaunchFromEnvironment();
    EXPECT_TRUE(launch.byMpirun);
    EXPECT_EQ(launch.rank, 2);
    EXPECT_EQ(launch.size, 4);
    // Started as several processes that this process cannot reach: rank 0
    // says so, every rank fails, none runs a world.
    const CliResult quietRank = cli({"run", q(setup_), "--results", q(path("r.json"))});
    EXPECT_EQ(quietRank.rc, 2);
    EXPECT_EQ(quietRank.err, "");
    setenv("OMPI_COMM_WORLD_RANK", "0", 1);
    const CliResult rankZero = cli({"run", q(setup_), "--results", q(path("r.json"))});
    EXPECT_EQ(rankZero.rc, 2);
    EXPECT_EQ(rankZero.err.rfind("fgcontrol-cli run: started by mpirun as 4 processes, but ", 0), 0u) << rankZero.err;
    EXPECT_EQ(lines(rankZero.err).size(), 1u);
    EXPECT_FALSE(QFile::exists(q(path("r.json"))));
    unsetenv("OMPI_COMM_WORLD_SIZE");
    unsetenv("OMPI_COMM_WORLD_RANK");
    setenv("PMIX_RANK", "3", 1);
    launch = Cli::mpiLaunchFromEnvironment();
    EXPECT_TRUE(launch.byMpirun);
    EXPECT_EQ(launch.rank, 3);
    EXPECT_EQ(launch.size, 4);  // at least
    unsetenv("PMIX_RANK");
    // MPICH's launcher (Hydra) gives PMI's variables.
    setenv("PMI_RANK", "1", 1);
    setenv("PMI_SIZE", "3", 1);
    launch = Cli::mpiLaunchFromEnvironment();
    EXPECT_TRUE(launch.byMpirun);
    EXPECT_EQ(launch.rank, 1);
    EXPECT_EQ(launch.size, 3);
    unsetenv("PMI_RANK");
    unsetenv("PMI_SIZE");
    EXPECT_FALSE(Cli::mpiLaunchFromEnvironment().byMpirun);
    EXPECT_EQ(cli({"run", q(setup_), "--results", q(path("r.json")), "--quiet"}).rc, 0);
}
