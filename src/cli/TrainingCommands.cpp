// train and explore: the long headless jobs on any setup, with progress on
// stderr and Ctrl-C keeping what was done (CliProgress).
#include "cli/CliCommands.h"

#include "cli/CliOptions.h"
#include "cli/CliProgress.h"

#include "datasources/DataModel.h"
#include "datasources/ExplorableSource.h"
#include "framework/FWError.h"
#include "framework/FWRoot.h"
#include "framework/FWSetupFile.h"
#include "trainers/GraphTrainer.h"

#include <QByteArray>

#include <algorithm>
#include <limits>
#include <ostream>
#include <random>
#include <sstream>

namespace Cli {

namespace {

const char trainUsage[] =
    "usage: fgcontrol-cli train SETUP.xml [--rounds N] [--trainer NAME] [--save OUT.xml] [--no-data]\n"
    "  Trains the setup's GraphTrainer (--trainer NAME: the one of that name, needed when the\n"
    "  setup has several) for N rounds (default: the trainer's `rounds` parameter) on its data\n"
    "  model's trace, and prints the rounds done, the log-likelihood of the last round (before\n"
    "  its update, as the trainer's history holds it) and the trainer's rounds done in total.\n"
    "  --save OUT.xml  write the trained setup as OUT.xml and OUT.data; without it nothing is\n"
    "                  written (a trial run)\n"
    "  Progress goes to stderr. Ctrl-C stops within a few data points: the round in progress is\n"
    "  dropped (nothing of it is applied), the rounds before it are kept and saved with --save;\n"
    "  exit status 130.\n";

const char exploreUsage[] =
    "usage: fgcontrol-cli explore SETUP.xml --points N [--model NAME] [--seed S] [--save OUT.xml]\n"
    "                             [--no-data]\n"
    "  Appends N data points to the trace of the setup's explorable data source (--model NAME:\n"
    "  the one of that name, needed when there are several): a pendulum runs the exploration\n"
    "  function of section 3.2.2 (with its explorationSeed and visit histogram), a Katana arm\n"
    "  records reaching movements from where it stands (--seed S, default 1, seeds them).\n"
    "  --save OUT.xml  write the setup with the longer trace as OUT.xml and OUT.data; without\n"
    "                  it nothing is written (a trial run)\n"
    "  Progress goes to stderr. Ctrl-C stops after the current batch of points (at most a\n"
    "  hundredth of N); the points recorded until then are kept and saved with --save; exit\n"
    "  status 130.\n";

std::string s(const QString& q) { return q.toStdString(); }

std::string number(double v) { return QByteArray::number(v, 'g', 10).toStdString(); }

QString fileOption(const ParsedOptions& options, const char* name) {
    if (options.has(QLatin1String(name)) && options.value(QLatin1String(name)).isEmpty())
        throwBadValue(QLatin1String(name), "", "a file name");
    return options.value(QLatin1String(name));
}

// The error of a setup's object, with the setup file as the place.
[[noreturn]] void rethrowInSetup(const FWError& e, const QString& setup) {
    FWError::Location where;
    where.file = s(setup);
    throw e.within(where);
}

// Saves the setup if asked and says what became of the work; returns the
// exit status for a run that did `done` of `asked` units.
int conclude(FWRoot& root, const QString& saveAs, const char* command, const std::string& units, int done, int asked,
             bool interrupted, const std::string& result, std::ostream& out, std::ostream& err) {
    std::string wrote;
    if (!saveAs.isEmpty()) {
        const QString data = FWSetupFile::dataPathFor(saveAs);
        FWSetupFile::save(root, saveAs, data);
        wrote = "wrote " + s(saveAs) + " and " + s(data) + "\n";
    }
    out << result << wrote;
    if (!interrupted) return exitOk;
    err << "fgcontrol-cli " << command << ": interrupted after " << done << " of " << asked << " " << units << "; "
        << (saveAs.isEmpty() ? std::string("nothing was written (no --save)")
                             : "the setup with those " + units + " is saved as " + s(saveAs))
        << "\n";
    return exitInterrupted;
}

}  // namespace

int train(const QStringList& args, std::ostream& out, std::ostream& err) {
    const ParsedOptions options = parseOptions(QStringLiteral("train"), args,
                                               {{QStringLiteral("--rounds"), OptionSpec::Kind::Value},
                                                {QStringLiteral("--trainer"), OptionSpec::Kind::Value},
                                                {QStringLiteral("--save"), OptionSpec::Kind::Value},
                                                {QStringLiteral("--no-data"), OptionSpec::Kind::Flag}});
    if (options.helpRequested()) {
        out << trainUsage;
        return exitOk;
    }
    if (options.positional().size() != 1) {
        err << "fgcontrol-cli train: needs exactly one SETUP.xml (fgcontrol-cli train --help shows the usage)\n";
        return exitBadInput;
    }
    const QString setup = options.positional().front();
    const QString saveAs = fileOption(options, "--save");
    int rounds = -1;
    if (options.has(QStringLiteral("--rounds")))
        rounds =
            static_cast<int>(parseIntegerValue(QStringLiteral("--rounds"), options.text(QStringLiteral("--rounds")), 1,
                                               std::numeric_limits<int>::max(), "a positive integer"));
    if (options.has(QStringLiteral("--trainer")) && options.value(QStringLiteral("--trainer")).isEmpty())
        throwBadValue(QStringLiteral("--trainer"), "", "a GraphTrainer name");

    std::unique_ptr<FWRoot> root = openSetup(setup, options.has(QStringLiteral("--no-data")), QString(), err).root;
    auto* trainer =
        static_cast<GraphTrainer*>(chooseObject(root->findByType(QStringLiteral("GraphTrainer")), "GraphTrainer",
                                                options.value(QStringLiteral("--trainer")), "--trainer", setup));
    if (rounds < 0) rounds = std::max(1, trainer->rounds());

    std::vector<GraphTrainer::RoundReport> reports;
    bool interrupted = false;
    try {
        trainer->validate();
        InterruptScope interrupt;
        ProgressReport progress(err, "rounds", rounds, ProgressReport::isTerminal(err));
        err << "training '" << s(trainer->name()) << "': " << rounds << " round(s)\n";
        reports = trainer->train(
            rounds,
            [&](const GraphTrainer::RoundReport& r, int round, int) {
                progress.update(round, "log-likelihood " + number(r.logLikelihood));
            },
            &InterruptScope::flag());
        progress.finish();
        interrupted = InterruptScope::stopRequested() && static_cast<int>(reports.size()) < rounds;
    } catch (const FWError& e) {
        rethrowInSetup(e, setup);
    }
    std::ostringstream result;
    result << "trainer\t" << s(trainer->name()) << "\n"
           << "rounds\t" << reports.size() << "\n";
    if (!reports.empty())
        result << "log_likelihood\t" << QByteArray::number(reports.back().logLikelihood, 'g', 17).toStdString() << "\n";
    result << "steps_done\t" << trainer->stepsDone() << "\n";
    return conclude(*root, saveAs, "train", "rounds", static_cast<int>(reports.size()), rounds, interrupted,
                    result.str(), out, err);
}

int explore(const QStringList& args, std::ostream& out, std::ostream& err) {
    const ParsedOptions options = parseOptions(QStringLiteral("explore"), args,
                                               {{QStringLiteral("--points"), OptionSpec::Kind::Value},
                                                {QStringLiteral("--model"), OptionSpec::Kind::Value},
                                                {QStringLiteral("--seed"), OptionSpec::Kind::Value},
                                                {QStringLiteral("--save"), OptionSpec::Kind::Value},
                                                {QStringLiteral("--no-data"), OptionSpec::Kind::Flag}});
    if (options.helpRequested()) {
        out << exploreUsage;
        return exitOk;
    }
    if (options.positional().size() != 1) {
        err << "fgcontrol-cli explore: needs exactly one SETUP.xml (fgcontrol-cli explore --help shows the usage)\n";
        return exitBadInput;
    }
    if (!options.has(QStringLiteral("--points"))) {
        err << "fgcontrol-cli explore: needs --points N (fgcontrol-cli explore --help shows the usage)\n";
        return exitBadInput;
    }
    const QString setup = options.positional().front();
    const QString saveAs = fileOption(options, "--save");
    const int points =
        static_cast<int>(parseIntegerValue(QStringLiteral("--points"), options.text(QStringLiteral("--points")), 1,
                                           std::numeric_limits<int>::max(), "a positive integer"));
    long long seed = 1;
    if (options.has(QStringLiteral("--seed")))
        seed = parseIntegerValue(QStringLiteral("--seed"), options.text(QStringLiteral("--seed")), 0,
                                 std::numeric_limits<qint64>::max(), "a non-negative integer");
    if (options.has(QStringLiteral("--model")) && options.value(QStringLiteral("--model")).isEmpty())
        throwBadValue(QStringLiteral("--model"), "", "a data model name");

    std::unique_ptr<FWRoot> root = openSetup(setup, options.has(QStringLiteral("--no-data")), QString(), err).root;
    std::vector<FWSerializable*> explorable;
    for (FWSerializable* o : root->findByType(QStringLiteral("DataModel")))
        if (dynamic_cast<ExplorableSource*>(o)) explorable.push_back(o);
    const QString wanted = options.value(QStringLiteral("--model"));
    if (!wanted.isEmpty() &&
        std::none_of(explorable.begin(), explorable.end(), [&](FWSerializable* o) { return o->name() == wanted; }))
        for (FWSerializable* o : root->findByType(QStringLiteral("DataModel")))
            if (o->name() == wanted)
                throw FWError(s(setup) + ": data model '" + s(wanted) + "' is a " + s(o->getType()) +
                              ", which cannot explore (a pendulum or a Katana arm can)");
    FWSerializable* chosen =
        chooseObject(explorable, "explorable data source (a pendulum or a Katana arm)", wanted, "--model", setup);
    auto* source = dynamic_cast<ExplorableSource*>(chosen);
    auto* model = static_cast<DataModel*>(chosen);
    if (!source->explorationUsesSeed() && options.has(QStringLiteral("--seed")))
        throw FWError(s(setup) + ": --seed is for a Katana arm; " + s(model->getType()) + " '" + s(model->name()) +
                      "' explores with its explorationSeed parameter");

    const int stepsBefore = model->recordedSteps();
    bool interrupted = false;
    try {
        source->prepareExploration();
        InterruptScope interrupt;
        ProgressReport progress(err, "points", points, ProgressReport::isTerminal(err));
        err << s(source->explorationVerb()) << " '" << s(model->name()) << "': " << points << " point(s)\n";
        // Batches: Ctrl-C is looked at between them. Each batch has its own
        // seed, drawn from --seed (for the sources that use one).
        const int batch = std::max(1, (points + 99) / 100);
        std::mt19937_64 seeds(static_cast<std::uint64_t>(seed));
        int done = 0;
        while (done < points && !InterruptScope::stopRequested()) {
            const int now = std::min(batch, points - done);
            const int got = source->explorePoints(now, static_cast<qint64>(seeds() >> 1));
            if (got < now)
                throw FWError("exploration stopped after " + std::to_string(done + got) + " of " +
                                  std::to_string(points) + " points: " + s(source->explorationStatus()),
                              model->errorLocation());
            done += got;
            progress.update(done);
        }
        progress.finish();
        interrupted = done < points;
    } catch (const FWError& e) {
        // A dead device keeps what it recorded: with --save it is written.
        if (saveAs.isEmpty() || model->recordedSteps() == stepsBefore) rethrowInSetup(e, setup);
        std::string saved = "; the setup with the " + std::to_string(model->recordedSteps() - stepsBefore) +
                            " point(s) recorded so far is saved as " + s(saveAs);
        try {
            FWSetupFile::save(*root, saveAs, FWSetupFile::dataPathFor(saveAs));
        } catch (const FWError& saving) {
            saved = "; saving the setup failed too: " + std::string(saving.what());
        }
        rethrowInSetup(FWError(e.problem() + saved, e.where()), setup);
    }
    const int recorded = model->recordedSteps() - stepsBefore;
    std::ostringstream result;
    result << "model\t" << s(model->name()) << "\n"
           << "points\t" << recorded << "\n"
           << "recorded_steps\t" << model->recordedSteps() << "\n";
    return conclude(*root, saveAs, "explore", "points", recorded, points, interrupted, result.str(), out, err);
}

}  // namespace Cli
