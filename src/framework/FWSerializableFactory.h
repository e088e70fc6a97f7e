#pragma once

#include <QString>
#include <QStringList>

#include <functional>
#include <map>
#include <optional>

class FWSerializable;

// The central factory of §2.4.2: knows every serializable class by name,
// its parent class, whether it can be instantiated, and how to create it.
// Classes register themselves with REGISTER_SERIALIZABLE /
// REGISTER_ABSTRACT_SERIALIZABLE in their .cpp file.
class FWSerializableFactory {
public:
    using Creator = std::function<FWSerializable*(const QString& name, FWSerializable* parent)>;

    static FWSerializableFactory& instance();

    // Returns true so that the macros can initialise a static with it.
    bool registerClass(const QString& type, const QString& parentType, Creator creator);
    bool registerAbstractClass(const QString& type, const QString& parentType);

    bool isKnown(const QString& type) const;
    bool isAbstract(const QString& type) const;
    // The registered parent class name; empty for FWSerializable itself.
    QString parentOf(const QString& type) const;
    // `type` equals `base` or derives from it.
    bool isA(const QString& type, const QString& base) const;
    // [FWSerializable, ..., type]: the class chain from the root down.
    QStringList hierarchyOf(const QString& type) const;
    QStringList allTypes() const;  // sorted
    QStringList subclassesOf(const QString& base, bool instantiableOnly) const;  // sorted, includes base

    // nullptr for unknown or abstract types.
    FWSerializable* create(const QString& type, const QString& name = QString(), FWSerializable* parent = nullptr) const;

    // A plugin's registrations form one transaction (FWPluginHost): from
    // begin on, a class name that was registered before begin is recorded
    // as a conflict; rollback restores the classes as they were at begin, so
    // that a refused plugin leaves nothing behind. Without an open
    // transaction a registration simply replaces (the built-in libraries).
    void beginTransaction();
    bool inTransaction() const { return before_.has_value(); }
    QStringList transactionConflicts() const { return conflicts_; }
    QStringList transactionTypes() const { return added_; }  // in registration order
    void commitTransaction();
    void rollbackTransaction();

private:
    struct Entry {
        QString parent;
        Creator creator;  // empty = abstract
    };
    void add(const QString& type, Entry entry);

    std::map<QString, Entry> classes_;
    std::optional<std::map<QString, Entry>> before_;  // the classes at beginTransaction
    QStringList conflicts_;
    QStringList added_;
};

#define FW_REGISTRATION_NAME2(a, b) a##b
#define FW_REGISTRATION_NAME(a, b) FW_REGISTRATION_NAME2(a, b)

// Registers an instantiable class. Class needs a constructor
// Class(const QString& name, FWSerializable* parent).
#define REGISTER_SERIALIZABLE(Class, Parent)                                                        \
    namespace {                                                                                     \
    const bool FW_REGISTRATION_NAME(fwRegistered_, Class) =                                         \
        FWSerializableFactory::instance().registerClass(                                            \
            QStringLiteral(#Class), QStringLiteral(#Parent),                                        \
            [](const QString& name, FWSerializable* parent) -> FWSerializable* {                    \
                return new Class(name, parent);                                                     \
            });                                                                                     \
    }

// Registers a class that cannot be instantiated, so the hierarchy stays known.
#define REGISTER_ABSTRACT_SERIALIZABLE(Class, Parent)                                               \
    namespace {                                                                                     \
    const bool FW_REGISTRATION_NAME(fwRegistered_, Class) =                                         \
        FWSerializableFactory::instance().registerAbstractClass(QStringLiteral(#Class),             \
                                                                QStringLiteral(#Parent));           \
    }
