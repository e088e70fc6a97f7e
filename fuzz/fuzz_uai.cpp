// libFuzzer target for the .uai and .evid readers. The input is a .uai file,
// optionally followed by a NUL byte and an .evid file. A model that parses
// must be valid, survive a .uai round trip unchanged and a .fg round trip
// with the same tables; evidence that parses against it must convert.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "factorgraph/io/FgFormat.h"
#include "factorgraph/io/UaiFormat.h"

namespace {

[[noreturn]] void fail(const std::string& what) {
    std::fprintf(stderr, "fuzz_uai: %s\n", what.c_str());
    std::abort();
}

// What a .fg round trip should give: .fg only knows variables that some
// factor uses, so the unused ones drop out and the rest are renumbered
// (their labels "0", "1", ... keep the index order).
DiscreteModel withoutUnusedVariables(const DiscreteModel& m) {
    std::vector<int> newIndex(m.variables.size(), -1);
    for (const DiscreteFactor& f : m.factors)
        for (int v : f.variables) newIndex[static_cast<std::size_t>(v)] = 0;
    DiscreteModel r;
    for (std::size_t v = 0; v < m.variables.size(); ++v) {
        if (newIndex[v] < 0) continue;
        newIndex[v] = static_cast<int>(r.variables.size());
        r.variables.push_back(m.variables[v]);
    }
    r.factors = m.factors;
    for (DiscreteFactor& f : r.factors)
        for (int& v : f.variables) v = newIndex[static_cast<std::size_t>(v)];
    return r;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string input(reinterpret_cast<const char*>(data), size);
    const std::size_t nul = input.find('\0');
    const std::string uaiText = input.substr(0, nul);
    const bool hasEvid = nul != std::string::npos;
    const std::string evidText = hasEvid ? input.substr(nul + 1) : std::string();

    ReadLimits limits;
    limits.maxFactorEntries = 1 << 16;
    limits.maxTotalEntries = 1 << 18;

    if (hasEvid) {
        try {
            std::istringstream in(evidText);
            readUaiEvid(in, "fuzz.evid");
        } catch (const FWError&) {
        }
    }

    DiscreteModel model;
    try {
        std::istringstream in(uaiText);
        model = readUai(in, "fuzz.uai", limits);
    } catch (const FWError&) {
        return 0;
    }
    try {
        model.validate();
    } catch (const FWError& e) {
        fail(std::string("the reader produced an invalid model: ") + e.what());
    }

    {
        std::ostringstream out;
        writeUai(out, model);
        DiscreteModel again;
        try {
            std::istringstream in(out.str());
            again = readUai(in, "rewritten.uai", limits);
        } catch (const FWError& e) {
            fail(std::string("cannot re-read the written .uai: ") + e.what());
        }
        std::string difference;
        if (!sameModel(model, again, &difference)) fail(".uai round trip changed the model: " + difference);
    }
    {
        std::ostringstream out;
        writeFg(out, model);
        DiscreteModel again;
        try {
            std::istringstream in(out.str());
            again = readFg(in, "rewritten.fg", limits);
        } catch (const FWError& e) {
            fail(std::string("cannot re-read the written .fg: ") + e.what());
        }
        std::string difference;
        if (!sameModel(withoutUnusedVariables(model), again, &difference))
            fail(".fg round trip changed the model: " + difference);
    }

    if (hasEvid) {
        StateEvidence states;
        try {
            std::istringstream in(evidText);
            states = readUaiEvid(in, "fuzz.evid", model);
        } catch (const FWError&) {
            return 0;
        }
        try {
            const Evidence evidence = evidenceFromStates(states, model);
            if (evidence.size() != model.variables.size()) fail("evidence has the wrong size");
        } catch (const FWError& e) {
            fail(std::string("checked evidence does not convert: ") + e.what());
        }
    }
    return 0;
}
