#include "framework/FWRoot.h"

#include "framework/FWSerializableFactory.h"

#include <QUuid>

REGISTER_SERIALIZABLE(FWRoot, FWSerializable)

FWRoot::FWRoot(const QString& name, FWSerializable* parent)
    : FWSerializable(name, parent), setupUid_(QUuid::createUuid().toString(QUuid::WithoutBraces)) {}
