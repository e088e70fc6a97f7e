#pragma once

#include "framework/FWParameterTree.h"
#include "framework/FWSerializableObserver.h"

#include <QAbstractItemModel>

#include <functional>

class FWSerializable;

// The model behind the properties window (Fig. 2.4), headless so that it is
// tested without widgets. Top-level rows are sections: first one named after
// the object (type, name, id), then one per class of its hierarchy in the
// order the object's serializeParameters opens them; their children are the
// parameters. Column 0 is the property, column 1 its value.
//
// Edits go through applyEdit(), which writes the one parameter through
// FWTreeLoadingArchive and calls contentsChanged(). The editor installs an
// edit handler so that the change becomes an undoable command instead.
class FWPropertiesModel : public QAbstractItemModel, public FWSerializableObserver {
    Q_OBJECT
public:
    // Returns false (with a message) to refuse the edit.
    using EditHandler = std::function<bool(FWSerializable* object, const QString& section, const QString& parameter,
                                           const QVariant& value, QString* error)>;

    explicit FWPropertiesModel(QObject* parent = nullptr);
    ~FWPropertiesModel() override;

    void setSerializable(FWSerializable* object);
    FWSerializable* serializable() const { return object_; }
    void setEditHandler(EditHandler handler) { editHandler_ = std::move(handler); }
    QString lastError() const { return lastError_; }

    // Writes one parameter into `object` and notifies its observers. The
    // pseudo-section named "object" with parameter "name" renames it.
    // Returns false and sets *error when the value is refused; the object is
    // then unchanged.
    static bool applyEdit(FWSerializable* object, const QString& section, const QString& parameter,
                          const QVariant& value, QString* error);
    // The current value of one parameter, as the model shows it.
    static QVariant currentValue(FWSerializable* object, const QString& section, const QString& parameter);

    static constexpr const char* objectSection = "object";

    QModelIndex index(int row, int column, const QModelIndex& parent = QModelIndex()) const override;
    QModelIndex parent(const QModelIndex& child) const override;
    int rowCount(const QModelIndex& parent = QModelIndex()) const override;
    int columnCount(const QModelIndex& parent = QModelIndex()) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

    // Role giving the enum value names of a parameter (for a combo box editor).
    static constexpr int EnumNamesRole = Qt::UserRole + 1;
    // Role giving the parameter's type name ("double", "enum", ...).
    static constexpr int TypeNameRole = Qt::UserRole + 2;
    // True for section rows (the view draws them bold, as in Fig. 2.4).
    static constexpr int IsSectionRole = Qt::UserRole + 3;

    void serializableChanged(FWSerializable* serializable) override;
    void changeReported(const FWChange& change) override;
    void serializableDestroyed(FWSerializable* serializable) override;

    // The sections as shown (for tests and the GUI).
    const std::vector<FWParameterTreeItem>& sections() const { return sections_; }

private:
    static std::vector<FWParameterTreeItem> buildSections(FWSerializable* object);
    const FWParameterTreeItem* item(const QModelIndex& index) const;
    void refresh();

    FWSerializable* object_ = nullptr;
    std::vector<FWParameterTreeItem> sections_;
    EditHandler editHandler_;
    QString lastError_;
};
