#include "gui/dialogs/TraceImportDialog.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QPushButton>

TraceImportDialog::TraceImportDialog(const QString& modelName, const QString& startDirectory, QWidget* parent)
    : QDialog(parent),
      path_(new QLineEdit),
      clamp_(new QCheckBox(tr("Clamp values outside a variable's range to its edge"))) {
    setWindowTitle(tr("Import a trace into '%1'").arg(modelName));
    auto* form = new QFormLayout(this);
    auto* row = new QHBoxLayout;
    path_->setObjectName(QStringLiteral("tracePath"));
    row->addWidget(path_);
    auto* browse = new QPushButton(tr("Browse..."));
    row->addWidget(browse);
    connect(browse, &QPushButton::clicked, this, [this, startDirectory] {
        const QString chosen = QFileDialog::getOpenFileName(this, tr("Trace (CSV)"), startDirectory,
                                                            tr("CSV files (*.csv);;All files (*)"));
        if (!chosen.isEmpty()) path_->setText(chosen);
    });
    form->addRow(tr("File"), row);
    clamp_->setObjectName(QStringLiteral("clampToRange"));
    clamp_->setToolTip(tr("Off: a value outside the range of a data variable refuses the whole file"));
    form->addRow(clamp_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    form->addRow(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
}

QString TraceImportDialog::path() const { return path_->text().trimmed(); }

bool TraceImportDialog::clamp() const { return clamp_->isChecked(); }
