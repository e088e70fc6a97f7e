#pragma once

#include <QString>
#include <QStringList>

#include <map>
#include <string>
#include <vector>

// The one option parser of fgcontrol-cli: every command declares its options
// and gets the same rules. "--name VALUE" and "--name=VALUE" are the same; a
// missing value (the option is the last word, or the next word is another
// option), an unknown option, a value given to a flag and an option given
// twice are each an FWError with one line that names the command and the
// option.
namespace Cli {

struct OptionSpec {
    enum class Kind { Flag, Value };
    QString name;  // "--results"
    Kind kind;
};

class ParsedOptions {
public:
    bool has(const QString& name) const { return values_.count(name) > 0; }
    // The option's value ("" for a flag or an absent option).
    QString value(const QString& name) const;
    std::string text(const QString& name) const { return value(name).toStdString(); }
    const QStringList& positional() const { return positional_; }
    bool helpRequested() const { return help_; }

private:
    friend ParsedOptions parseOptions(const QString&, const QStringList&, const std::vector<OptionSpec>&);
    std::map<QString, QString> values_;
    QStringList positional_;
    bool help_ = false;
};

// `command` ("run") is for messages. "--help" and "-h" set helpRequested().
// A lone "-" is positional (it is not an option). Throws FWError.
ParsedOptions parseOptions(const QString& command, const QStringList& args, const std::vector<OptionSpec>& spec);

// "parameter '<option>': bad value '<value>' (expected <expected>)", as an FWError.
[[noreturn]] void throwBadValue(const QString& option, const std::string& value, const std::string& expected);

// Strict numbers for option values: the whole text must be the number.
double parseDoubleValue(const QString& option, const std::string& text, const std::string& expected);
long long parseIntegerValue(const QString& option, const std::string& text, long long lo, long long hi,
                            const std::string& expected);

}  // namespace Cli
