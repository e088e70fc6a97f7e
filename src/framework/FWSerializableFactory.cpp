#include "framework/FWSerializableFactory.h"

#include "framework/FWSerializable.h"

FWSerializableFactory& FWSerializableFactory::instance() {
    static FWSerializableFactory factory;
    return factory;
}

bool FWSerializableFactory::registerClass(const QString& type, const QString& parentType, Creator creator) {
    add(type, Entry{parentType, std::move(creator)});
    return true;
}

bool FWSerializableFactory::registerAbstractClass(const QString& type, const QString& parentType) {
    add(type, Entry{parentType, Creator()});
    return true;
}

void FWSerializableFactory::add(const QString& type, Entry entry) {
    if (before_) {
        if (before_->count(type) || type == QLatin1String("FWSerializable")) conflicts_ << type;
        if (!added_.contains(type)) added_ << type;
    }
    classes_[type] = std::move(entry);
}

void FWSerializableFactory::beginTransaction() {
    before_ = classes_;
    conflicts_.clear();
    added_.clear();
}

void FWSerializableFactory::commitTransaction() {
    before_.reset();
    conflicts_.clear();
    added_.clear();
}

void FWSerializableFactory::rollbackTransaction() {
    if (before_) classes_ = std::move(*before_);
    commitTransaction();
}

bool FWSerializableFactory::isKnown(const QString& type) const {
    return type == QLatin1String("FWSerializable") || classes_.count(type) > 0;
}

bool FWSerializableFactory::isAbstract(const QString& type) const {
    auto it = classes_.find(type);
    return it == classes_.end() || !it->second.creator;
}

QString FWSerializableFactory::parentOf(const QString& type) const {
    auto it = classes_.find(type);
    return it == classes_.end() ? QString() : it->second.parent;
}

bool FWSerializableFactory::isA(const QString& type, const QString& base) const {
    QString t = type;
    // Bounded walk: a (mis)registered cycle must not hang the program.
    for (std::size_t step = 0; step <= classes_.size() + 1 && !t.isEmpty(); ++step) {
        if (t == base) return true;
        t = parentOf(t);
    }
    return false;
}

QStringList FWSerializableFactory::hierarchyOf(const QString& type) const {
    QStringList chain;
    QString t = type;
    for (std::size_t step = 0; step <= classes_.size() + 1 && !t.isEmpty(); ++step) {
        chain.prepend(t);
        t = parentOf(t);
    }
    return chain;
}

QStringList FWSerializableFactory::allTypes() const {
    QStringList types;
    for (const auto& entry : classes_) types << entry.first;
    return types;  // std::map keeps them sorted
}

QStringList FWSerializableFactory::subclassesOf(const QString& base, bool instantiableOnly) const {
    QStringList result;
    for (const auto& entry : classes_) {
        if (instantiableOnly && !entry.second.creator) continue;
        if (isA(entry.first, base)) result << entry.first;
    }
    return result;
}

FWSerializable* FWSerializableFactory::create(const QString& type, const QString& name, FWSerializable* parent) const {
    auto it = classes_.find(type);
    if (it == classes_.end() || !it->second.creator) return nullptr;
    return it->second.creator(name, parent);
}
