#pragma once

// Helpers shared by the test suites that save and load setups.

#include "framework/FWError.h"
#include "framework/FWSetupFile.h"

#include <functional>
#include <memory>
#include <string>

// Saves `root` to memory (XML and .data) and loads it back as a new setup.
inline std::unique_ptr<FWRoot> roundTrip(FWRoot& root) {
    auto loaded = FWSetupFile::fromXml(FWSetupFile::toXml(root), QStringLiteral("mem.xml"));
    FWSetupFile::dataFromBytes(*loaded, FWSetupFile::toData(root), QStringLiteral("mem.data"));
    return loaded;
}

// The FWError message `f` throws, or "(no error)".
inline std::string messageOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const FWError& e) {
        return e.what();
    }
    return "(no error)";
}
