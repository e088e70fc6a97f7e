#include "gui/dialogs/FactorNodeDialog.h"

#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"
#include "gui/app/ChangeCoalescer.h"
#include "gui/factortable/FactorExpression.h"
#include "gui/factortable/FactorTableWidget.h"
#include "gui/app/EditorContext.h"
#include "gui/views/ViewRegistry.h"
#include "gui/commands/FactorContentsCommand.h"

#include <QBoxLayout>
#include <QComboBox>
#include <QGroupBox>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QPushButton>
#include <QRandomGenerator>

REGISTER_DIALOG(FactorNode, FactorNodeDialog)

namespace {
// One-click table operations in the factor's right-click menu.
const bool factorMenuRegistered = ViewRegistry::instance().registerMenuExtension(
    QStringLiteral("FactorNode"), [](FWSerializable* object, EditorContext* context, QMenu* menu) {
        const qint64 id = object->id();
        menu->addAction(QObject::tr("Normalise table"), [context, id] {
            context->push(new FactorContentsCommand(context, id, QObject::tr("Normalise factor"),
                                                    [](FactorNode* n) { n->normalize(); }));
        });
        menu->addAction(QObject::tr("Fill uniform"), [context, id] {
            context->push(new FactorContentsCommand(context, id, QObject::tr("Fill factor uniform"),
                                                    [](FactorNode* n) { n->fillUniform(); }));
        });
    });
}  // namespace

FactorNodeDialog::FactorNodeDialog(FactorNode* factor, QWidget* parentWidget)
    : ExtendedConnectorClassDialog(factor, parentWidget) {
    resize(560, 640);
    // Edits from elsewhere (undo, a trainer) show up here too.
    auto* watcher = new ChangeCoalescer(this);
    if (factor) watcher->watch(factor);
    connect(watcher, &ChangeCoalescer::changed, this, [this] { refresh(); });
    connect(watcher, &ChangeCoalescer::watchedDestroyed, this, [this] {
        if (table_) table_->setFactor(nullptr);
    });
}

FactorNode* FactorNodeDialog::factor() const { return dynamic_cast<FactorNode*>(getSerializable()); }

void FactorNodeDialog::addControls(QBoxLayout* layout) {
    ExtendedConnectorClassDialog::addControls(layout);
    table_ = new FactorTableWidget(this);
    table_->setFactor(factor());
    layout->addWidget(table_, 1);
    connect(table_, &FactorTableWidget::cellActivated, this, &FactorNodeDialog::editCell);

    auto* exprBox = new QGroupBox(tr("Expression over all entries"), this);
    auto* exprLayout = new QVBoxLayout(exprBox);
    identifiers_ = new QLabel(exprBox);
    identifiers_->setWordWrap(true);
    exprLayout->addWidget(identifiers_);
    auto* row = new QHBoxLayout;
    expression_ = new QLineEdit(exprBox);
    expression_->setPlaceholderText(QStringLiteral("e.g. exp(-abs(A - B))  or  A == B ? 1 : 0.01"));
    auto* apply = new QPushButton(tr("Apply"), exprBox);
    row->addWidget(expression_, 1);
    row->addWidget(apply);
    exprLayout->addLayout(row);
    error_ = new QLabel(exprBox);
    error_->setStyleSheet(QStringLiteral("color: #b00020; font-family: monospace;"));
    error_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    exprLayout->addWidget(error_);
    layout->addWidget(exprBox);
    connect(apply, &QPushButton::clicked, this, &FactorNodeDialog::applyExpression);
    connect(expression_, &QLineEdit::returnPressed, this, &FactorNodeDialog::applyExpression);

    auto* tools = new QHBoxLayout;
    auto* normalise = new QPushButton(tr("Normalise"), this);
    cpdAxis_ = new QComboBox(this);
    auto* cpd = new QPushButton(tr("Normalise along (CPD)"), this);
    auto* uniform = new QPushButton(tr("Fill uniform"), this);
    auto* random = new QPushButton(tr("Fill random"), this);
    tools->addWidget(normalise);
    tools->addWidget(cpd);
    tools->addWidget(cpdAxis_);
    tools->addStretch();
    tools->addWidget(uniform);
    tools->addWidget(random);
    layout->addLayout(tools);
    connect(normalise, &QPushButton::clicked, this, &FactorNodeDialog::normalizeWhole);
    connect(cpd, &QPushButton::clicked, this, [this] { normalizeAlongAxis(cpdAxis_->currentData().toInt()); });
    connect(uniform, &QPushButton::clicked, this, &FactorNodeDialog::fillUniform);
    connect(random, &QPushButton::clicked, this, &FactorNodeDialog::fillRandom);
    refresh();
}

void FactorNodeDialog::refresh() {
    FactorNode* f = factor();
    if (!f || !table_) return;
    table_->refresh();
    const QStringList ids = FactorExpression::identifiersFor(*f);
    QStringList mapping;
    const int previous = cpdAxis_->currentData().isValid() ? cpdAxis_->currentData().toInt() : 0;
    cpdAxis_->clear();
    for (int a = 0; a < f->dimensionality(); ++a) {
        const QString name = f->variables()[static_cast<std::size_t>(a)]->name();
        mapping << (ids[a] == name ? name : QStringLiteral("%1 = '%2'").arg(ids[a], name));
        cpdAxis_->addItem(name, a);
    }
    cpdAxis_->setCurrentIndex(std::max(0, cpdAxis_->findData(previous)));
    identifiers_->setText(mapping.isEmpty() ? tr("No connected variables: the factor is one constant.")
                                            : tr("Variables (state index, from 0): %1").arg(mapping.join(QStringLiteral(", "))));
}

bool FactorNodeDialog::applyExpression() {
    FactorNode* f = factor();
    if (!f) return false;
    const QString text = expression_->text();
    const FactorExpression::Outcome outcome = FactorExpression::evaluate(*f, text);
    if (!outcome.ok) {
        // Show where: the expression with a caret under the position.
        QString message = outcome.error;
        if (outcome.position >= 0)
            message = QStringLiteral("%1 (at position %2)\n%3\n%4^")
                          .arg(outcome.error)
                          .arg(outcome.position)
                          .arg(text, QString(outcome.position, QLatin1Char(' ')));
        error_->setText(message);
        if (outcome.position >= 0) expression_->setCursorPosition(outcome.position);
        return false;
    }
    error_->clear();
    const bool ok = run(FactorContentsCommand::setTable(context(), f->id(), tr("Factor expression %1").arg(text), outcome.table));
    refresh();
    return ok;
}

bool FactorNodeDialog::setCell(const std::vector<int>& states, double value) {
    FactorNode* f = factor();
    if (!f) return false;
    const bool ok = run(new FactorContentsCommand(context(), f->id(), tr("Edit factor entry"),
                                                  [states, value](FactorNode* n) { n->setEntry(states, value); }));
    refresh();
    return ok;
}

void FactorNodeDialog::editCell(const std::vector<int>& states) {
    FactorNode* f = factor();
    if (!f) return;
    bool ok = false;
    const double value = QInputDialog::getDouble(this, tr("Factor entry"), tr("Value (>= 0):"), f->entry(states), 0,
                                                 1e300, 6, &ok);
    if (ok) setCell(states, value);
}

bool FactorNodeDialog::normalizeWhole() {
    FactorNode* f = factor();
    if (!f) return false;
    const bool ok = run(new FactorContentsCommand(context(), f->id(), tr("Normalise factor"), [](FactorNode* n) { n->normalize(); }));
    refresh();
    return ok;
}

bool FactorNodeDialog::normalizeAlongAxis(int axis) {
    FactorNode* f = factor();
    if (!f) return false;
    const bool ok = run(new FactorContentsCommand(context(), f->id(), tr("Normalise factor along an axis"),
                                                  [axis](FactorNode* n) { n->normalizeAlong(axis); }));
    refresh();
    return ok;
}

bool FactorNodeDialog::fillUniform() {
    FactorNode* f = factor();
    if (!f) return false;
    const bool ok = run(new FactorContentsCommand(context(), f->id(), tr("Fill factor uniform"), [](FactorNode* n) { n->fillUniform(); }));
    refresh();
    return ok;
}

bool FactorNodeDialog::fillRandom() {
    FactorNode* f = factor();
    if (!f) return false;
    // The seed is drawn once, so redo gives the same table (the command
    // stores the result anyway).
    const std::uint64_t seed = QRandomGenerator::global()->generate64();
    const bool ok = run(new FactorContentsCommand(context(), f->id(), tr("Fill factor random"),
                                                  [seed](FactorNode* n) { n->fillRandom(seed); }));
    refresh();
    return ok;
}
