#include "gui/canvas/NodeClipboard.h"

#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/Node.h"
#include "factorgraph/VariableNode.h"
#include "framework/FWBinaryArchive.h"
#include "framework/FWError.h"
#include "framework/FWQDomSavingArchive.h"
#include "framework/FWSetupFile.h"

#include <QDomDocument>
#include <QMimeData>
#include <QXmlStreamReader>
#include <QXmlStreamWriter>

#include <algorithm>
#include <map>
#include <set>

namespace {
const char fragmentName[] = "clipboard";
const char clipboardTag[] = "clipboard";
const char nodesContent[] = "factor-graph-nodes";

std::string str(const QString& s) { return s.toStdString(); }

// One <object> element as the setup file has it (type, name, id, one
// section per class), children nested.
void appendObject(QDomDocument& doc, QDomElement parent, FWSerializable& object) {
    QDomElement e = doc.createElement(QStringLiteral("object"));
    e.setAttribute(QStringLiteral("type"), object.getType());
    e.setAttribute(QStringLiteral("name"), object.name());
    e.setAttribute(QStringLiteral("id"), QString::number(object.id()));
    parent.appendChild(e);
    FWQDomSavingArchive archive(doc, e);
    object.serializeParameters(archive);
    for (FWSerializable* child : object.children()) appendObject(doc, e, *child);
}

// The <object> element that a parameter element belongs to.
QDomElement owningObject(QDomNode node) {
    for (node = node.parentNode(); !node.isNull(); node = node.parentNode())
        if (node.isElement() && node.toElement().tagName() == QLatin1String("object")) return node.toElement();
    return QDomElement();
}

void collectIds(const QDomElement& e, std::set<qint64>& ids) {
    for (QDomElement child = e.firstChildElement(QStringLiteral("object")); !child.isNull();
         child = child.nextSiblingElement(QStringLiteral("object"))) {
        ids.insert(child.attribute(QStringLiteral("id")).toLongLong());
        collectIds(child, ids);
    }
}

void copyData(FWSerializable& from, FWSerializable& to) {
    FWBinarySavingArchive out;
    from.serializeData(out);
    FWBinaryLoadingArchive in(out.payload(), fragmentName, 0, to.id(), to.getType());
    to.serializeData(in);
}

[[noreturn]] void refuse(const std::string& problem) { throw FWError(problem); }
}  // namespace

namespace NodeClipboard {

QString mimeType() { return QStringLiteral("application/x-fgcontrol-nodes+xml"); }

QByteArray write(FactorGraph& graph, const std::vector<qint64>& nodeIds) {
    const std::set<qint64> chosen(nodeIds.begin(), nodeIds.end());
    std::vector<Node*> nodes;
    for (FWSerializable* child : graph.children())
        if (auto* node = dynamic_cast<Node*>(child); node && chosen.count(node->id())) nodes.push_back(node);
    if (nodes.empty()) refuse("no nodes to copy");
    // A copied factor needs its variables to be read back; those not
    // copied come along for the moment and are deleted aside (summed out).
    std::vector<Node*> helpers;
    for (Node* node : nodes)
        if (auto* f = dynamic_cast<FactorNode*>(node))
            for (VariableNode* v : f->variables())
                if (!chosen.count(v->id()) && std::find(helpers.begin(), helpers.end(), v) == helpers.end())
                    helpers.push_back(v);

    auto* source = dynamic_cast<FWRoot*>(graph.root());
    QDomDocument doc;
    QDomElement top = doc.createElement(QStringLiteral("fgcontrol-setup"));
    top.setAttribute(QStringLiteral("formatVersion"), FWSetupFile::xmlFormatVersion);
    top.setAttribute(QStringLiteral("setupUid"), source ? source->setupUid() : QString());
    doc.appendChild(top);
    QDomElement graphElement = doc.createElement(QStringLiteral("object"));
    graphElement.setAttribute(QStringLiteral("type"), QStringLiteral("FactorGraph"));
    graphElement.setAttribute(QStringLiteral("name"), graph.name());
    graphElement.setAttribute(QStringLiteral("id"), QString::number(graph.id()));
    top.appendChild(graphElement);
    for (Node* node : nodes) appendObject(doc, graphElement, *node);
    for (Node* node : helpers) appendObject(doc, graphElement, *node);

    // Links to objects outside the fragment are kept beside it (by id) and
    // left empty inside, so that the fragment reads on its own.
    std::set<qint64> inside;
    collectIds(graphElement, inside);
    struct OutsideLink {
        QString owner, name;
        qint64 target;
    };
    std::vector<OutsideLink> outside;
    const QDomNodeList references = graphElement.elementsByTagName(QStringLiteral("reference"));
    for (int i = 0; i < references.size(); ++i) {
        QDomElement r = references.at(i).toElement();
        const qint64 target = r.attribute(QStringLiteral("id")).toLongLong();
        if (target == 0 || inside.count(target)) continue;
        outside.push_back({owningObject(r).attribute(QStringLiteral("id")), r.attribute(QStringLiteral("name")), target});
        r.setAttribute(QStringLiteral("id"), QStringLiteral("0"));
    }

    // Read back with the setup loader, tables copied, helpers removed: what
    // remains is exactly what a paste will build.
    std::unique_ptr<FWRoot> aside = FWSetupFile::fromXml(doc.toByteArray(), QString::fromLatin1(fragmentName));
    if (source) aside->setSetupUid(source->setupUid());
    for (Node* node : nodes) copyData(*node, *aside->findById(node->id()));
    for (Node* node : helpers) copyData(*node, *aside->findById(node->id()));
    for (Node* node : helpers) delete aside->findById(node->id());

    // The <clipboard> element goes in before the end tag, written in a
    // fixed attribute order as the rest is: the same nodes copy to the
    // same bytes.
    QByteArray marker;
    QXmlStreamWriter out(&marker);
    out.setAutoFormatting(true);
    out.setAutoFormattingIndent(1);
    out.writeStartElement(QString::fromLatin1(clipboardTag));
    out.writeAttribute(QStringLiteral("content"), QString::fromLatin1(nodesContent));
    out.writeAttribute(QStringLiteral("sourceGraph"), QString::number(graph.id()));
    for (const OutsideLink& link : outside) {
        out.writeEmptyElement(QStringLiteral("link"));
        out.writeAttribute(QStringLiteral("owner"), link.owner);
        out.writeAttribute(QStringLiteral("name"), link.name);
        out.writeAttribute(QStringLiteral("target"), QString::number(link.target));
    }
    out.writeStartElement(QStringLiteral("data"));
    out.writeAttribute(QStringLiteral("encoding"), QStringLiteral("base64"));
    out.writeCharacters(QString::fromLatin1(FWSetupFile::toData(*aside).toBase64()));
    out.writeEndElement();
    out.writeEndElement();
    QByteArray xml = FWSetupFile::toXml(*aside);
    const QByteArray endTag("</fgcontrol-setup>");
    xml.insert(xml.lastIndexOf(endTag), " " + marker.trimmed().replace("\n", "\n ") + "\n");
    return xml;
}

QMimeData* mimeDataFor(const QByteArray& fragment) {
    auto* data = new QMimeData;
    data->setData(mimeType(), fragment);
    data->setText(QString::fromUtf8(fragment));
    return data;
}

QByteArray fragmentOf(const QMimeData* data) {
    if (!data) return QByteArray();
    if (data->hasFormat(mimeType())) return data->data(mimeType());
    if (data->hasText()) return data->text().toUtf8();
    return QByteArray();
}

Fragment read(const QByteArray& bytes) {
    // First: is it a fragment at all? Anything else gets one plain line. A
    // streaming look (no DOM yet: the loader checks the nesting depth first).
    const std::string notNodes = "the clipboard holds no FGControl nodes";
    if (bytes.trimmed().isEmpty()) refuse(notNodes + " (it is empty)");
    QXmlStreamReader reader(bytes);
    QString rootTag;
    bool marked = false;
    int depth = 0;
    while (!reader.atEnd() && depth <= FWSetupFile::maxXmlDepth) {
        const QXmlStreamReader::TokenType token = reader.readNext();
        if (token == QXmlStreamReader::EndElement) --depth;
        if (token != QXmlStreamReader::StartElement) continue;
        ++depth;
        if (depth == 1) rootTag = reader.name().toString();
        if (depth == 2 && reader.name() == QLatin1String(clipboardTag) &&
            reader.attributes().value(QStringLiteral("content")) == QLatin1String(nodesContent))
            marked = true;
    }
    if (rootTag.isEmpty()) refuse(notNodes + " (it holds text that is not XML)");
    if (rootTag != QLatin1String("fgcontrol-setup")) refuse(notNodes + " (it holds a <" + str(rootTag) + "> document)");
    // A damaged fragment goes on to the loader, which says where it breaks.
    const bool damaged = reader.hasError() || depth > FWSetupFile::maxXmlDepth;
    if (!damaged && !marked) refuse(notNodes + " (it holds a setup, not copied nodes)");

    Fragment fragment;
    fragment.root = FWSetupFile::fromXml(bytes, QString::fromLatin1(fragmentName));
    fragment.setupUid = fragment.root->setupUid();
    const auto& top = fragment.root->children();
    if (top.size() != 1 || !(fragment.graph = dynamic_cast<FactorGraph*>(top.front())))
        refuse("the copied nodes must lie in exactly one factor graph");
    for (FWSerializable* child : fragment.graph->children())
        if (!dynamic_cast<Node*>(child)) refuse("the copied graph holds a " + str(child->getType()) + ", not a node");
    if (fragment.graph->children().empty()) refuse("the copied graph holds no nodes");

    // The loader has accepted the document (depth included): now a DOM is safe.
    QDomDocument doc;
    doc.setContent(bytes);
    const QDomElement marker = doc.documentElement().firstChildElement(QString::fromLatin1(clipboardTag));
    const QDomElement data = marker.firstChildElement(QStringLiteral("data"));
    if (data.isNull()) refuse("the copied nodes come without their <data>");
    const QByteArray payload = QByteArray::fromBase64(data.text().trimmed().toLatin1(), QByteArray::AbortOnBase64DecodingErrors);
    if (payload.isEmpty()) refuse("the copied nodes' <data> is not base64");
    FWSetupFile::dataFromBytes(*fragment.root, payload, QStringLiteral("clipboard data"), nullptr,
                               FWSetupFile::RevisionCheck::SetupOnly);

    // Fresh ids, so that pasting twice (or into the setup copied from)
    // never meets an id already taken.
    std::map<qint64, qint64> renumbered;
    for (FWSerializable* node : fragment.graph->children())
        node->forEachDescendant([&](FWSerializable* o) {
            const qint64 fresh = FWSerializable::allocateId();
            renumbered[o->id()] = fresh;
            o->setId(fresh);
        });
    for (QDomElement link = marker.firstChildElement(QStringLiteral("link")); !link.isNull();
         link = link.nextSiblingElement(QStringLiteral("link"))) {
        const auto owner = renumbered.find(link.attribute(QStringLiteral("owner")).toLongLong());
        if (owner == renumbered.end()) continue;  // the owner was a helper, or is not in the fragment
        fragment.outsideLinks.push_back(
            {owner->second, link.attribute(QStringLiteral("name")), link.attribute(QStringLiteral("target")).toLongLong()});
    }
    return fragment;
}

}  // namespace NodeClipboard
