#include "framework/FWPropertiesModel.h"

#include "framework/FWError.h"
#include "framework/FWSerializable.h"

namespace {
// Internal ids: 0 for a section row, section index + 1 for a parameter row.
constexpr quintptr sectionRowId = 0;
}  // namespace

FWPropertiesModel::FWPropertiesModel(QObject* parent) : QAbstractItemModel(parent) {}

FWPropertiesModel::~FWPropertiesModel() {
    if (object_) object_->removeObserver(this);
}

std::vector<FWParameterTreeItem> FWPropertiesModel::buildSections(FWSerializable* object) {
    std::vector<FWParameterTreeItem> sections;
    if (!object) return sections;
    FWParameterTreeItem head;
    head.name = QString::fromLatin1(objectSection);
    head.typeName = QStringLiteral("section");
    auto fixed = [](const QString& n, const QVariant& v, bool editable) {
        FWParameterTreeItem i;
        i.name = n;
        i.typeName = editable ? QStringLiteral("string") : QStringLiteral("int64");
        i.value = v;
        i.editable = editable;
        return i;
    };
    head.children.push_back(fixed(QStringLiteral("type"), object->getType(), false));
    head.children.back().typeName = QStringLiteral("string");
    head.children.push_back(fixed(QStringLiteral("name"), object->name(), true));
    head.children.push_back(fixed(QStringLiteral("id"), object->id(), false));
    sections.push_back(head);
    FWTreeSavingArchive archive;
    object->serializeParameters(archive);
    for (const FWParameterTreeItem& s : archive.tree().children)
        if (s.isSection()) sections.push_back(s);
    return sections;
}

bool FWPropertiesModel::applyEdit(FWSerializable* object, const QString& section, const QString& parameter,
                                  const QVariant& value, QString* error) {
    if (!object) return false;
    if (section == QLatin1String(objectSection)) {
        if (parameter != QLatin1String("name")) {
            if (error) *error = QStringLiteral("'%1' cannot be changed").arg(parameter);
            return false;
        }
        object->setName(value.toString());
        return true;
    }
    try {
        FWTreeLoadingArchive archive(section, parameter, value);
        object->serializeParameters(archive);
        if (!archive.applied()) {
            if (error) *error = QStringLiteral("%1 has no parameter '%2' in section '%3'")
                                    .arg(object->getType(), parameter, section);
            return false;
        }
    } catch (const FWError& e) {
        if (error) *error = QString::fromStdString(e.what());
        return false;
    }
    object->reportChange(FWChange::Kind::ParameterChanged);
    return true;
}

QVariant FWPropertiesModel::currentValue(FWSerializable* object, const QString& section, const QString& parameter) {
    const std::vector<FWParameterTreeItem> sections = buildSections(object);
    for (const FWParameterTreeItem& s : sections) {
        if (s.name != section) continue;
        for (const FWParameterTreeItem& p : s.children)
            if (p.name == parameter) return p.value;
    }
    return QVariant();
}

void FWPropertiesModel::setSerializable(FWSerializable* object) {
    beginResetModel();
    if (object_) object_->removeObserver(this);
    object_ = object;
    if (object_) object_->addObserver(this);
    sections_ = buildSections(object_);
    endResetModel();
}

void FWPropertiesModel::refresh() {
    std::vector<FWParameterTreeItem> fresh = buildSections(object_);
    bool sameShape = fresh.size() == sections_.size();
    for (std::size_t i = 0; sameShape && i < fresh.size(); ++i)
        sameShape = fresh[i].name == sections_[i].name && fresh[i].children.size() == sections_[i].children.size();
    if (!sameShape) {
        beginResetModel();
        sections_ = std::move(fresh);
        endResetModel();
        return;
    }
    sections_ = std::move(fresh);
    for (std::size_t i = 0; i < sections_.size(); ++i) {
        if (sections_[i].children.empty()) continue;
        const QModelIndex sectionIndex = index(static_cast<int>(i), 0);
        emit dataChanged(index(0, 1, sectionIndex),
                         index(static_cast<int>(sections_[i].children.size()) - 1, 1, sectionIndex));
    }
}

void FWPropertiesModel::serializableChanged(FWSerializable* serializable) {
    if (serializable == object_) refresh();
}

void FWPropertiesModel::changeReported(const FWChange& change) {
    // Children are not parameters: adding or removing one leaves the
    // sections as they are.
    if (change.kind == FWChange::Kind::ChildAdded || change.kind == FWChange::Kind::ChildRemoved) return;
    serializableChanged(change.object);
}

void FWPropertiesModel::serializableDestroyed(FWSerializable* serializable) {
    if (serializable != object_) return;
    beginResetModel();
    object_ = nullptr;
    sections_.clear();
    endResetModel();
}

const FWParameterTreeItem* FWPropertiesModel::item(const QModelIndex& index) const {
    if (!index.isValid()) return nullptr;
    if (index.internalId() == sectionRowId) {
        if (index.row() < 0 || static_cast<std::size_t>(index.row()) >= sections_.size()) return nullptr;
        return &sections_[static_cast<std::size_t>(index.row())];
    }
    const std::size_t s = index.internalId() - 1;
    if (s >= sections_.size() || index.row() < 0 ||
        static_cast<std::size_t>(index.row()) >= sections_[s].children.size())
        return nullptr;
    return &sections_[s].children[static_cast<std::size_t>(index.row())];
}

QModelIndex FWPropertiesModel::index(int row, int column, const QModelIndex& parent) const {
    if (row < 0 || column < 0 || column > 1) return QModelIndex();
    if (!parent.isValid()) {
        if (static_cast<std::size_t>(row) >= sections_.size()) return QModelIndex();
        return createIndex(row, column, sectionRowId);
    }
    if (parent.internalId() != sectionRowId) return QModelIndex();
    const std::size_t s = static_cast<std::size_t>(parent.row());
    if (s >= sections_.size() || static_cast<std::size_t>(row) >= sections_[s].children.size()) return QModelIndex();
    return createIndex(row, column, static_cast<quintptr>(s + 1));
}

QModelIndex FWPropertiesModel::parent(const QModelIndex& child) const {
    if (!child.isValid() || child.internalId() == sectionRowId) return QModelIndex();
    return createIndex(static_cast<int>(child.internalId() - 1), 0, sectionRowId);
}

int FWPropertiesModel::rowCount(const QModelIndex& parent) const {
    if (!parent.isValid()) return static_cast<int>(sections_.size());
    if (parent.column() != 0 || parent.internalId() != sectionRowId) return 0;
    const FWParameterTreeItem* s = item(parent);
    return s ? static_cast<int>(s->children.size()) : 0;
}

int FWPropertiesModel::columnCount(const QModelIndex&) const { return 2; }

QVariant FWPropertiesModel::data(const QModelIndex& index, int role) const {
    const FWParameterTreeItem* i = item(index);
    if (!i) return QVariant();
    const bool isSection = index.internalId() == sectionRowId;
    if (role == IsSectionRole) return isSection;
    if (role == EnumNamesRole) return i->enumNames;
    if (role == TypeNameRole) return i->typeName;
    if (role != Qt::DisplayRole && role != Qt::EditRole) return QVariant();
    if (index.column() == 0) {
        if (isSection && i->name == QLatin1String(objectSection) && object_) return object_->name();
        return i->name;
    }
    if (isSection) return QVariant();
    if (role == Qt::DisplayRole && i->typeName == QLatin1String("double"))
        return QString::number(i->value.toDouble(), 'g', 10);
    return i->value;
}

bool FWPropertiesModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    if (role != Qt::EditRole || index.column() != 1 || index.internalId() == sectionRowId) return false;
    const FWParameterTreeItem* i = item(index);
    if (!i || !i->editable || !object_) return false;
    const QString section = sections_[index.internalId() - 1].name;
    const QString parameter = i->name;
    QString error;
    const bool ok = editHandler_ ? editHandler_(object_, section, parameter, value, &error)
                                 : applyEdit(object_, section, parameter, value, &error);
    lastError_ = ok ? QString() : error;
    if (ok) refresh();
    return ok;
}

Qt::ItemFlags FWPropertiesModel::flags(const QModelIndex& index) const {
    const FWParameterTreeItem* i = item(index);
    if (!i) return Qt::NoItemFlags;
    Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
    if (index.column() == 1 && index.internalId() != sectionRowId && i->editable) f |= Qt::ItemIsEditable;
    return f;
}

QVariant FWPropertiesModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return QVariant();
    return section == 0 ? QStringLiteral("Property") : QStringLiteral("Value");
}
