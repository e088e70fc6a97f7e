#pragma once

#include <pybind11/pybind11.h>

// The parts of the module, one per topic, called in this order by
// Module.cpp (each part's classes derive from the ones before).
namespace Bindings {

// fgcontrol.load, Setup, Object: setups, the object tree, parameters.
void bindSetups(pybind11::module_& m);
// FactorGraph, Variable, Factor, InferenceResult, read_model.
void bindGraphs(pybind11::module_& m);
// GraphTrainer, DataModel, Pendulum, Experiment.
void bindTraining(pybind11::module_& m);

}  // namespace Bindings
