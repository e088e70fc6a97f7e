#include "framework/FWParameterSnapshot.h"

#include "framework/FWSerializable.h"

class FWParameterSnapshot::Archive : public FWParameterSynchronizationInterface {
public:
    Archive(std::map<QString, Value>& values, bool applying) : applying_(applying), values_(values) {}

    bool isLoading() const override { return false; }
    int openSection(const QString& name) override {
        path_.push_back(name);
        return ARCHIVE_OK;
    }
    void closeSection() override {
        if (!path_.isEmpty()) path_.removeLast();
    }
    void synchronize(const QString& n, bool& v, const FWParameterOptions&) override { sync(n, v); }
    void synchronize(const QString& n, int& v, const FWParameterOptions&) override { sync(n, v); }
    void synchronize(const QString& n, qint64& v, const FWParameterOptions&) override { sync(n, v); }
    void synchronize(const QString& n, double& v, const FWParameterOptions&) override { sync(n, v); }
    void synchronize(const QString&, QString&, const FWParameterOptions&) override {}
    void synchronize(const QString&, QPointF&, const FWParameterOptions&) override {}
    void synchronize(const QString&, QSizeF&, const FWParameterOptions&) override {}
    void synchronize(const QString&, QStringList&, const FWParameterOptions&) override {}
    void synchronize(const QString& n, std::vector<int>& v, const FWParameterOptions&) override { sync(n, v); }
    void synchronize(const QString& n, std::vector<double>& v, const FWParameterOptions&) override { sync(n, v); }
    void synchronize(const QString&, FWSerializableReference&, const FWParameterOptions&) override {}
    void synchronizeEnum(const QString& n, int& v, const QStringList&, const FWParameterOptions&) override {
        sync(n, v);
    }
    void synchronizeArray(const QString& n, std::vector<double>& v, std::size_t expected) override {
        if (applying_) {
            auto it = values_.find(key(n));
            if (it == values_.end()) return;
            const auto* stored = std::get_if<std::vector<double>>(&it->second);
            if (stored && stored->size() == expected) v = *stored;
        } else {
            values_[key(n)] = v;
        }
    }
    using FWParameterSynchronizationInterface::synchronize;

private:
    QString key(const QString& name) const { return path_.join(QLatin1Char('/')) + QLatin1Char('/') + name; }
    template <class T>
    void sync(const QString& name, T& value) {
        if (!applying_) {
            values_[key(name)] = value;
            return;
        }
        auto it = values_.find(key(name));
        if (it == values_.end()) return;
        if (const T* stored = std::get_if<T>(&it->second)) value = *stored;
    }

    bool applying_;
    QStringList path_;
    std::map<QString, Value>& values_;
};

FWParameterSnapshot FWParameterSnapshot::of(FWSerializable* source) {
    FWParameterSnapshot snapshot;
    Archive archive(snapshot.values_, false);
    source->serializeParameters(archive);
    return snapshot;
}

void FWParameterSnapshot::applyTo(FWSerializable* target) const {
    std::map<QString, Value> values = values_;  // the archive reads only
    Archive archive(values, true);
    target->serializeParameters(archive);
}
