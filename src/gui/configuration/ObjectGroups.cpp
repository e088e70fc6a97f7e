#include "gui/configuration/ObjectGroups.h"

#include "framework/FWSerializableFactory.h"

#include <QCoreApplication>

#include <climits>

ObjectGroups& ObjectGroups::instance() {
    static ObjectGroups groups;
    return groups;
}

ObjectGroups::ObjectGroups() {
    // By name: a base whose module is not loaded simply never matches.
    const struct {
        const char* group;
        int order;
        std::initializer_list<const char*> bases;
    } builtIn[] = {
        {QT_TRANSLATE_NOOP("ObjectGroups", "Factor graphs"), 10, {"FactorGraph"}},
        {QT_TRANSLATE_NOOP("ObjectGroups", "Variable nodes"), 12, {"VariableNode"}},
        {QT_TRANSLATE_NOOP("ObjectGroups", "Factor nodes"), 14, {"FactorNode"}},
        {QT_TRANSLATE_NOOP("ObjectGroups", "Data sources"), 20, {"DataModel", "DataVariable"}},
        {QT_TRANSLATE_NOOP("ObjectGroups", "Worlds"), 30, {"NavigationWorld"}},
        {QT_TRANSLATE_NOOP("ObjectGroups", "Trainers"), 40, {"GraphTrainer", "AbstractTrainer", "HnnTrainer", "HnnNodeTrainer"}},
        {QT_TRANSLATE_NOOP("ObjectGroups", "Controllers"), 50, {"PendulumController", "PidController", "KatanaController"}},
        {QT_TRANSLATE_NOOP("ObjectGroups", "Experiments and evaluations"), 60,
         {"PendulumExperiment", "KatanaExperiment", "HnnExperiment", "PendulumEvaluation", "KatanaEvaluation"}},
    };
    for (const auto& g : builtIn)
        for (const char* base : g.bases)
            add(QString::fromLatin1(base), QCoreApplication::translate("ObjectGroups", g.group), g.order);
}

bool ObjectGroups::add(const QString& base, const QString& group, int order) {
    groupOfBase_[base] = group;
    order_[group] = order;
    return true;
}

QString ObjectGroups::other() { return QCoreApplication::translate("ObjectGroups", "Other"); }

QString ObjectGroups::groupOf(const QString& type) const {
    const QStringList chain = FWSerializableFactory::instance().hierarchyOf(type);
    for (auto it = chain.crbegin(); it != chain.crend(); ++it) {
        const auto found = groupOfBase_.find(*it);
        if (found != groupOfBase_.end()) return found->second;
    }
    return other();
}

int ObjectGroups::orderOf(const QString& group) const {
    const auto found = order_.find(group);
    return found == order_.end() ? INT_MAX : found->second;
}
