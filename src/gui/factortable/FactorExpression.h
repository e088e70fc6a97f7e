#pragma once

#include <QString>
#include <QStringList>

#include <vector>

class FactorNode;

// Fills a factor's table from an expression over its connected variables
// (§2.5 "a simple expression evaluator"), e.g. `exp(-abs(A - Aplus1))` or
// `A == B ? 1 : 0.01`. Each variable stands for its state index (0-based)
// at the entry being computed. The expression is parsed by muparser
// (arithmetic, comparisons, ?:, common functions; no code execution).
//
// Variable names become muparser identifiers: characters other than
// letters, digits and '_' turn into '_', a leading digit gets a '_' prefix,
// and a name that would then clash gets the axis number appended ("x_1").
class FactorExpression {
public:
    struct Outcome {
        bool ok = false;
        std::vector<double> table;  // in the factor's memory order
        QString error;              // muparser's message or a value problem
        int position = -1;          // 0-based character position of a syntax error, -1 if none
    };

    // The identifier of each axis, in axis order.
    static QStringList identifiersFor(const FactorNode& factor);
    static QString identifierFor(const QString& variableName);

    // Evaluates over every entry; the factor is not changed.
    static Outcome evaluate(const FactorNode& factor, const QString& expression);
};
