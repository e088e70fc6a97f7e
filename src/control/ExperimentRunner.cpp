#include "control/ExperimentRunner.h"

#include "framework/FWError.h"
#include "storage/AtomicFile.h"

#include <QByteArray>
#include <QDir>

#include <algorithm>
#include <string_view>

void writeRunFile(const QString& path, const QByteArray& text) {
    writeFileAtomically(path.toStdString(), std::string_view(text.constData(), static_cast<std::size_t>(text.size())));
}

QString makeRunFolder(const QString& path) {
    if (!QDir().mkpath(path)) throw FWError(path.toStdString() + ": cannot create the directory");
    return path;
}

QString runFileStem(const QString& experimentName) {
    QString stem = experimentName;
    stem.replace(QLatin1Char(' '), QLatin1Char('_'));
    return stem;
}

QJsonArray ExperimentRunner::merge(const std::vector<std::pair<QString, QJsonArray>>&) const { return {}; }

ExperimentRunners& ExperimentRunners::instance() {
    static ExperimentRunners runners;
    return runners;
}

bool ExperimentRunners::add(const ExperimentRunner* runner) {
    const QString type = runner->experimentClass();
    if (find(type)) {
        if (transactionStart_) conflicts_.append(type);
        return false;
    }
    runners_.push_back(runner);
    return true;
}

const ExperimentRunner* ExperimentRunners::find(const QString& experimentClass) const {
    const auto it = std::find_if(runners_.begin(), runners_.end(),
                                 [&](const ExperimentRunner* r) { return r->experimentClass() == experimentClass; });
    return it == runners_.end() ? nullptr : *it;
}

FWPluginHost::Registry ExperimentRunners::pluginRegistry() {
    FWPluginHost::Registry r;
    r.begin = [] {
        ExperimentRunners& self = instance();
        self.transactionStart_ = self.runners_.size();
        self.conflicts_.clear();
    };
    r.conflicts = [] { return instance().conflicts_; };
    r.commit = [] { instance().transactionStart_.reset(); };
    r.rollback = [] {
        ExperimentRunners& self = instance();
        if (self.transactionStart_) self.runners_.resize(*self.transactionStart_);
        self.transactionStart_.reset();
        self.conflicts_.clear();
    };
    return r;
}
