// libFuzzer target for the setup XML loader: any input must either be
// refused with an FWError or load into a setup whose saved form loads again
// and saves to the same bytes.
#include "factorgraph/FactorNode.h"
#include "framework/FWError.h"
#include "framework/FWSetupFile.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    // The point is the parser, not allocating gigabytes for a legal table.
    FactorNode::setMaxTableEntries(1 << 16);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const QByteArray xml(reinterpret_cast<const char*>(data), static_cast<int>(size));
    std::unique_ptr<FWRoot> root;
    try {
        root = FWSetupFile::fromXml(xml, QStringLiteral("fuzz.xml"));
    } catch (const FWError&) {
        return 0;
    }
    const QByteArray saved = FWSetupFile::toXml(*root);
    std::unique_ptr<FWRoot> again;
    try {
        again = FWSetupFile::fromXml(saved, QStringLiteral("resaved.xml"));
    } catch (const FWError& e) {
        std::fprintf(stderr, "fuzz_setup_xml: a saved setup does not load: %s\n", e.what());
        std::abort();
    }
    if (FWSetupFile::toXml(*again) != saved) {
        std::fprintf(stderr, "fuzz_setup_xml: resaving is not stable\n");
        std::abort();
    }
    return 0;
}
