#pragma once

#include "framework/FWConnectorClass.h"
#include "framework/FWParameterSynchronizationInterface.h"
#include "framework/FWSerializableReference.h"

#include <functional>
#include <vector>

// FWConnectorClass with managed links to other objects (Table 2.3). A link
// declared with declareConnectedSerializable is
//  - nulled automatically when its target is deleted,
//  - saved by id with one call to synchronizeConnectedSerializable,
//  - relinked in establishConnections after a load, whatever the load order,
//  - offered for editing by the object's dialog.
class ExtendedConnectorClass : public FWConnectorClass {
public:
    struct ConnectedSerializable {
        QString name;         // parameter name in files
        QString type;         // required class of the target
        QString label;        // for dialogs
        const void* address;  // the member pointer's address, to find the link again
        std::function<FWSerializable*()> get;
        std::function<bool(FWSerializable*)> set;  // false if the target has the wrong class
        FWSerializableReference reference;         // holds the id between load and relink
    };

    explicit ExtendedConnectorClass(const QString& name = QString(), FWSerializable* parent = nullptr);
    ~ExtendedConnectorClass() override;

    template <class T>
    void declareConnectedSerializable(const QString& name, const QString& type, T** pointer, const QString& label) {
        ConnectedSerializable link;
        link.name = name;
        link.type = type;
        link.label = label;
        link.address = pointer;
        link.get = [pointer]() -> FWSerializable* { return *pointer; };
        link.set = [pointer](FWSerializable* target) {
            T* typed = dynamic_cast<T*>(target);
            if (target && !typed) return false;
            *pointer = typed;
            return true;
        };
        links_.push_back(std::move(link));
    }

    template <class T>
    void synchronizeConnectedSerializable(FWParameterSynchronizationInterface& archive, T** pointer) {
        synchronizeLink(archive, pointer);
    }

    const std::vector<ConnectedSerializable>& connectedSerializables() const { return links_; }
    // Sets the named link; throws FWError for an unknown link or a target of the wrong class.
    void setConnectedSerializable(const QString& linkName, FWSerializable* target);
    // Candidates for a link: every object of the right class in this setup.
    std::vector<FWSerializable*> candidatesFor(const QString& linkName);

    void establishConnections() override;

    // Called by ~FWSerializable of the top object of a deletion: nulls every
    // declared link to `top` or anything below it, in one pass over the
    // link owners.
    static void nullLinksIntoSubtree(FWSerializable* top);

private:
    void synchronizeLink(FWParameterSynchronizationInterface& archive, const void* address);
    ConnectedSerializable* findLink(const QString& name);

    std::vector<ConnectedSerializable> links_;
};
