#pragma once

#include <QString>

#include <map>

// What kind of object a class is, for listings such as "Create object":
// factor graphs, data sources, trainers, controllers, ... A group is named
// by base classes; a class belongs to the group of the first class of its
// hierarchy (FWSerializableFactory::hierarchyOf, most derived first) that
// names one, so a subclass from a plugin lands where its base class is.
// Classes that reach no group base are "Other". A module's editor plugin
// may name groups of its own with REGISTER_OBJECT_GROUP.
class ObjectGroups {
public:
    static ObjectGroups& instance();

    // `base` and every class derived from it belong to `group`; groups are
    // listed by increasing `order` (the built-in ones use 10..70).
    bool add(const QString& base, const QString& group, int order);

    QString groupOf(const QString& type) const;
    // Where a group is listed; "Other" comes last.
    int orderOf(const QString& group) const;
    static QString other();

private:
    ObjectGroups();
    std::map<QString, QString> groupOfBase_;
    std::map<QString, int> order_;
};

#define REGISTER_OBJECT_GROUP_NAME2(a, b) a##b
#define REGISTER_OBJECT_GROUP_NAME(a, b) REGISTER_OBJECT_GROUP_NAME2(a, b)
#define REGISTER_OBJECT_GROUP(Base, Group, Order)                                                       \
    namespace {                                                                                         \
    const bool REGISTER_OBJECT_GROUP_NAME(objectGroupRegistered_, Base) =                               \
        ObjectGroups::instance().add(QStringLiteral(#Base), Group, Order);                              \
    }
