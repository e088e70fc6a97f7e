#include "factorgraph/engine/CompiledGraph.h"

#include "RandomModels.h"
#include "framework/FWError.h"

#include <gtest/gtest.h>

namespace {

DiscreteModel chainOfThree() {
    DiscreteModel m;
    m.variables = {{"a", 2}, {"b", 3}, {"c", 4}};
    m.factors.push_back({{1, 0}, std::vector<double>(6, 1.0), false});
    m.factors.push_back({{1, 2}, std::vector<double>(12, 2.0), true});
    return m;
}

TEST(CompiledGraph, LaysOutTablesEdgesAndStridesFlat) {
    CompiledGraph g(chainOfThree());
    ASSERT_EQ(g.variableCount(), 3);
    ASSERT_EQ(g.factorCount(), 2);
    ASSERT_EQ(g.edgeCount(), 4);
    EXPECT_EQ(g.tableOffset(0), 0u);
    EXPECT_EQ(g.tableOffset(1), 6u);
    EXPECT_EQ(g.tableSize(1), 12u);
    EXPECT_EQ(g.edge(1, 1), 3);
    EXPECT_EQ(g.edgeVariable(3), 2);
    EXPECT_EQ(g.edgeFactor(3), 1);
    EXPECT_EQ(g.edgeAxis(3), 1);
    EXPECT_EQ(g.factorStrides(1)[0], 1u);
    EXPECT_EQ(g.factorStrides(1)[1], 3u);  // first axis (b, 3 states) fastest
    EXPECT_EQ(g.factorDims(0)[0], 3);
    EXPECT_EQ(g.messageOffset(0), 0u);
    EXPECT_EQ(g.messageOffset(1), 3u);
    EXPECT_EQ(g.messageBufferSize(), 3u + 2u + 3u + 4u);
    ASSERT_EQ(g.variableDegree(1), 2);
    EXPECT_EQ(g.variableEdgesBegin(1)[0], 0);
    EXPECT_EQ(g.variableEdgesBegin(1)[1], 2);
    EXPECT_TRUE(g.isCpd(1));
    EXPECT_FALSE(g.isCpd(0));
}

TEST(CompiledGraph, DetectsForestsAndCycles) {
    EXPECT_TRUE(CompiledGraph(chainOfThree()).isForest());
    EXPECT_TRUE(CompiledGraph(testmodels::randomTree(5, 12)).isForest());
    DiscreteModel m = chainOfThree();
    m.factors.push_back({{2, 0}, std::vector<double>(8, 1.0), false});  // closes a - b - c - a
    EXPECT_FALSE(CompiledGraph(m).isForest());
    DiscreteModel twice = chainOfThree();
    twice.factors.push_back(twice.factors[0]);  // two factors on the same pair form a cycle
    EXPECT_FALSE(CompiledGraph(twice).isForest());
}

TEST(CompiledGraph, RejectsInconsistentModels) {
    DiscreteModel m = chainOfThree();
    m.factors[0].table.pop_back();
    EXPECT_THROW(CompiledGraph{m}, FWError);
    m = chainOfThree();
    m.factors[0].variables = {1, 1};
    EXPECT_THROW(CompiledGraph{m}, FWError);
    m = chainOfThree();
    m.factors[0].table[2] = -1.0;
    EXPECT_THROW(CompiledGraph{m}, FWError);
    m = chainOfThree();
    m.factors[0].variables = {1, 7};
    EXPECT_THROW(CompiledGraph{m}, FWError);
    m = chainOfThree();
    m.variables[0].states = 0;
    EXPECT_THROW(CompiledGraph{m}, FWError);
}

TEST(CompiledGraph, SetFactorTableUpdatesTableAndCpdCache) {
    CompiledGraph g(chainOfThree());
    // Uniform table: conditional along axis 1 (c, 4 states) is 1/4.
    EXPECT_DOUBLE_EQ(g.cpdTable(1, 1)[5], 0.25);
    std::vector<double> t(12, 0.0);
    t[0] = 3.0;  // b = 0, c = 0 only; other configurations of b have zero slices
    t[3] = 1.0;  // b = 0, c = 1
    g.setFactorTable(1, t.data());
    EXPECT_EQ(g.table(1)[0], 3.0);
    EXPECT_DOUBLE_EQ(g.cpdTable(1, 1)[0], 0.75);
    EXPECT_DOUBLE_EQ(g.cpdTable(1, 1)[3], 0.25);
    EXPECT_DOUBLE_EQ(g.cpdTable(1, 1)[1], 0.0);  // zero slice stays zero
    EXPECT_DOUBLE_EQ(g.cpdTable(1, 0)[0], 1.0);    // along b with c = 0
    EXPECT_DOUBLE_EQ(g.cpdTable(1, 0)[7], 0.0);    // zero slice along b stays zero
    t[4] = -2.0;
    EXPECT_THROW(g.setFactorTable(1, t.data()), FWError);
}

}  // namespace
