#include "python/Handles.h"

#include "control/PendulumExperiment.h"
#include "control/hnn/HnnExperiment.h"
#include "control/katana/KatanaExperiment.h"
#include "datasources/DataModel.h"
#include "datasources/pendulum/PendulumBaseModel.h"
#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"
#include "trainers/GraphTrainer.h"

namespace py = pybind11;

void SetupHandle::checkIdle() const {
    if (busy)
        throw FWError("the setup is busy (" + busyWith +
                      " is running on it in another thread); wait until it has finished");
}

ObjectHandle::ObjectHandle(SetupPtr setup, FWSerializable* object)
    : setup_(std::move(setup)), object_(object), id_(object->id()) {}

FWSerializable& ObjectHandle::object() const {
    setup_->checkIdle();
    // isAlive first: only a live object may be asked for its id and root.
    if (!FWSerializable::isAlive(object_) || object_->id() != id_ || object_->root() != setup_->root.get())
        throw FWError("object " + std::to_string(id_) + " is no longer in its setup (it was deleted or moved out)");
    return *object_;
}

BusyScope::BusyScope(SetupHandle& setup, const std::string& what) : setup_(setup) {
    setup_.checkIdle();
    setup_.busy = true;
    setup_.busyWith = what;
}

BusyScope::~BusyScope() {
    setup_.busy = false;
    setup_.busyWith.clear();
}

py::object wrap(const SetupPtr& setup, FWSerializable* object) {
    if (!object) return py::none();
    if (dynamic_cast<FactorGraph*>(object)) return py::cast(GraphHandle(setup, object));
    if (dynamic_cast<VariableNode*>(object)) return py::cast(VariableHandle(setup, object));
    if (dynamic_cast<FactorNode*>(object)) return py::cast(FactorHandle(setup, object));
    if (dynamic_cast<GraphTrainer*>(object)) return py::cast(TrainerHandle(setup, object));
    if (dynamic_cast<PendulumBaseModel*>(object)) return py::cast(PendulumHandle(setup, object));
    if (dynamic_cast<DataModel*>(object)) return py::cast(DataModelHandle(setup, object));
    if (dynamic_cast<PendulumExperiment*>(object) || dynamic_cast<HnnExperiment*>(object) ||
        dynamic_cast<KatanaExperiment*>(object))
        return py::cast(ExperimentHandle(setup, object));
    return py::cast(ObjectHandle(setup, object));
}
