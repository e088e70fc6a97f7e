#pragma once

#include "framework/FWParameterSynchronizationInterface.h"

#include <QString>
#include <QStringList>

#include <map>
#include <variant>
#include <vector>

class FWSerializable;

// An object's numeric parameters, recorded and written back by (section,
// name): every number, flag, enum and number list, and bulk arrays of the
// expected size. Strings, points and links are left alone (the target keeps
// its own links). Both passes present themselves as saving archives, so no
// object takes its loading side path (relinking, resizing, ...). Used to
// copy a trainer's state from a worker's copy of the setup back into the
// setup, and to keep a state before and after an operation for undo.
class FWParameterSnapshot {
public:
    // Records `source`'s parameters.
    static FWParameterSnapshot of(FWSerializable* source);
    // Writes them into `target` (an object of the same class); parameters
    // the snapshot lacks keep their values.
    void applyTo(FWSerializable* target) const;
    bool operator==(const FWParameterSnapshot& o) const { return values_ == o.values_; }

private:
    using Value = std::variant<bool, int, qint64, double, std::vector<int>, std::vector<double>>;
    class Archive;
    std::map<QString, Value> values_;
};
