#include "framework/FWSetupFile.h"

#include "framework/FWAllocationBudget.h"
#include "framework/FWBinaryArchive.h"
#include "framework/FWError.h"
#include "framework/FWIdIndex.h"
#include "framework/FWMemoryLimits.h"
#include "framework/FWPluginHost.h"
#include "framework/FWQDomLoadingArchive.h"
#include "framework/FWQDomSavingArchive.h"
#include "framework/FWSerializableFactory.h"
#include "storage/AtomicFile.h"

#include <QDomDocument>
#include <QFile>
#include <QFileInfo>
#include <QUuid>
#include <QXmlStreamReader>
#include <QXmlStreamWriter>
#include <QtEndian>

#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <optional>
#include <set>

namespace {

const char rootTag[] = "fgcontrol-setup";
const char dataMagic[8] = {'\x89', 'F', 'G', 'C', 'D', 'A', 'T', 'A'};
const char applicationName[] = "FGControl " FGC_VERSION_STRING;

std::string str(const QString& s) { return s.toStdString(); }

FWError fileError(const QString& file, const std::string& problem) {
    FWError::Location where;
    where.file = str(file);
    return FWError(problem, where);
}

// ------------------------------------------------------------------ XML out

// QDom keeps attributes in a hash, so their order would change from run to
// run; this writer puts them in a fixed order so that saving the same setup
// twice gives the same bytes.
int attributeRank(const QString& name) {
    static const QStringList order = {"formatVersion", "application", "setupUid", "rootId", "type", "name",
                                      "id",            "class",       "key",      "x",      "y",    "width", "height"};
    const int i = order.indexOf(name);
    return i < 0 ? order.size() : i;
}

void writeElement(QXmlStreamWriter& out, const QDomElement& e) {
    out.writeStartElement(e.tagName());
    const QDomNamedNodeMap attributes = e.attributes();
    QStringList names;
    for (int i = 0; i < attributes.count(); ++i) names << attributes.item(i).nodeName();
    std::sort(names.begin(), names.end(), [](const QString& a, const QString& b) {
        const int ra = attributeRank(a), rb = attributeRank(b);
        return ra != rb ? ra < rb : a < b;
    });
    for (const QString& n : names) out.writeAttribute(n, e.attribute(n));
    for (QDomNode child = e.firstChild(); !child.isNull(); child = child.nextSibling()) {
        if (child.isElement())
            writeElement(out, child.toElement());
        else if (child.isText())
            out.writeCharacters(child.nodeValue());
    }
    out.writeEndElement();
}

void saveObject(QDomDocument& doc, QDomElement& parentElement, FWSerializable& object) {
    QDomElement e = doc.createElement(QStringLiteral("object"));
    e.setAttribute(QStringLiteral("type"), object.getType());
    e.setAttribute(QStringLiteral("name"), object.name());
    e.setAttribute(QStringLiteral("id"), QString::number(object.id()));
    parentElement.appendChild(e);
    FWQDomSavingArchive archive(doc, e);
    object.serializeParameters(archive);
    for (FWSerializable* child : object.children()) saveObject(doc, e, *child);
}

// ------------------------------------------------------------------- XML in

struct XmlLoader {
    QString file;
    std::set<qint64> ids;
    std::map<qint64, int> lineOfId;

    [[noreturn]] void fail(const QDomNode& node, const std::string& problem, qint64 objectId = -1,
                           const QString& type = QString()) const {
        FWError::Location where;
        where.file = str(file);
        where.line = node.lineNumber();
        where.column = node.columnNumber();
        where.objectId = objectId;
        where.objectType = str(type);
        throw FWError(problem, where);
    }

    void loadChildren(const QDomElement& element, FWSerializable& parent) {
        for (QDomElement child = element.firstChildElement(QStringLiteral("object")); !child.isNull();
             child = child.nextSiblingElement(QStringLiteral("object")))
            loadObject(child, parent);
    }

    void loadObject(const QDomElement& e, FWSerializable& parent) {
        const QString type = e.attribute(QStringLiteral("type"));
        if (type.isEmpty()) fail(e, "<object> has no 'type' attribute");
        FWSerializableFactory& factory = FWSerializableFactory::instance();
        // A program that loads its plugins on demand loads this class's now.
        if (!FWPluginHost::instance().ensureKnown(type)) {
            // A plugin that declares the class but was refused is named, so
            // that the user knows what to fix.
            const QString provider = FWPluginHost::instance().unloadedProviderOf(type);
            if (!provider.isEmpty())
                fail(e, "unknown type '" + str(type) + "': class " + str(type) + " is provided by plugin '" +
                            str(provider) + "', which is not loaded (see fgcontrol-cli plugins)");
            fail(e, "unknown type '" + str(type) + "': no loaded module provides class " + str(type) +
                        " (see fgcontrol-cli list-types and plugins)");
        }
        if (factory.isAbstract(type)) fail(e, "type '" + str(type) + "' is abstract and cannot be created");
        if (!e.hasAttribute(QStringLiteral("id"))) fail(e, "<object> of type " + str(type) + " has no 'id' attribute");
        bool ok = false;
        const qint64 id = e.attribute(QStringLiteral("id")).toLongLong(&ok);
        if (!ok || id <= 0)
            fail(e, "object id '" + str(e.attribute(QStringLiteral("id"))) + "' is not a positive integer", -1, type);
        if (!ids.insert(id).second) fail(e, "duplicate object id " + std::to_string(id), id, type);
        lineOfId[id] = e.lineNumber();

        std::unique_ptr<FWSerializable> made(factory.create(type, e.attribute(QStringLiteral("name")), nullptr));
        if (!made) fail(e, "could not create an object of type '" + str(type) + "'", id, type);
        if (!made->acceptsParent(parent))
            fail(e, "a " + str(type) + " cannot be placed inside a " + str(parent.getType()), id, type);
        FWSerializable* object = made.release();
        object->setParent(&parent);
        object->setId(id);
        FWQDomLoadingArchive archive(e, str(file), id, type);
        try {
            object->serializeParameters(archive);
        } catch (const FWError& error) {
            FWError::Location where;
            where.file = str(file);
            where.line = e.lineNumber();
            where.objectId = id;
            where.objectType = str(type);
            throw error.within(where);
        }
        loadChildren(e, *object);
    }
};

void establishAll(FWRoot& root, const XmlLoader& loader) {
    // Parents before children, in file order: a link may point anywhere,
    // because every object exists by now.
    root.forEachDescendant([&](FWSerializable* object) {
        try {
            object->establishConnections();
        } catch (const FWError& error) {
            FWError::Location where;
            where.file = str(loader.file);
            auto it = loader.lineOfId.find(object->id());
            if (it != loader.lineOfId.end()) where.line = it->second;
            where.objectId = object->id();
            where.objectType = str(object->getType());
            throw error.within(where);
        }
    });
}

// ------------------------------------------------------------------ .data

template <class T>
void put(QByteArray& out, T value) {
    T le = qToLittleEndian(value);
    out.append(reinterpret_cast<const char*>(&le), sizeof le);
}

quint32 crcOf(const QByteArray& bytes) {
    return static_cast<quint32>(crc32(crc32(0L, Z_NULL, 0), reinterpret_cast<const Bytef*>(bytes.constData()),
                                      static_cast<uInt>(bytes.size())));
}

struct DataBlock {
    qint64 id;
    QString type;
    QByteArray payload;
    qint64 payloadOffset;
};

class DataReader {
public:
    DataReader(const QByteArray& bytes, QString file) : bytes_(bytes), file_(std::move(file)) {}

    [[noreturn]] void fail(qint64 offset, const std::string& problem, qint64 objectId = -1) const {
        FWError::Location where;
        where.file = str(file_);
        where.byteOffset = offset;
        where.objectId = objectId;
        throw FWError(problem, where);
    }

    void need(qint64 n, const char* what) const {
        if (n < 0 || n > bytes_.size() - pos_)
            fail(pos_, std::string("file ends early: ") + what + " needs " + std::to_string(n) + " bytes, " +
                           std::to_string(bytes_.size() - pos_) + " left");
    }

    template <class T>
    T read(const char* what) {
        need(sizeof(T), what);
        T v;
        std::memcpy(&v, bytes_.constData() + pos_, sizeof v);
        pos_ += sizeof v;
        return qFromLittleEndian(v);
    }

    QString readString(const char* what, quint32 maxLength) {
        const quint32 n = read<quint32>(what);
        if (n > maxLength) fail(pos_ - 4, std::string(what) + " length " + std::to_string(n) + " is implausible");
        need(n, what);
        const QString s = QString::fromUtf8(bytes_.constData() + pos_, static_cast<int>(n));
        pos_ += n;
        return s;
    }

    struct Header {
        QString uid;
        QString revision;  // empty in version 1 files
        qint64 revisionOffset = -1;
    };

    Header readHeader(const QString& expectedUid) {
        need(8, "the magic number");
        if (std::memcmp(bytes_.constData(), dataMagic, 8) != 0) fail(0, "not an FGControl .data file (wrong magic number)");
        pos_ = 8;
        const quint32 version = read<quint32>("the format version");
        if (version == 0 || version > FWSetupFile::dataFormatVersion)
            fail(8, "unsupported .data format version " + std::to_string(version) + " (this FGControl reads up to " +
                        std::to_string(FWSetupFile::dataFormatVersion) + ")");
        Header header;
        const qint64 uidOffset = pos_;
        header.uid = readString("the setup id", 256);
        if (!expectedUid.isEmpty() && header.uid != expectedUid)
            fail(uidOffset, "this .data file belongs to another setup (setup id " + str(header.uid) + ", expected " +
                                str(expectedUid) + ")");
        if (version >= 2) {
            header.revisionOffset = pos_;
            header.revision = readString("the save revision", 256);
        }
        return header;
    }

    std::vector<DataBlock> readAll(const QString& expectedUid, const QString& expectedRevision) {
        const Header header = readHeader(expectedUid);
        if (!expectedRevision.isEmpty() && header.revision != expectedRevision)
            fail(header.revisionOffset < 0 ? 8 : header.revisionOffset,
                 "this .data file belongs to another save of the setup (revision " +
                     (header.revision.isEmpty() ? std::string("none") : str(header.revision)) + ", the XML names " +
                     str(expectedRevision) + ")");
        const quint32 count = read<quint32>("the block count");
        // The smallest block is 8 + 4 + 8 + 4 bytes: refuse counts the file cannot hold.
        if (count > static_cast<quint64>(bytes_.size() - pos_) / 24)
            fail(pos_ - 4, "block count " + std::to_string(count) + " is more than the file can hold");
        std::vector<DataBlock> blocks;
        blocks.reserve(count);
        std::set<qint64> seen;
        for (quint32 i = 0; i < count; ++i) {
            const qint64 blockStart = pos_;
            DataBlock b;
            b.id = read<qint64>("a block's object id");
            b.type = readString("a block's type name", 1024);
            const quint64 length = read<quint64>("a block's length");
            const quint32 crc = read<quint32>("a block's checksum");
            if (length > static_cast<quint64>(bytes_.size() - pos_))
                fail(blockStart, "block for object " + std::to_string(b.id) + " claims " + std::to_string(length) +
                                     " bytes, past the end of the file",
                     b.id);
            b.payloadOffset = pos_;
            // A view, not a copy: the file's bytes outlive the blocks.
            b.payload = QByteArray::fromRawData(bytes_.constData() + pos_, static_cast<int>(length));
            pos_ += static_cast<qint64>(length);
            if (crcOf(b.payload) != crc)
                fail(blockStart, "checksum mismatch in the block for object " + std::to_string(b.id) + " (" +
                                     str(b.type) + "): the file is damaged",
                     b.id);
            if (!seen.insert(b.id).second) fail(blockStart, "two blocks for object " + std::to_string(b.id), b.id);
            blocks.push_back(std::move(b));
        }
        if (pos_ != bytes_.size())
            fail(pos_, std::to_string(bytes_.size() - pos_) + " unexpected bytes after the last block");
        return blocks;
    }

private:
    const QByteArray& bytes_;
    QString file_;
    qint64 pos_ = 0;
};

QByteArray readWholeFile(const QString& path) {
    QFile f(path);
    if (!f.exists()) throw fileError(path, "file not found");
    if (!f.open(QIODevice::ReadOnly)) throw fileError(path, "cannot open: " + str(f.errorString()));
    QByteArray bytes = f.readAll();
    if (f.error() != QFileDevice::NoError) throw fileError(path, "cannot read: " + str(f.errorString()));
    return bytes;
}

// QDom builds its tree recursively: a document nested deeper than the stack
// allows would crash it. One non-recursive pass with the stricter stream
// reader refuses such a file first, and also what QDom would accept
// silently (an undeclared entity becomes an empty string there).
void checkXml(const QByteArray& xml, const QString& file) {
    QXmlStreamReader reader(xml);
    auto failHere = [&](const std::string& problem) {
        FWError::Location where;
        where.file = str(file);
        where.line = reader.lineNumber();
        where.column = reader.columnNumber();
        throw FWError(problem, where);
    };
    int depth = 0;
    while (!reader.atEnd()) {
        const QXmlStreamReader::TokenType token = reader.readNext();
        if (token == QXmlStreamReader::StartElement && ++depth > FWSetupFile::maxXmlDepth)
            failHere("elements nested deeper than " + std::to_string(FWSetupFile::maxXmlDepth) +
                     " levels (a setup needs far fewer; the file is damaged or not a setup)");
        if (token == QXmlStreamReader::EndElement) --depth;
    }
    if (reader.hasError()) {
        QString message = reader.errorString();
        if (message.endsWith(QLatin1Char('.'))) message.chop(1);
        failHere("malformed XML: " + str(message));
    }
}

}  // namespace

namespace FWSetupFile {

QString dataPathFor(const QString& xmlPath) {
    QFileInfo info(xmlPath);
    const QString base = info.suffix().compare(QLatin1String("xml"), Qt::CaseInsensitive) == 0
                             ? info.path() + QLatin1Char('/') + info.completeBaseName()
                             : xmlPath;
    return base + QStringLiteral(".data");
}

QByteArray toXml(FWRoot& root) {
    QDomDocument doc;
    QDomElement top = doc.createElement(QString::fromLatin1(rootTag));
    top.setAttribute(QStringLiteral("formatVersion"), xmlFormatVersion);
    top.setAttribute(QStringLiteral("application"), QString::fromLatin1(applicationName));
    top.setAttribute(QStringLiteral("setupUid"), root.setupUid());
    top.setAttribute(QStringLiteral("rootId"), QString::number(root.id()));
    if (!root.dataRevision().isEmpty()) top.setAttribute(QStringLiteral("dataRevision"), root.dataRevision());
    doc.appendChild(top);
    for (FWSerializable* child : root.children()) saveObject(doc, top, *child);
    QDomElement gui = doc.createElement(QStringLiteral("gui"));
    for (auto it = root.guiLayout().constBegin(); it != root.guiLayout().constEnd(); ++it) {
        QDomElement setting = doc.createElement(QStringLiteral("setting"));
        setting.setAttribute(QStringLiteral("key"), it.key());
        setting.appendChild(doc.createTextNode(it.value()));
        gui.appendChild(setting);
    }
    top.appendChild(gui);

    QByteArray bytes;
    QXmlStreamWriter out(&bytes);
    out.setAutoFormatting(true);
    out.setAutoFormattingIndent(1);
    out.writeStartDocument();
    writeElement(out, top);
    out.writeEndDocument();
    return bytes;
}

std::unique_ptr<FWRoot> fromXml(const QByteArray& xml, const QString& file) {
    checkXml(xml, file);
    QDomDocument doc;
    QString message;
    int line = 0, column = 0;
    if (!doc.setContent(xml, false, &message, &line, &column)) {
        FWError::Location where;
        where.file = str(file);
        where.line = line;
        where.column = column;
        throw FWError("malformed XML: " + str(message), where);
    }
    const QDomElement top = doc.documentElement();
    XmlLoader loader{file, {}, {}};
    if (top.tagName() != QLatin1String(rootTag))
        loader.fail(top, "expected a <" + std::string(rootTag) + "> document, found <" + str(top.tagName()) + ">");
    bool ok = false;
    const int version = top.attribute(QStringLiteral("formatVersion")).toInt(&ok);
    if (!ok || version < 1) loader.fail(top, "missing or invalid formatVersion attribute");
    if (version > xmlFormatVersion)
        loader.fail(top, "format version " + std::to_string(version) +
                             " was written by a newer FGControl; this one reads up to version " +
                             std::to_string(xmlFormatVersion));

    // Objects allocate their tables as they are linked: the whole file gets
    // one budget, checked before each allocation.
    FWAllocationBudget budget(FWMemoryLimits::maxEntriesPerFile());
    auto root = std::make_unique<FWRoot>();
    if (top.hasAttribute(QStringLiteral("setupUid"))) root->setSetupUid(top.attribute(QStringLiteral("setupUid")));
    root->setDataRevision(top.attribute(QStringLiteral("dataRevision")));
    if (top.hasAttribute(QStringLiteral("rootId"))) {
        const qint64 rootId = top.attribute(QStringLiteral("rootId")).toLongLong(&ok);
        if (!ok || rootId <= 0) loader.fail(top, "rootId is not a positive integer");
        root->setId(rootId);
        loader.ids.insert(rootId);
    }
    loader.loadChildren(top, *root);
    {
        const FWIdIndex index(*root);
        establishAll(*root, loader);
    }

    const QDomElement gui = top.firstChildElement(QStringLiteral("gui"));
    for (QDomElement s = gui.firstChildElement(QStringLiteral("setting")); !s.isNull();
         s = s.nextSiblingElement(QStringLiteral("setting")))
        root->guiLayout().insert(s.attribute(QStringLiteral("key")), s.text());
    return root;
}

QByteArray toData(FWRoot& root) {
    QByteArray body;
    quint32 count = 0;
    root.forEachDescendant([&](FWSerializable* object) {
        FWBinarySavingArchive archive;
        object->serializeData(archive);
        if (archive.payload().isEmpty()) return;
        put<qint64>(body, object->id());
        const QByteArray type = object->getType().toUtf8();
        put<quint32>(body, static_cast<quint32>(type.size()));
        body.append(type);
        put<quint64>(body, static_cast<quint64>(archive.payload().size()));
        put<quint32>(body, crcOf(archive.payload()));
        body.append(archive.payload());
        ++count;
    });
    QByteArray out(dataMagic, 8);
    put<quint32>(out, dataFormatVersion);
    const QByteArray uid = root.setupUid().toUtf8();
    put<quint32>(out, static_cast<quint32>(uid.size()));
    out.append(uid);
    const QByteArray revision = root.dataRevision().toUtf8();
    put<quint32>(out, static_cast<quint32>(revision.size()));
    out.append(revision);
    put<quint32>(out, count);
    out.append(body);
    return out;
}

void dataFromBytes(FWRoot& root, const QByteArray& data, const QString& file, QStringList* skipped,
                   RevisionCheck check) {
    DataReader reader(data, file);
    const std::vector<DataBlock> blocks =
        reader.readAll(root.setupUid(), check == RevisionCheck::SameSave ? root.dataRevision() : QString());

    // Match first, apply second: a type mismatch is found before anything changes.
    const FWIdIndex index(root);
    std::vector<std::pair<FWSerializable*, const DataBlock*>> targets;
    for (const DataBlock& b : blocks) {
        FWSerializable* object = root.findById(b.id);
        if (!object) {
            if (skipped) *skipped << QStringLiteral("%1 (%2)").arg(b.id).arg(b.type);
            continue;
        }
        if (object->getType() != b.type)
            reader.fail(b.payloadOffset, "block for object " + std::to_string(b.id) + " holds a " + str(b.type) +
                                             ", but that object is a " + str(object->getType()),
                        b.id);
        targets.emplace_back(object, &b);
    }

    std::vector<QByteArray> backups;
    backups.reserve(targets.size());
    for (auto& t : targets) {
        FWBinarySavingArchive backup;
        t.first->serializeData(backup);
        backups.push_back(backup.payload());
    }
    std::size_t applied = 0;
    try {
        for (; applied < targets.size(); ++applied) {
            const DataBlock& b = *targets[applied].second;
            FWBinaryLoadingArchive archive(b.payload, str(file), b.payloadOffset, b.id, b.type);
            targets[applied].first->serializeData(archive);
        }
    } catch (const FWError& error) {
        // Undo what was applied (and the partly applied block itself). The
        // backups are this process's own bytes: their shapes are trusted, and
        // the error reported is the first one, never one from the undo.
        for (std::size_t i = 0; i <= applied && i < targets.size(); ++i) {
            FWBinaryLoadingArchive restore(backups[i], str(file), 0, targets[i].first->id(),
                                           targets[i].first->getType());
            restore.trustShapes();
            try {
                targets[i].first->serializeData(restore);
            } catch (const FWError&) {
                // Cannot happen for a payload the object wrote itself; the
                // original error is what the user needs either way.
            }
        }
        FWError::Location where;
        where.file = str(file);
        throw error.within(where);
    }
    for (auto& t : targets) t.first->contentsChanged();
}

QString pendingDataPathFor(const QString& dataPath) { return dataPath + QStringLiteral(".new"); }

namespace {

// The save revision the XML on disk names (its root's dataRevision), or
// empty when there is none or the file does not read as a setup.
QString revisionNamedOnDisk(const QString& xmlPath) {
    QFile file(xmlPath);
    if (!file.open(QIODevice::ReadOnly)) return QString();
    QXmlStreamReader reader(&file);
    while (!reader.atEnd())
        if (reader.readNext() == QXmlStreamReader::StartElement)
            return reader.attributes().value(QStringLiteral("dataRevision")).toString();
    return QString();
}

// The save revision in a .data file's header, or empty.
QString revisionOfData(const QString& path, const QString& setupUid) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) return QString();
    const QByteArray bytes = file.readAll();
    try {
        DataReader peek(bytes, path);
        return peek.readHeader(setupUid).revision;
    } catch (const FWError&) {
        return QString();
    }
}

}  // namespace

void save(FWRoot& root, const QString& xmlPath, const QString& dataPath, const SaveStepHook& afterStep) {
    // The pair is replaced in three atomic steps; after a kill between any two
    // of them the XML on disk names the revision of a complete .data that is
    // still there (docs/file-formats.md, "Saving"):
    //   1. the new .data goes to DATA.new (the old DATA stays),
    //   2. the new XML, naming the new revision, replaces the old XML,
    //   3. DATA.new replaces DATA.
    // A .data path that cannot be replaced by a file would fail only at the
    // last step, after the XML is in place: refuse it first.
    if (QFileInfo(dataPath).isDir()) throw fileError(dataPath, "cannot save: is a directory");
    if (QFileInfo(xmlPath).isDir()) throw fileError(xmlPath, "cannot save: is a directory");
    const QString pending = pendingDataPathFor(dataPath);
    // A save killed between its steps 2 and 3 left an XML on disk that names
    // DATA.new: finish it (step 3) before step 1 replaces DATA.new, or the
    // pair on disk would name a .data that no longer exists.
    if (QFileInfo::exists(pending)) {
        const QString named = revisionNamedOnDisk(xmlPath);
        if (!named.isEmpty() && named == revisionOfData(pending, root.setupUid())) renameDurably(str(pending), str(dataPath));
    }
    const QString previousRevision = root.dataRevision();
    root.setDataRevision(QUuid::createUuid().toString(QUuid::WithoutBraces));
    bool xmlReplaced = false;
    try {
        const QByteArray xml = toXml(root);
        const QByteArray data = toData(root);
        {
            // Errors name the file the user asked for, not the helper file.
            AtomicFile pendingFile(str(pending), str(dataPath));
            pendingFile.write(data.constData(), static_cast<std::size_t>(data.size()));
            pendingFile.commit();
        }
        if (afterStep) afterStep(SaveStep::PendingDataWritten);
        {
            AtomicFile xmlFile(str(xmlPath));
            xmlFile.write(xml.constData(), static_cast<std::size_t>(xml.size()));
            try {
                xmlFile.commit();
            } catch (...) {
                // Renamed but not made durable: the new XML is in place and
                // needs its pending .data.
                xmlReplaced = xmlFile.replaced();
                throw;
            }
        }
        xmlReplaced = true;
        if (afterStep) afterStep(SaveStep::XmlReplaced);
        renameDurably(str(pending), str(dataPath));
        if (afterStep) afterStep(SaveStep::DataReplaced);
    } catch (...) {
        if (!xmlReplaced) {
            root.setDataRevision(previousRevision);
            QFile::remove(pending);
        }
        throw;
    }
}

OpenedSetup open(const QString& xmlPath, DataUse use, const QString& dataPathOrEmpty) {
    OpenedSetup opened;
    opened.root = fromXml(readWholeFile(xmlPath), xmlPath);
    if (use == DataUse::Ignore) return opened;
    const QString dataPath = dataPathOrEmpty.isEmpty() ? dataPathFor(xmlPath) : dataPathOrEmpty;
    FWRoot& root = *opened.root;
    if (root.dataRevision().isEmpty()) {
        // Written by hand or by an FGControl before save revisions: the
        // .data is optional and matched by setup id alone.
        if (!QFileInfo::exists(dataPath)) return opened;
        dataFromBytes(root, readWholeFile(dataPath), dataPath, &opened.skippedBlocks, RevisionCheck::SetupOnly);
        opened.dataRead = dataPath;
        return opened;
    }
    // The XML names its save: the .data of that save is DATA, or DATA.new
    // when a save was interrupted after its XML was in place.
    const QString pending = pendingDataPathFor(dataPath);
    const bool haveData = QFileInfo::exists(dataPath), havePending = QFileInfo::exists(pending);
    if (!haveData && !havePending) {
        FWError::Location where;
        where.file = str(dataPath);
        throw MissingDataError("file not found; the setup keeps its tables and recorded data there (to read the "
                               "XML alone: --no-data, or Open without data in the editor)",
                               where);
    }
    std::optional<FWError> firstError;
    for (const QString& candidate : {dataPath, pending}) {
        if (!QFileInfo::exists(candidate)) continue;
        const QByteArray bytes = readWholeFile(candidate);
        DataReader peek(bytes, candidate);
        QString revision;
        try {
            revision = peek.readHeader(root.setupUid()).revision;
        } catch (const FWError& e) {
            if (!firstError) firstError = e;
            continue;
        }
        if (revision != root.dataRevision()) continue;
        dataFromBytes(root, bytes, candidate, &opened.skippedBlocks, RevisionCheck::SameSave);
        opened.dataRead = candidate;
        return opened;
    }
    if (firstError) throw *firstError;
    throw fileError(haveData ? dataPath : pending,
                    "belongs to another save of this setup (the XML names revision " + str(root.dataRevision()) +
                        "); the XML and .data were not saved together");
}

std::unique_ptr<FWRoot> load(const QString& xmlPath, const QString& dataPath) {
    if (dataPath.isEmpty()) return fromXml(readWholeFile(xmlPath), xmlPath);
    return std::move(open(xmlPath, DataUse::Required, dataPath).root);
}

void loadData(FWRoot& root, const QString& dataPath, QStringList* skipped) {
    dataFromBytes(root, readWholeFile(dataPath), dataPath, skipped, RevisionCheck::SetupOnly);
}

}  // namespace FWSetupFile
