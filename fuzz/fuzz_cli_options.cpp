// libFuzzer target for fgcontrol-cli's option parser: the input is split at
// NUL bytes into arguments and parsed against a spec with flags and valued
// options. It must either throw FWError (with a one-line message) or return
// options that obey the parser's rules; it must never crash.
#include "cli/CliOptions.h"
#include "framework/FWError.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {
const std::vector<Cli::OptionSpec>& spec() {
    static const std::vector<Cli::OptionSpec> options = {
        {QStringLiteral("--results"), Cli::OptionSpec::Kind::Value},
        {QStringLiteral("--targets"), Cli::OptionSpec::Kind::Value},
        {QStringLiteral("--method"), Cli::OptionSpec::Kind::Value},
        {QStringLiteral("--quiet"), Cli::OptionSpec::Kind::Flag},
        {QStringLiteral("--no-data"), Cli::OptionSpec::Kind::Flag},
    };
    return options;
}

[[noreturn]] void broken(const char* rule) {
    std::fprintf(stderr, "fuzz_cli_options: %s\n", rule);
    std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    QStringList args;
    std::size_t start = 0;
    for (std::size_t i = 0; i <= size; ++i) {
        if (i == size || data[i] == 0) {
            args << QString::fromUtf8(reinterpret_cast<const char*>(data) + start, static_cast<int>(i - start));
            start = i + 1;
        }
    }
    try {
        const Cli::ParsedOptions parsed = Cli::parseOptions(QStringLiteral("fuzz"), args, spec());
        // Flags carry no value; nothing outside the spec is reported.
        for (const Cli::OptionSpec& o : spec())
            if (o.kind == Cli::OptionSpec::Kind::Flag && parsed.has(o.name) && !parsed.value(o.name).isEmpty())
                broken("a flag has a value");
        if (parsed.has(QStringLiteral("--unknown"))) broken("an unknown option was accepted");
        if (parsed.positional().size() > args.size()) broken("more positional arguments than arguments");
        // Numbers parse strictly or throw.
        if (parsed.has(QStringLiteral("--targets"))) {
            try {
                const long long n = Cli::parseIntegerValue(QStringLiteral("--targets"), parsed.text(QStringLiteral("--targets")),
                                                           1, 1000, "1..1000");
                if (n < 1 || n > 1000) broken("an integer outside its range was accepted");
            } catch (const FWError& e) {
                if (std::strchr(e.what(), '\n')) broken("a message spans lines");
            }
        }
    } catch (const FWError& e) {
        if (std::strchr(e.what(), '\n')) broken("a message spans lines");
    }
    return 0;
}
