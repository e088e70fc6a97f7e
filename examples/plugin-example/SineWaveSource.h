#pragma once

#include "datasources/DataModel.h"

// A data source that produces its own trace: `steps` data points of a sine
// wave, quantities t (seconds) and value, made when the setup is loaded with
// an empty trace (a recorded trace in the .data file is kept).
class SineWaveSource : public DataModel {
public:
    explicit SineWaveSource(const QString& name = QString(), FWSerializable* parent = nullptr);
    QString getType() const override { return QStringLiteral("SineWaveSource"); }
    QStringList quantities() const override { return {QStringLiteral("t"), QStringLiteral("value")}; }
    void serializeParameters(FWParameterSynchronizationInterface& archive) override;
    void establishConnections() override;

    // Replaces the trace by `steps` points of amplitude * sin(2 pi f t).
    void produce();

    double frequency = 1.0;  // Hz
    double amplitude = 1.0;
    int steps = 20;
};
