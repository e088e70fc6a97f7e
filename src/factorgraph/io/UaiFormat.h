#pragma once

#include <iosfwd>
#include <map>
#include <string>

#include "factorgraph/engine/DiscreteModel.h"
#include "framework/FWError.h"  // thrown by everything here
#include "factorgraph/io/FgFormat.h"  // ReadLimits

// UAI inference-competition files: the model (.uai, MARKOV or BAYES) and the
// evidence (.evid), plus the evidence given on the command line. See
// docs/file-formats.md ("Interchange formats").
//
// A .uai table varies the LAST variable of a scope fastest; DiscreteFactor
// varies the first fastest. The reader therefore reverses each scope and
// copies the table unchanged. Variables keep the file's index order and are
// labelled "0", "1", ... BAYES tables are read as plain factors (cpd = false):
// the product of the CPTs is the joint, which is all inference needs.
DiscreteModel readUai(std::istream& in, const std::string& fileName, const ReadLimits& limits = {});
DiscreteModel readUaiFile(const std::string& path, const ReadLimits& limits = {});

// Writes a MARKOV file (every scope reversed back, full precision). Labels
// are not stored: variable i of the model is UAI variable i. The model is
// validated first; throws FWError if the stream fails.
void writeUai(std::ostream& out, const DiscreteModel& model);
// The same into a file, written aside and renamed over `path` (AtomicFile);
// errors name the file.
void writeUaiFile(const std::string& path, const DiscreteModel& model);

// Observed states: UAI variable number -> state.
using StateEvidence = std::map<int, int>;

// Reads an .evid file. Accepted: the UAI-2014 form "N v1 x1 ... vN xN" and
// the older UAI-2010 form whose first line holds only the number of samples
// (which must be 1) followed by that line. Numbers may be spread over
// several lines; '#' lines are skipped. A variable given twice with the same
// state is accepted, with different states it is an error. With `model`,
// variables and states are also checked against it (by label, see
// evidenceFromStates) and errors name the line.
StateEvidence readUaiEvid(std::istream& in, const std::string& fileName);
StateEvidence readUaiEvid(std::istream& in, const std::string& fileName, const DiscreteModel& model);
StateEvidence readUaiEvidFile(const std::string& path);
StateEvidence readUaiEvidFile(const std::string& path, const DiscreteModel& model);

// One-hot Evidence (one entry per model variable; unobserved ones empty).
// Variable v is the model variable labelled "v": for a model read from .uai
// that is variable index v, and for its libDAI conversion (.fg with labels =
// UAI indices) it is the same variable. Throws FWError for an unknown
// variable or a state out of range.
Evidence evidenceFromStates(const StateEvidence& states, const DiscreteModel& model);

// The CLI's "--evidence LABEL=STATE,LABEL=STATE,...": labels as in the model
// (white space around items is ignored, an empty string means no evidence).
// Throws FWError (parameter "--evidence") on a syntax error, an unknown
// label, a state out of range or a label given twice with different states.
Evidence parseEvidenceSpec(const std::string& spec, const DiscreteModel& model);
