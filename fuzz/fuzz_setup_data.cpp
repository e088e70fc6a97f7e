// libFuzzer target for the .data loader: the input is applied to the
// default example setup. It must be refused with an FWError — leaving the
// setup's data exactly as it was — or applied completely.
#include "examplemodule/Foo.h"
#include "framework/FWError.h"
#include "framework/FWSetupFile.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace {
std::unique_ptr<FWRoot> setup;
QByteArray original;
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    Foo keepTheExampleModuleLinked;
    setup = FWSetupFile::load(QStringLiteral(FGC_SOURCE_DIR "/examples/default.xml"));
    original = FWSetupFile::toData(*setup);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const QByteArray bytes(reinterpret_cast<const char*>(data), static_cast<int>(size));
    try {
        FWSetupFile::dataFromBytes(*setup, bytes, QStringLiteral("fuzz.data"), nullptr,
                                   FWSetupFile::RevisionCheck::SetupOnly);
    } catch (const FWError&) {
        if (FWSetupFile::toData(*setup) != original) {
            std::fprintf(stderr, "fuzz_setup_data: a refused file changed the setup\n");
            std::abort();
        }
        return 0;
    }
    // Accepted: put the original data back for the next input.
    FWSetupFile::dataFromBytes(*setup, original, QStringLiteral("original.data"));
    return 0;
}
