// `fgcontrol-cli train` and `explore` on copies of the shipped examples:
// the results, the --save round trip, Ctrl-C keeping what was done, the
// progress lines, and setups without a trainer or an explorable source.
#include "CliTestUtil.h"

#include "cli/CliProgress.h"
#include "datasources/DataModel.h"
#include "factorgraph/FactorNode.h"
#include "framework/FWSetupFile.h"
#include "trainers/GraphTrainer.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <csignal>

#include <signal.h>

using namespace CliTest;

namespace {

class TrainExploreCli : public ::testing::Test {
protected:
    void SetUp() override { ASSERT_TRUE(dir_.isValid()); }
    void TearDown() override { Cli::ProgressReport::setObserverForTests({}); }

    // The example NAME.xml (and its .data) copied into the temporary directory.
    std::string example(const std::string& name) {
        const std::string copy = copyExample(dir_.path(), name);
        EXPECT_FALSE(copy.empty()) << name;
        return copy;
    }
    std::string path(const std::string& name) const { return dir_.filePath(q(name)).toStdString(); }
    static std::unique_ptr<FWRoot> open(const std::string& file) { return FWSetupFile::open(q(file)).root; }
    // The value printed as KEY<TAB>VALUE on a line of `out` ("" if none).
    static std::string field(const std::string& out, const std::string& key) {
        for (const std::string& line : lines(out)) {
            const std::vector<std::string> f = split(line, '\t');
            if (f.size() == 2 && f[0] == key) return f[1];
        }
        return std::string();
    }
    static GraphTrainer* trainerOf(FWRoot& root) {
        return static_cast<GraphTrainer*>(root.findByType(QStringLiteral("GraphTrainer")).front());
    }
    static DataModel* modelOf(FWRoot& root, const char* type) {
        return static_cast<DataModel*>(root.findByType(QLatin1String(type)).front());
    }
    // An explored copy of an example, saved as NAME-explored.xml.
    std::string explored(const std::string& name, int points) {
        const std::string out = path(name + "-explored.xml");
        const CliResult r =
            cli({q("explore"), q(example(name)), q("--points"), QString::number(points), q("--save"), q(out)});
        EXPECT_EQ(r.rc, 0) << r.err;
        return out;
    }
    QTemporaryDir dir_;
};

TEST_F(TrainExploreCli, ExploreAppendsThePointsAndSaveKeepsThem) {
    const std::string in = example("pendulum-d");
    const CliResult r = cli({q("explore"), q(in), q("--points"), q("300"), q("--save"), q(path("out.xml"))});
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_EQ(field(r.out, "points"), "300");
    EXPECT_EQ(field(r.out, "recorded_steps"), "300");
    EXPECT_EQ(modelOf(*open(path("out.xml")), "PendulumBaseModel")->recordedSteps(), 300);
    // A second run adds to the trace it finds.
    const CliResult again =
        cli({q("explore"), q(path("out.xml")), q("--points"), q("50"), q("--save"), q(path("more.xml"))});
    ASSERT_EQ(again.rc, 0) << again.err;
    EXPECT_EQ(modelOf(*open(path("more.xml")), "PendulumBaseModel")->recordedSteps(), 350);
    // The input was not touched.
    EXPECT_EQ(modelOf(*open(in), "PendulumBaseModel")->recordedSteps(), 0);
}

TEST_F(TrainExploreCli, WithoutSaveNothingIsWritten) {
    example("pendulum-d");
    const QStringList before = QDir(dir_.path()).entryList(QDir::Files);
    const CliResult r = cli({q("explore"), q(path("pendulum-d.xml")), q("--points"), q("20")});
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_EQ(field(r.out, "points"), "20");
    EXPECT_EQ(QDir(dir_.path()).entryList(QDir::Files), before);
}

TEST_F(TrainExploreCli, KatanaArmRecordsReachingMovements) {
    const std::string out = explored("katana-ik", 200);
    auto root = open(out);
    EXPECT_EQ(modelOf(*root, "KatanaBaseModel")->recordedSteps(), 200);
    // The same seed gives the same movements, another seed others.
    const CliResult same = cli({q("explore"), q(path("katana-ik.xml")), q("--points"), q("200"), q("--seed"), q("1"),
                                q("--save"), q(path("same.xml"))});
    const CliResult other = cli({q("explore"), q(path("katana-ik.xml")), q("--points"), q("200"), q("--seed"), q("2"),
                                 q("--save"), q(path("other.xml"))});
    ASSERT_EQ(same.rc, 0) << same.err;
    ASSERT_EQ(other.rc, 0) << other.err;
    EXPECT_EQ(modelOf(*open(path("same.xml")), "KatanaBaseModel")->trace(), modelOf(*root, "KatanaBaseModel")->trace());
    EXPECT_NE(modelOf(*open(path("other.xml")), "KatanaBaseModel")->trace(),
              modelOf(*root, "KatanaBaseModel")->trace());
}

TEST_F(TrainExploreCli, TrainSavesTheTrainedTables) {
    const std::string data = explored("pendulum-d", 400);
    const CliResult r = cli({q("train"), q(data), q("--rounds"), q("2"), q("--save"), q(path("trained.xml"))});
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_EQ(field(r.out, "rounds"), "2");
    EXPECT_EQ(field(r.out, "steps_done"), "2");
    ASSERT_FALSE(field(r.out, "log_likelihood").empty()) << r.out;

    auto before = open(data);
    auto after = open(path("trained.xml"));
    GraphTrainer* trained = trainerOf(*after);
    EXPECT_EQ(trained->stepsDone(), 2);
    ASSERT_EQ(trained->logLikelihoodHistory().size(), 2u);
    EXPECT_DOUBLE_EQ(trained->logLikelihoodHistory().back(),
                     std::strtod(field(r.out, "log_likelihood").c_str(), nullptr));
    const auto* untrainedFactor = static_cast<FactorNode*>(before->findByType(QStringLiteral("FactorNode")).front());
    const auto* trainedFactor = static_cast<FactorNode*>(after->findByType(QStringLiteral("FactorNode")).front());
    EXPECT_NE(untrainedFactor->table(), trainedFactor->table());
    // Without --rounds the trainer's own `rounds` parameter counts.
    const CliResult byParameter = cli({q("train"), q(data)});
    ASSERT_EQ(byParameter.rc, 0) << byParameter.err;
    EXPECT_EQ(field(byParameter.out, "rounds"), std::to_string(trainerOf(*before)->rounds()));
}

TEST_F(TrainExploreCli, TrainsTheOtherShippedTrainers) {
    for (const char* name : {"pendulum-e", "katana-ik"}) {
        const std::string data = explored(name, 300);
        const CliResult r =
            cli({q("train"), q(data), q("--rounds"), q("2"), q("--save"), q(path(std::string(name) + "-t.xml"))});
        ASSERT_EQ(r.rc, 0) << name << ": " << r.err;
        EXPECT_EQ(trainerOf(*open(path(std::string(name) + "-t.xml")))->stepsDone(), 2) << name;
    }
}

TEST_F(TrainExploreCli, SeveralTrainersOrModelsNeedAName) {
    const std::string f = example("pendulum-f");
    CliResult r = cli({q("train"), q(f), q("--rounds"), q("1")});
    EXPECT_EQ(r.rc, 2);
    ASSERT_EQ(lines(r.err).size(), 1u) << r.err;
    EXPECT_NE(r.err.find("pendulum-f.xml: the setup holds 6 GraphTrainers ("), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("choose one with --trainer NAME"), std::string::npos) << r.err;
    r = cli({q("explore"), q(f), q("--points"), q("5")});
    EXPECT_EQ(r.rc, 2);
    EXPECT_NE(r.err.find("choose one with --model NAME"), std::string::npos) << r.err;

    auto root = open(f);
    const QString trainer = trainerOf(*root)->name();
    const QString model = trainerOf(*root)->dataModel()->name();
    r = cli({q("explore"), q(f), q("--points"), q("100"), q("--model"), model, q("--save"), q(path("f1.xml"))});
    ASSERT_EQ(r.rc, 0) << r.err;
    r = cli({q("train"), q(path("f1.xml")), q("--trainer"), trainer, q("--rounds"), q("1")});
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_EQ(field(r.out, "trainer"), trainer.toStdString());
}

TEST_F(TrainExploreCli, SetupWithoutTrainerOrExplorableSourceIsRefused) {
    const std::string setup = example("default");
    CliResult r = cli({q("train"), q(setup)});
    EXPECT_EQ(r.rc, 2);
    EXPECT_EQ(r.err, "fgcontrol-cli train: " + setup + ": the setup holds no GraphTrainer\n");
    r = cli({q("explore"), q(setup), q("--points"), q("5")});
    EXPECT_EQ(r.rc, 2);
    EXPECT_EQ(r.err, "fgcontrol-cli explore: " + setup +
                         ": the setup holds no explorable data source (a pendulum or a Katana arm)\n");
    // A trainer whose data model has no trace yet: one line naming the setup.
    r = cli({q("train"), q(example("pendulum-d"))});
    EXPECT_EQ(r.rc, 2);
    ASSERT_EQ(lines(r.err).size(), 1u) << r.err;
    EXPECT_NE(r.err.find(path("pendulum-d.xml") + ": "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("no data points"), std::string::npos) << r.err;
    // Bad option values.
    r = cli({q("train"), q(setup), q("--rounds"), q("0")});
    EXPECT_EQ(r.rc, 2);
    EXPECT_NE(r.err.find("'--rounds'"), std::string::npos) << r.err;
    r = cli({q("explore"), q(setup)});
    EXPECT_EQ(r.rc, 2);
    EXPECT_NE(r.err.find("needs --points N"), std::string::npos) << r.err;
}

TEST_F(TrainExploreCli, UsageNamesTheNewCommands) {
    const CliResult top = cli({q("--help")});
    ASSERT_EQ(top.rc, 0);
    for (const char* line : {"  train SETUP.xml [--rounds N] [--trainer NAME] [--save OUT.xml]\n",
                             "  explore SETUP.xml --points N [--model NAME] [--save OUT.xml]\n",
                             "  import-csv SETUP.xml [--model NAME] TRACE.csv [--clamp] [--save OUT.xml]\n",
                             "  export-csv SETUP.xml [--model NAME] OUT.csv\n", "130 train or explore\n"})
        EXPECT_NE(top.out.find(line), std::string::npos) << line;
    for (const char* command : {"train", "explore", "import-csv", "export-csv"}) {
        const CliResult r = cli({q(command), q("--help")});
        EXPECT_EQ(r.rc, 0) << command;
        EXPECT_EQ(r.out.rfind(std::string("usage: fgcontrol-cli ") + command + " SETUP.xml", 0), 0u) << r.out;
    }
}

TEST_F(TrainExploreCli, ProgressLinesComeAtEveryTenth) {
    const std::string data = explored("pendulum-d", 100);
    const CliResult r = cli({q("train"), q(data), q("--rounds"), q("20")});
    ASSERT_EQ(r.rc, 0) << r.err;
    int progressLines = 0;
    for (const std::string& line : lines(r.err))
        if (line.find(" rounds (") != std::string::npos) ++progressLines;
    EXPECT_EQ(progressLines, 10) << r.err;  // 2, 4, ..., 20 of 20
    EXPECT_NE(r.err.find("  20/20 rounds (100 %)"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\r'), std::string::npos);  // no bar: not a terminal
}

TEST_F(TrainExploreCli, CtrlCDuringTrainingSavesTheRoundsDone) {
    const std::string data = explored("pendulum-d", 200);
    Cli::ProgressReport::setObserverForTests([](int done, int) {
        if (done == 3) std::raise(SIGINT);
    });
    const CliResult r = cli({q("train"), q(data), q("--rounds"), q("10"), q("--save"), q(path("stopped.xml"))});
    EXPECT_EQ(r.rc, Cli::exitInterrupted) << r.err;
    EXPECT_EQ(field(r.out, "rounds"), "3");
    EXPECT_NE(
        r.err.find("fgcontrol-cli train: interrupted after 3 of 10 rounds; the setup with those rounds is saved as " +
                   path("stopped.xml")),
        std::string::npos)
        << r.err;
    auto saved = open(path("stopped.xml"));
    EXPECT_EQ(trainerOf(*saved)->stepsDone(), 3);
    EXPECT_EQ(trainerOf(*saved)->logLikelihoodHistory().size(), 3u);
}

TEST_F(TrainExploreCli, CtrlCDuringExplorationKeepsThePointsRecorded) {
    const std::string setup = example("pendulum-d");
    Cli::ProgressReport::setObserverForTests([](int done, int) {
        if (done == 300) std::raise(SIGINT);
    });
    const CliResult r = cli({q("explore"), q(setup), q("--points"), q("1000"), q("--save"), q(path("part.xml"))});
    EXPECT_EQ(r.rc, Cli::exitInterrupted) << r.err;
    EXPECT_EQ(field(r.out, "points"), "300");  // batches of 10
    EXPECT_NE(r.err.find("interrupted after 300 of 1000 points"), std::string::npos) << r.err;
    EXPECT_EQ(modelOf(*open(path("part.xml")), "PendulumBaseModel")->recordedSteps(), 300);
}

TEST_F(TrainExploreCli, CtrlCWithoutSaveWritesNothing) {
    const std::string setup = example("katana-ik");
    const QStringList before = QDir(dir_.path()).entryList(QDir::Files);
    Cli::ProgressReport::setObserverForTests([](int done, int) {
        if (done == 40) std::raise(SIGINT);
    });
    const CliResult r = cli({q("explore"), q(setup), q("--points"), q("400")});
    EXPECT_EQ(r.rc, Cli::exitInterrupted) << r.err;
    EXPECT_NE(r.err.find("interrupted after 40 of 400 points; nothing was written (no --save)"), std::string::npos)
        << r.err;
    EXPECT_EQ(QDir(dir_.path()).entryList(QDir::Files), before);
}

TEST_F(TrainExploreCli, SigintToTheProgramStopsItAndKeepsWhatWasRecorded) {
    const std::string setup = example("katana-ik");
    const int points = 2000000;  // seconds of work, in batches of 20000
    QProcess cli;
    cli.start(QStringLiteral(FGC_CLI),
              {q("explore"), q(setup), q("--points"), QString::number(points), q("--save"), q(path("part.xml"))});
    ASSERT_TRUE(cli.waitForStarted());
    // The first line comes once Ctrl-C is taken over.
    QByteArray err;
    while (!err.contains("point(s)\n") && cli.state() == QProcess::Running) {
        cli.waitForReadyRead(1000);
        err += cli.readAllStandardError();
    }
    ASSERT_EQ(::kill(static_cast<pid_t>(cli.processId()), SIGINT), 0);
    ASSERT_TRUE(cli.waitForFinished(60000));
    err += cli.readAllStandardError();
    EXPECT_EQ(cli.exitStatus(), QProcess::NormalExit) << err.toStdString();
    EXPECT_EQ(cli.exitCode(), Cli::exitInterrupted) << err.toStdString();
    const int recorded = std::atoi(field(cli.readAllStandardOutput().toStdString(), "points").c_str());
    EXPECT_GT(recorded, 0);
    EXPECT_LT(recorded, points);
    EXPECT_EQ(recorded % 20000, 0);  // whole batches
    EXPECT_TRUE(err.contains("interrupted after " + QByteArray::number(recorded) + " of 2000000 points; the setup"))
        << err.toStdString();
    EXPECT_EQ(modelOf(*open(path("part.xml")), "KatanaBaseModel")->recordedSteps(), recorded);
}

}  // namespace
