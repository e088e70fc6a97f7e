#include "SineWaveSource.h"

#include "framework/FWParameterSynchronizationInterface.h"
#include "framework/FWSerializableFactory.h"

#include <cmath>

REGISTER_SERIALIZABLE(SineWaveSource, DataModel)

SineWaveSource::SineWaveSource(const QString& name, FWSerializable* parent) : DataModel(name, parent) {}

void SineWaveSource::serializeParameters(FWParameterSynchronizationInterface& archive) {
    DataModel::serializeParameters(archive);
    if (archive.openSection(QStringLiteral("SineWaveSource")) == ARCHIVE_OK) {
        archive.synchronize(QStringLiteral("frequency"), frequency, FWParameterOptions::range(0, 1000));
        archive.synchronize(QStringLiteral("amplitude"), amplitude, FWParameterOptions::range(0, 1e6));
        archive.synchronize(QStringLiteral("steps"), steps, FWParameterOptions::range(0, 100000));
        archive.closeSection();
    }
}

void SineWaveSource::establishConnections() {
    DataModel::establishConnections();
    if (recordedSteps() == 0) produce();
}

void SineWaveSource::produce() {
    clearTrace();
    const double pi = std::acos(-1.0);
    for (int step = 0; step < steps; ++step) {
        const double t = step * stepSeconds();
        appendDataPoint({t, amplitude * std::sin(2 * pi * frequency * t)});
    }
}
