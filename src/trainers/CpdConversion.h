#pragma once

class FactorNode;

// Turns a trained JPD factor into the conditional distribution of one of
// its variables given the others (Fig. 3.5): every slice along `outputAxis`
// is normalised to sum 1 (FactorNode::normalizeAlong; a slice that sums to
// 0 — a context never seen in training — stays 0). The factor is
// then switched to CPD mode when it has at least two variables: its table
// no longer is a JPD but a directed relation, and CPD mode (Fig. 3.11) makes
// every outgoing message be computed from a table normalised along that
// message's output axis. The message to the output variable is the same
// with or without the mode (the table is already normalised along it), so
// inference of the output (eq. 3.11, the CPDMS) does not change; messages to
// the other variables are then directed too, instead of treating the CPD as
// a joint distribution. One operation for the editor's factor dialog and
// for the experiment setups.
//
// Throws FWError for a null factor or an axis outside [0, dimensionality).
void convertToCpd(FactorNode* factor, int outputAxis);
