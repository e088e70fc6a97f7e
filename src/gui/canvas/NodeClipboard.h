#pragma once

#include "framework/FWRoot.h"

#include <QByteArray>
#include <QString>

#include <memory>
#include <vector>

class FactorGraph;
class QMimeData;

// Nodes of a factor graph on the clipboard (Edit -> Copy, Cut, Paste;
// docs/file-formats.md, "Clipboard"). A fragment is a setup XML document in
// the framework's own format holding one factor graph with copies of the
// nodes, plus a <clipboard> element with the nodes' bulk data (the .data
// format, base64) and their links to objects outside the fragment. It is
// read with the setup loader, so a broken fragment is refused exactly as a
// broken file would be, and nothing is half-applied.
namespace NodeClipboard {

// The custom MIME type; the same XML is offered as text/plain too.
QString mimeType();

// The fragment for the nodes `nodeIds` of `graph` (their tables, states,
// names, positions and the connections among them). A copied factor loses
// its connections to variables that are not copied, summing them out as
// disconnecting does. Throws FWError.
QByteArray write(FactorGraph& graph, const std::vector<qint64>& nodeIds);

// What the clipboard should hold for a fragment.
QMimeData* mimeDataFor(const QByteArray& fragment);

// The fragment's bytes: the custom MIME type's, else text/plain's; empty
// when there is neither.
QByteArray fragmentOf(const QMimeData* data);

struct Fragment {
    // Built aside, outside any setup: one FactorGraph holding the nodes,
    // which have fresh ids (never used before in this process).
    std::unique_ptr<FWRoot> root;
    FactorGraph* graph = nullptr;
    // The setup the nodes were copied from.
    QString setupUid;
    // Links of the nodes to objects that were not copied (a variable's
    // evidence source), by the pasted owner's new id; meaningful only in
    // the setup the nodes came from.
    struct Link {
        qint64 ownerId;
        QString name;
        qint64 targetId;
    };
    std::vector<Link> outsideLinks;
};

// Reads a fragment. Throws FWError with one line for anything else:
// foreign text or XML, a broken or truncated fragment, bad data.
Fragment read(const QByteArray& fragment);

}  // namespace NodeClipboard
