#pragma once

#include <QPointF>
#include <QSizeF>
#include <QString>
#include <QStringList>
#include <QVector>
#include <QtGlobal>

#include <limits>
#include <type_traits>
#include <vector>

class FWSerializableReference;

// Returned by openSection: ARCHIVE_OK means the section exists (loading) or
// was opened (saving) and must be closed with closeSection().
enum FWArchiveStatus { ARCHIVE_OK = 0, ARCHIVE_SECTION_MISSING = 1 };

// Extra facts about a parameter that archives enforce (ranges when loading)
// or show (the properties window greys out read-only values).
struct FWParameterOptions {
    double minimum = -std::numeric_limits<double>::infinity();
    double maximum = std::numeric_limits<double>::infinity();
    bool readOnly = false;

    static FWParameterOptions range(double lo, double hi) {
        FWParameterOptions o;
        o.minimum = lo;
        o.maximum = hi;
        return o;
    }
    static FWParameterOptions atLeast(double lo) {
        FWParameterOptions o;
        o.minimum = lo;
        return o;
    }
    static FWParameterOptions readOnlyValue() {
        FWParameterOptions o;
        o.readOnly = true;
        return o;
    }
};

// The abstract archive of §2.4.2: an object describes its state once, in
// serializeParameters / serializeData, by calling synchronize for each value.
// A saving archive reads the values, a loading archive writes them. The same
// calls feed the XML file, the binary .data file and the properties window.
class FWParameterSynchronizationInterface {
public:
    virtual ~FWParameterSynchronizationInterface() = default;

    virtual bool isLoading() const = 0;
    bool isSaving() const { return !isLoading(); }

    // Sections group parameters by the class that declares them (Fig. 2.4).
    virtual int openSection(const QString& name) = 0;
    virtual void closeSection() = 0;

    virtual void synchronize(const QString& name, bool& value, const FWParameterOptions& options = {}) = 0;
    virtual void synchronize(const QString& name, int& value, const FWParameterOptions& options = {}) = 0;
    virtual void synchronize(const QString& name, qint64& value, const FWParameterOptions& options = {}) = 0;
    virtual void synchronize(const QString& name, double& value, const FWParameterOptions& options = {}) = 0;
    virtual void synchronize(const QString& name, QString& value, const FWParameterOptions& options = {}) = 0;
    virtual void synchronize(const QString& name, QPointF& value, const FWParameterOptions& options = {}) = 0;
    virtual void synchronize(const QString& name, QSizeF& value, const FWParameterOptions& options = {}) = 0;
    virtual void synchronize(const QString& name, QStringList& value, const FWParameterOptions& options = {}) = 0;
    virtual void synchronize(const QString& name, std::vector<int>& value, const FWParameterOptions& options = {}) = 0;
    virtual void synchronize(const QString& name, std::vector<double>& value, const FWParameterOptions& options = {}) = 0;
    virtual void synchronize(const QString& name, FWSerializableReference& value, const FWParameterOptions& options = {}) = 0;

    // Enumerations are stored by name, so that reordering an enum never
    // changes the meaning of a file. `valueNames[i]` names the value i.
    virtual void synchronizeEnum(const QString& name, int& value, const QStringList& valueNames,
                                 const FWParameterOptions& options = {}) = 0;

    // Bulk arrays whose size is fixed by the structure (a factor table is the
    // product of its variables' state counts). A loading archive refuses a
    // stored array of any other size, before allocating anything.
    virtual void synchronizeArray(const QString& name, std::vector<double>& value, std::size_t expectedSize) = 0;

    template <class Enum, class = std::enable_if_t<std::is_enum<Enum>::value>>
    void synchronize(const QString& name, Enum& value, const QStringList& valueNames,
                     const FWParameterOptions& options = {}) {
        int v = static_cast<int>(value);
        synchronizeEnum(name, v, valueNames, options);
        value = static_cast<Enum>(v);
    }

    void synchronize(const QString& name, QVector<int>& value, const FWParameterOptions& options = {}) {
        std::vector<int> v(value.begin(), value.end());
        synchronize(name, v, options);
        if (isLoading()) value = QVector<int>(v.begin(), v.end());
    }
    void synchronize(const QString& name, QVector<double>& value, const FWParameterOptions& options = {}) {
        std::vector<double> v(value.begin(), value.end());
        synchronize(name, v, options);
        if (isLoading()) value = QVector<double>(v.begin(), v.end());
    }
};

// Declares every synchronize override in an archive class, so that the six
// archives list them once instead of six times.
#define FW_ARCHIVE_SYNCHRONIZE_OVERRIDES                                                                   \
    void synchronize(const QString& name, bool& value, const FWParameterOptions& options = {}) override;    \
    void synchronize(const QString& name, int& value, const FWParameterOptions& options = {}) override;     \
    void synchronize(const QString& name, qint64& value, const FWParameterOptions& options = {}) override;  \
    void synchronize(const QString& name, double& value, const FWParameterOptions& options = {}) override;  \
    void synchronize(const QString& name, QString& value, const FWParameterOptions& options = {}) override; \
    void synchronize(const QString& name, QPointF& value, const FWParameterOptions& options = {}) override; \
    void synchronize(const QString& name, QSizeF& value, const FWParameterOptions& options = {}) override;  \
    void synchronize(const QString& name, QStringList& value, const FWParameterOptions& options = {}) override; \
    void synchronize(const QString& name, std::vector<int>& value, const FWParameterOptions& options = {}) override; \
    void synchronize(const QString& name, std::vector<double>& value, const FWParameterOptions& options = {}) \
        override;                                                                                           \
    void synchronize(const QString& name, FWSerializableReference& value, const FWParameterOptions& options = {}) \
        override;                                                                                           \
    void synchronizeEnum(const QString& name, int& value, const QStringList& valueNames,                    \
                         const FWParameterOptions& options = {}) override;                                  \
    void synchronizeArray(const QString& name, std::vector<double>& value, std::size_t expectedSize) override; \
    using FWParameterSynchronizationInterface::synchronize;
