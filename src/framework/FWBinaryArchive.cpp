#include "framework/FWBinaryArchive.h"

#include "framework/FWError.h"
#include "framework/FWParameterCheck.h"
#include "framework/FWSerializableReference.h"

#include <QtEndian>

#include <cmath>
#include <cstring>

const char* FWBinaryTag::name(quint8 tag) {
    switch (tag) {
    case Bool: return "bool";
    case Int: return "int";
    case Int64: return "int64";
    case Double: return "double";
    case String: return "string";
    case Point: return "point";
    case Size: return "size";
    case Strings: return "strings";
    case Ints: return "ints";
    case Doubles: return "doubles";
    case Reference: return "reference";
    case Enum: return "enum";
    case SectionOpen: return "section";
    case SectionClose: return "end of section";
    default: return "unknown";
    }
}

// ---------------------------------------------------------------- saving

template <class T>
void FWBinarySavingArchive::put(T value) {
    T le = qToLittleEndian(value);
    payload_.append(reinterpret_cast<const char*>(&le), sizeof le);
}

template <>
void FWBinarySavingArchive::put<double>(double value) {
    quint64 bits;
    std::memcpy(&bits, &value, sizeof bits);
    put<quint64>(bits);
}

void FWBinarySavingArchive::putString(const QString& s) {
    const QByteArray utf8 = s.toUtf8();
    put<quint32>(static_cast<quint32>(utf8.size()));
    payload_.append(utf8);
}

void FWBinarySavingArchive::header(quint8 tag, const QString& name) {
    put<quint8>(tag);
    putString(name);
}

int FWBinarySavingArchive::openSection(const QString& name) {
    header(FWBinaryTag::SectionOpen, name);
    return ARCHIVE_OK;
}

void FWBinarySavingArchive::closeSection() { put<quint8>(FWBinaryTag::SectionClose); }

void FWBinarySavingArchive::synchronize(const QString& name, bool& value, const FWParameterOptions&) {
    header(FWBinaryTag::Bool, name);
    put<quint8>(value ? 1 : 0);
}
void FWBinarySavingArchive::synchronize(const QString& name, int& value, const FWParameterOptions&) {
    header(FWBinaryTag::Int, name);
    put<qint32>(value);
}
void FWBinarySavingArchive::synchronize(const QString& name, qint64& value, const FWParameterOptions&) {
    header(FWBinaryTag::Int64, name);
    put<qint64>(value);
}
void FWBinarySavingArchive::synchronize(const QString& name, double& value, const FWParameterOptions&) {
    header(FWBinaryTag::Double, name);
    put<double>(value);
}
void FWBinarySavingArchive::synchronize(const QString& name, QString& value, const FWParameterOptions&) {
    header(FWBinaryTag::String, name);
    putString(value);
}
void FWBinarySavingArchive::synchronize(const QString& name, QPointF& value, const FWParameterOptions&) {
    header(FWBinaryTag::Point, name);
    put<double>(value.x());
    put<double>(value.y());
}
void FWBinarySavingArchive::synchronize(const QString& name, QSizeF& value, const FWParameterOptions&) {
    header(FWBinaryTag::Size, name);
    put<double>(value.width());
    put<double>(value.height());
}
void FWBinarySavingArchive::synchronize(const QString& name, QStringList& value, const FWParameterOptions&) {
    header(FWBinaryTag::Strings, name);
    put<quint64>(static_cast<quint64>(value.size()));
    for (const QString& s : value) putString(s);
}
void FWBinarySavingArchive::synchronize(const QString& name, std::vector<int>& value, const FWParameterOptions&) {
    header(FWBinaryTag::Ints, name);
    put<quint64>(value.size());
    for (int v : value) put<qint32>(v);
}
void FWBinarySavingArchive::synchronize(const QString& name, std::vector<double>& value, const FWParameterOptions&) {
    header(FWBinaryTag::Doubles, name);
    put<quint64>(value.size());
    const int start = payload_.size();
    payload_.resize(start + static_cast<int>(value.size() * sizeof(double)));
    if (Q_BYTE_ORDER == Q_LITTLE_ENDIAN) {
        if (!value.empty()) std::memcpy(payload_.data() + start, value.data(), value.size() * sizeof(double));
    } else {
        payload_.resize(start);
        for (double v : value) put<double>(v);
    }
}
void FWBinarySavingArchive::synchronize(const QString& name, FWSerializableReference& value, const FWParameterOptions&) {
    header(FWBinaryTag::Reference, name);
    put<qint64>(value.idForSaving());
}
void FWBinarySavingArchive::synchronizeEnum(const QString& name, int& value, const QStringList& valueNames,
                                            const FWParameterOptions&) {
    header(FWBinaryTag::Enum, name);
    putString((value >= 0 && value < valueNames.size()) ? valueNames[value] : QString::number(value));
}
void FWBinarySavingArchive::synchronizeArray(const QString& name, std::vector<double>& value, std::size_t) {
    synchronize(name, value);
}

// ---------------------------------------------------------------- loading

FWBinaryLoadingArchive::FWBinaryLoadingArchive(QByteArray payload, std::string fileName, qint64 baseOffset,
                                               qint64 objectId, QString objectType)
    : payload_(std::move(payload)),
      fileName_(std::move(fileName)),
      baseOffset_(baseOffset),
      objectId_(objectId),
      objectType_(std::move(objectType)) {
    parse();
}

void FWBinaryLoadingArchive::fail(qint64 payloadOffset, const QString& parameter, const std::string& problem) const {
    FWError::Location where;
    where.file = fileName_;
    where.byteOffset = baseOffset_ + payloadOffset;
    where.objectId = objectId_;
    where.objectType = objectType_.toStdString();
    where.parameter = parameter.toStdString();
    throw FWError(problem, where);
}

template <class T>
T FWBinaryLoadingArchive::get(qint64 offset) const {
    T v;
    std::memcpy(&v, payload_.constData() + offset, sizeof v);
    return qFromLittleEndian(v);
}

template <>
double FWBinaryLoadingArchive::get<double>(qint64 offset) const {
    const quint64 bits = get<quint64>(offset);
    double v;
    std::memcpy(&v, &bits, sizeof v);
    return v;
}

QString FWBinaryLoadingArchive::getString(qint64 offset, qint64 length) const {
    return QString::fromUtf8(payload_.constData() + offset, static_cast<int>(length));
}

QString FWBinaryLoadingArchive::key(const QString& name) const {
    return sections_.isEmpty() ? name : sections_.join(QLatin1Char('/')) + QLatin1Char('/') + name;
}

void FWBinaryLoadingArchive::parse() {
    const qint64 size = payload_.size();
    qint64 pos = 0;
    QStringList path;
    // Every length is checked against what is left before it is used.
    auto need = [&](qint64 bytes, const QString& what) {
        if (bytes < 0 || bytes > size - pos)
            fail(pos, what, "block ends early: " + std::to_string(bytes) + " more bytes needed, " +
                                std::to_string(size - pos) + " left");
    };
    auto readName = [&](const QString& context) {
        need(4, context);
        const qint64 length = get<quint32>(pos);
        pos += 4;
        need(length, context);
        const QString s = getString(pos, length);
        pos += length;
        return s;
    };
    while (pos < size) {
        const qint64 entryStart = pos;
        const quint8 tag = get<quint8>(pos);
        pos += 1;
        if (tag == FWBinaryTag::SectionClose) {
            if (path.isEmpty()) fail(entryStart, QString(), "end of section without an open section");
            path.removeLast();
            continue;
        }
        if (tag < FWBinaryTag::Bool || tag > FWBinaryTag::SectionOpen)
            fail(entryStart, QString(), "unknown entry type " + std::to_string(tag));
        const QString name = readName(QString());
        if (tag == FWBinaryTag::SectionOpen) {
            path << name;
            continue;
        }
        Entry e{tag, pos, 0};
        switch (tag) {
        case FWBinaryTag::Bool: need(1, name); pos += 1; break;
        case FWBinaryTag::Int: need(4, name); pos += 4; break;
        case FWBinaryTag::Int64:
        case FWBinaryTag::Double:
        case FWBinaryTag::Reference: need(8, name); pos += 8; break;
        case FWBinaryTag::Point:
        case FWBinaryTag::Size: need(16, name); pos += 16; break;
        case FWBinaryTag::String:
        case FWBinaryTag::Enum: {
            need(4, name);
            e.count = get<quint32>(pos);
            pos += 4;
            e.valueOffset = pos;
            need(e.count, name);
            pos += e.count;
            break;
        }
        case FWBinaryTag::Strings: {
            need(8, name);
            const quint64 n = get<quint64>(pos);
            pos += 8;
            // Each string needs at least its 4-byte length.
            if (n > static_cast<quint64>(size - pos) / 4)
                fail(entryStart, name, "string list claims " + std::to_string(n) + " items, more than the block holds");
            e.count = static_cast<qint64>(n);
            e.valueOffset = pos;
            for (quint64 i = 0; i < n; ++i) {
                need(4, name);
                const qint64 length = get<quint32>(pos);
                pos += 4;
                need(length, name);
                pos += length;
            }
            break;
        }
        case FWBinaryTag::Ints:
        case FWBinaryTag::Doubles: {
            need(8, name);
            const quint64 n = get<quint64>(pos);
            pos += 8;
            const quint64 width = tag == FWBinaryTag::Ints ? 4 : 8;
            if (n > static_cast<quint64>(size - pos) / width)
                fail(entryStart, name,
                     "array claims " + std::to_string(n) + " entries, more than the " + std::to_string(size - pos) +
                         " bytes left in the block");
            e.count = static_cast<qint64>(n);
            e.valueOffset = pos;
            pos += static_cast<qint64>(n * width);
            break;
        }
        default: break;
        }
        const QString k = path.isEmpty() ? name : path.join(QLatin1Char('/')) + QLatin1Char('/') + name;
        if (entries_.count(k)) fail(entryStart, name, "entry appears twice in the block");
        entries_[k] = e;
    }
    if (!path.isEmpty()) fail(size, QString(), "block ends inside section '" + path.last().toStdString() + "'");
}

const FWBinaryLoadingArchive::Entry* FWBinaryLoadingArchive::find(const QString& name, quint8 tag) const {
    auto it = entries_.find(key(name));
    if (it == entries_.end()) return nullptr;
    if (it->second.tag != tag)
        fail(it->second.valueOffset, name,
             std::string("expected a ") + FWBinaryTag::name(tag) + ", found a " + FWBinaryTag::name(it->second.tag));
    return &it->second;
}

void FWBinaryLoadingArchive::checkRange(const Entry& e, const QString& name, double value,
                                        const FWParameterOptions& options) const {
    const bool bounded = std::isfinite(options.minimum) || std::isfinite(options.maximum);
    if (std::isnan(value) ? bounded : (value < options.minimum || value > options.maximum))
        fail(e.valueOffset, name,
             "value " + FWParameterCheck::number(value) + " is outside the allowed range [" +
                 FWParameterCheck::number(options.minimum) + ", " + FWParameterCheck::number(options.maximum) + "]");
}

int FWBinaryLoadingArchive::openSection(const QString& name) {
    const QString prefix = key(name) + QLatin1Char('/');
    auto it = entries_.lower_bound(prefix);
    if (it == entries_.end() || !it->first.startsWith(prefix)) return ARCHIVE_SECTION_MISSING;
    sections_ << name;
    return ARCHIVE_OK;
}

void FWBinaryLoadingArchive::closeSection() {
    if (!sections_.isEmpty()) sections_.removeLast();
}

void FWBinaryLoadingArchive::synchronize(const QString& name, bool& value, const FWParameterOptions&) {
    if (const Entry* e = find(name, FWBinaryTag::Bool)) value = get<quint8>(e->valueOffset) != 0;
}
void FWBinaryLoadingArchive::synchronize(const QString& name, int& value, const FWParameterOptions& options) {
    if (const Entry* e = find(name, FWBinaryTag::Int)) {
        const int v = get<qint32>(e->valueOffset);
        checkRange(*e, name, v, options);
        value = v;
    }
}
void FWBinaryLoadingArchive::synchronize(const QString& name, qint64& value, const FWParameterOptions& options) {
    if (const Entry* e = find(name, FWBinaryTag::Int64)) {
        const qint64 v = get<qint64>(e->valueOffset);
        checkRange(*e, name, static_cast<double>(v), options);
        value = v;
    }
}
void FWBinaryLoadingArchive::synchronize(const QString& name, double& value, const FWParameterOptions& options) {
    if (const Entry* e = find(name, FWBinaryTag::Double)) {
        const double v = get<double>(e->valueOffset);
        checkRange(*e, name, v, options);
        value = v;
    }
}
void FWBinaryLoadingArchive::synchronize(const QString& name, QString& value, const FWParameterOptions&) {
    if (const Entry* e = find(name, FWBinaryTag::String)) value = getString(e->valueOffset, e->count);
}
void FWBinaryLoadingArchive::synchronize(const QString& name, QPointF& value, const FWParameterOptions&) {
    if (const Entry* e = find(name, FWBinaryTag::Point))
        value = QPointF(get<double>(e->valueOffset), get<double>(e->valueOffset + 8));
}
void FWBinaryLoadingArchive::synchronize(const QString& name, QSizeF& value, const FWParameterOptions&) {
    if (const Entry* e = find(name, FWBinaryTag::Size))
        value = QSizeF(get<double>(e->valueOffset), get<double>(e->valueOffset + 8));
}
void FWBinaryLoadingArchive::synchronize(const QString& name, QStringList& value, const FWParameterOptions&) {
    const Entry* e = find(name, FWBinaryTag::Strings);
    if (!e) return;
    QStringList list;
    qint64 pos = e->valueOffset;
    for (qint64 i = 0; i < e->count; ++i) {
        const qint64 length = get<quint32>(pos);
        list << getString(pos + 4, length);
        pos += 4 + length;
    }
    value = list;
}
void FWBinaryLoadingArchive::synchronize(const QString& name, std::vector<int>& value, const FWParameterOptions& options) {
    const Entry* e = find(name, FWBinaryTag::Ints);
    if (!e) return;
    std::vector<int> v(static_cast<std::size_t>(e->count));
    for (qint64 i = 0; i < e->count; ++i) {
        v[static_cast<std::size_t>(i)] = get<qint32>(e->valueOffset + 4 * i);
        checkRange(*e, name, v[static_cast<std::size_t>(i)], options);
    }
    value = std::move(v);
}
void FWBinaryLoadingArchive::synchronize(const QString& name, std::vector<double>& value,
                                         const FWParameterOptions& options) {
    const Entry* e = find(name, FWBinaryTag::Doubles);
    if (!e) return;
    std::vector<double> v(static_cast<std::size_t>(e->count));
    if (Q_BYTE_ORDER == Q_LITTLE_ENDIAN) {
        if (!v.empty()) std::memcpy(v.data(), payload_.constData() + e->valueOffset, v.size() * sizeof(double));
    } else {
        for (qint64 i = 0; i < e->count; ++i) v[static_cast<std::size_t>(i)] = get<double>(e->valueOffset + 8 * i);
    }
    if (std::isfinite(options.minimum) || std::isfinite(options.maximum))
        for (double x : v) checkRange(*e, name, x, options);
    value = std::move(v);
}
void FWBinaryLoadingArchive::synchronize(const QString& name, FWSerializableReference& value, const FWParameterOptions&) {
    if (const Entry* e = find(name, FWBinaryTag::Reference)) value.setPendingId(get<qint64>(e->valueOffset));
}
void FWBinaryLoadingArchive::synchronizeEnum(const QString& name, int& value, const QStringList& valueNames,
                                             const FWParameterOptions&) {
    const Entry* e = find(name, FWBinaryTag::Enum);
    if (!e) return;
    const QString text = getString(e->valueOffset, e->count);
    const int index = valueNames.indexOf(text);
    if (index < 0) fail(e->valueOffset, name, "unknown value '" + text.toStdString() + "'");
    value = index;
}
void FWBinaryLoadingArchive::synchronizeArray(const QString& name, std::vector<double>& value, std::size_t expectedSize) {
    const Entry* e = find(name, FWBinaryTag::Doubles);
    if (!e) return;
    // Checked before allocating: the structure (XML) fixes the size.
    if (!trustShapes_ && static_cast<quint64>(e->count) != expectedSize)
        fail(e->valueOffset, name,
             "stored array has " + std::to_string(e->count) + " entries, but its shape needs " +
                 std::to_string(expectedSize));
    synchronize(name, value);
}
