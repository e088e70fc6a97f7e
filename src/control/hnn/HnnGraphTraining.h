#pragma once

#include "control/hnn/HnnWorldRun.h"

#include <atomic>

class HnnTrainer;

// The trainer dock's and the tests' way to train the HNN of a setup: one
// run of trainer.trainingSteps() steps of §4.5.2's exploration on the
// trainer's world, starting from what the graph's network has learned.
struct HnnGraphTraining {
    HnnNetwork network;  // the trained network (store it with HnnGraphBinding)
    HnnRunResult result;
};

// Reads everything from the trainer and its graph (compiles the graph's
// HNN, takes each node's rule settings from its node trainer) and trains a
// copy: the graph is not changed. Throws FWError naming the trainer for a
// missing graph or world, or a graph without a complete HNN for the world.
// `onStep` watches each step (runHnnTraining).
HnnGraphTraining trainHnnGraph(const HnnTrainer& trainer, const std::atomic<bool>* cancel = nullptr,
                               const HnnEvaluationCallback& onEvaluation = {}, const HnnStepObserver& onStep = {});

// The run's settings as trainHnnGraph uses them (for views that show them).
HnnRunSettings hnnRunSettingsOf(const HnnTrainer& trainer);
