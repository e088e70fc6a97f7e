#include "gui/factortable/FactorExpression.h"

#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"

#include <muParser.h>

#include <cmath>

QString FactorExpression::identifierFor(const QString& variableName) {
    QString id;
    for (QChar c : variableName)
        id += (c.isLetterOrNumber() && c.unicode() < 128) || c == QLatin1Char('_') ? c : QLatin1Char('_');
    if (id.isEmpty() || id.at(0).isDigit()) id.prepend(QLatin1Char('_'));
    return id;
}

QStringList FactorExpression::identifiersFor(const FactorNode& factor) {
    QStringList ids;
    const auto& vars = factor.variables();
    for (std::size_t axis = 0; axis < vars.size(); ++axis) {
        QString id = identifierFor(vars[axis]->name());
        if (ids.contains(id)) id += QStringLiteral("_%1").arg(axis);
        ids << id;
    }
    return ids;
}

FactorExpression::Outcome FactorExpression::evaluate(const FactorNode& factor, const QString& expression) {
    Outcome out;
    const QStringList ids = identifiersFor(factor);
    const std::vector<int> dims = factor.dims();
    std::vector<double> values(dims.size(), 0.0);
    mu::Parser parser;
    try {
        for (int i = 0; i < ids.size(); ++i)
            parser.DefineVar(ids[i].toStdString(), &values[static_cast<std::size_t>(i)]);
        parser.SetExpr(expression.toStdString());
        parser.Eval();  // parses: a syntax error shows up here, before any entry
    } catch (const mu::Parser::exception_type& e) {
        out.error = QString::fromStdString(e.GetMsg());
        out.position = e.GetPos();
        return out;
    }

    out.table.resize(factor.tableSize());
    std::vector<int> state(dims.size(), 0);
    try {
        for (std::size_t i = 0; i < out.table.size(); ++i) {
            for (std::size_t a = 0; a < dims.size(); ++a) values[a] = state[a];
            const double v = parser.Eval();
            if (!std::isfinite(v) || v < 0) {
                QStringList at;
                for (std::size_t a = 0; a < dims.size(); ++a) at << QStringLiteral("%1=%2").arg(ids[static_cast<int>(a)]).arg(state[a]);
                out.error = QStringLiteral("the expression gives %1 at %2; factor entries must be finite and >= 0")
                                .arg(v)
                                .arg(at.join(QStringLiteral(", ")));
                out.table.clear();
                return out;
            }
            out.table[i] = v;
            // Next state, first axis fastest (the table's memory order).
            for (std::size_t a = 0; a < dims.size(); ++a) {
                if (++state[a] < dims[a]) break;
                state[a] = 0;
            }
        }
    } catch (const mu::Parser::exception_type& e) {
        out.error = QString::fromStdString(e.GetMsg());
        out.position = e.GetPos();
        out.table.clear();
        return out;
    }
    out.ok = true;
    return out;
}
