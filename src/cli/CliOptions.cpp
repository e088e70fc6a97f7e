#include "cli/CliOptions.h"

#include "framework/FWError.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace Cli {

namespace {

const OptionSpec* find(const std::vector<OptionSpec>& spec, const QString& name) {
    for (const OptionSpec& o : spec)
        if (o.name == name) return &o;
    return nullptr;
}

bool looksLikeOption(const QString& word) { return word.size() > 1 && word.startsWith(QLatin1Char('-')); }

}  // namespace

QString ParsedOptions::value(const QString& name) const {
    const auto it = values_.find(name);
    return it == values_.end() ? QString() : it->second;
}

ParsedOptions parseOptions(const QString& command, const QStringList& args, const std::vector<OptionSpec>& spec) {
    const std::string prefix;  // the caller names the command
    const std::string seeHelp = " (fgcontrol-cli " + command.toStdString() + " --help shows the usage)";
    ParsedOptions parsed;
    for (int i = 0; i < args.size(); ++i) {
        const QString& word = args[i];
        if (word == QLatin1String("--help") || word == QLatin1String("-h")) {
            parsed.help_ = true;
            continue;
        }
        if (word == QLatin1String("--")) {  // everything after is positional
            for (++i; i < args.size(); ++i) parsed.positional_ << args[i];
            break;
        }
        if (!looksLikeOption(word)) {
            parsed.positional_ << word;
            continue;
        }
        const int eq = word.indexOf(QLatin1Char('='));
        const bool inlineValue = word.startsWith(QLatin1String("--")) && eq > 2;
        const QString name = inlineValue ? word.left(eq) : word;
        const OptionSpec* option = find(spec, name);
        if (!option) throw FWError(prefix + "unknown option '" + name.toStdString() + "'" + seeHelp);
        if (parsed.values_.count(name))
            throw FWError(prefix + "option " + name.toStdString() + " given twice");
        if (option->kind == OptionSpec::Kind::Flag) {
            if (inlineValue) throw FWError(prefix + "option " + name.toStdString() + " takes no value");
            parsed.values_[name] = QString();
            continue;
        }
        if (inlineValue) {
            parsed.values_[name] = word.mid(eq + 1);
        } else if (i + 1 < args.size() && !find(spec, args[i + 1]) && args[i + 1] != QLatin1String("--help")) {
            parsed.values_[name] = args[++i];
        } else {
            throw FWError(prefix + "option " + name.toStdString() + " needs a value" + seeHelp);
        }
    }
    return parsed;
}

void throwBadValue(const QString& option, const std::string& value, const std::string& expected) {
    FWErrorLocation where;
    where.parameter = option.toStdString();
    throw FWError("bad value '" + value + "' (expected " + expected + ")", where);
}

double parseDoubleValue(const QString& option, const std::string& text, const std::string& expected) {
    if (text.empty()) throwBadValue(option, text, expected);
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (*end != '\0' || errno == ERANGE || !std::isfinite(v)) throwBadValue(option, text, expected);
    return v;
}

long long parseIntegerValue(const QString& option, const std::string& text, long long lo, long long hi,
                            const std::string& expected) {
    if (text.empty()) throwBadValue(option, text, expected);
    errno = 0;
    char* end = nullptr;
    const long long v = std::strtoll(text.c_str(), &end, 10);
    if (*end != '\0' || errno == ERANGE || v < lo || v > hi) throwBadValue(option, text, expected);
    return v;
}

}  // namespace Cli
