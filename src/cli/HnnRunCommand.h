#pragma once

#include <QJsonObject>
#include <QString>

#include <QJsonArray>

#include <iosfwd>
#include <utility>
#include <vector>

class HnnExperiment;

// The HNN part of `fgcontrol-cli run` and the `merge` command.
namespace Cli {

struct HnnRunOptions {
    int worlds = -1;          // --worlds N: the first N only
    int shard = 0, shards = 1;  // --shard I/N
    int threads = 0;          // --threads N (0: every core)
    QString exportPolicy;     // --export-policy DIR
    bool quiet = false;
    QString logPrefix;        // before every progress line ("rank 1: " under mpirun)
};

// "I/N" with 0 <= I < N; throws the CLI's bad-value error otherwise.
void parseShard(const QString& text, int& shard, int& shards);

// Runs one experiment and returns its report:
// {"name", "type", "metrics", "worlds": [per world], "shard": "I/N"}.
QJsonObject runHnnExperiment(HnnExperiment& experiment, const HnnRunOptions& options, std::ostream& err);

// The HNN reports of the parts of one run (the shards of `merge`, the ranks
// of an mpirun launch) put together: per experiment name, in the order the
// names first appear, the worlds of every part in index order and the
// metrics recomputed over them exactly as one run would (seconds: the sum
// over the parts), without "shard". Each part is a name for messages (its
// file, its rank) and its "experiments" list; entries without "worlds" (not
// HNN experiments) are skipped. Throws FWError when a world is in two parts.
QJsonArray mergeHnnReports(const std::vector<std::pair<QString, QJsonArray>>& parts);

}  // namespace Cli
