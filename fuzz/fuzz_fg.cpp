// libFuzzer target for the .fg reader and writer: any input must either be
// rejected with an FWError or give a valid model that survives a
// write/read round trip unchanged.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

#include "factorgraph/io/FgFormat.h"

namespace {

[[noreturn]] void fail(const std::string& what) {
    std::fprintf(stderr, "fuzz_fg: %s\n", what.c_str());
    std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // Small limits: the point is the parser, not allocating gigabytes.
    ReadLimits limits;
    limits.maxFactorEntries = 1 << 16;
    limits.maxTotalEntries = 1 << 18;

    DiscreteModel model;
    try {
        std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
        model = readFg(in, "fuzz.fg", limits);
    } catch (const FWError&) {
        return 0;
    }
    try {
        model.validate();
    } catch (const FWError& e) {
        fail(std::string("the reader produced an invalid model: ") + e.what());
    }
    for (bool onlyNonZeros : {false, true}) {
        FgWriteOptions options;
        options.onlyNonZeros = onlyNonZeros;
        std::ostringstream out;
        writeFg(out, model, options);
        DiscreteModel again;
        try {
            std::istringstream in(out.str());
            again = readFg(in, "rewritten.fg", limits);
        } catch (const FWError& e) {
            fail(std::string("cannot re-read what was written: ") + e.what() + "\n" + out.str());
        }
        std::string difference;
        if (!sameModel(model, again, &difference)) fail("round trip changed the model: " + difference);
    }
    return 0;
}
