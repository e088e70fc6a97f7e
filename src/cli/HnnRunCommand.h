#pragma once

#include <QJsonObject>
#include <QString>

#include <iosfwd>

class HnnExperiment;

// The HNN part of `fgcontrol-cli run` and the `merge` command.
namespace Cli {

struct HnnRunOptions {
    int worlds = -1;          // --worlds N: the first N only
    int shard = 0, shards = 1;  // --shard I/N
    int threads = 0;          // --threads N (0: every core)
    QString exportPolicy;     // --export-policy DIR
    bool quiet = false;
};

// "I/N" with 0 <= I < N; throws the CLI's bad-value error otherwise.
void parseShard(const QString& text, int& shard, int& shards);

// Runs one experiment and returns its report:
// {"name", "type", "metrics", "worlds": [per world], "shard": "I/N"}.
QJsonObject runHnnExperiment(HnnExperiment& experiment, const HnnRunOptions& options, std::ostream& err);

}  // namespace Cli
