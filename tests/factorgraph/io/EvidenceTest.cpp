#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "factorgraph/io/FgFormat.h"
#include "factorgraph/io/UaiFormat.h"
#include "framework/FWError.h"

namespace {

const std::string kData = FGC_IO_TEST_DATA;

StateEvidence evidFromText(const std::string& text) {
    std::istringstream in(text);
    return readUaiEvid(in, "test.evid");
}

void expectEvidError(const std::string& text, long line, const std::string& fragment,
                     const DiscreteModel* model = nullptr) {
    try {
        std::istringstream in(text);
        if (model) readUaiEvid(in, "test.evid", *model);
        else readUaiEvid(in, "test.evid");
        ADD_FAILURE() << "no error for:\n" << text;
    } catch (const FWError& e) {
        EXPECT_EQ(e.where().file, "test.evid") << e.what();
        EXPECT_EQ(e.where().line, line) << e.what();
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
}

// Variables "0" (2 states), "1" (3 states), "2" (2 states).
DiscreteModel threeVariables() {
    DiscreteModel m;
    m.variables = {{"0", 2}, {"1", 3}, {"2", 2}};
    return m;
}

DiscreteModel namedVariables() {
    DiscreteModel m;
    m.variables = {{"rain", 2}, {"sprinkler", 3}};
    return m;
}

std::string specError(const std::string& spec, const DiscreteModel& m) {
    try {
        parseEvidenceSpec(spec, m);
    } catch (const FWError& e) {
        EXPECT_EQ(e.where().parameter, "--evidence");
        return e.what();
    }
    ADD_FAILURE() << "no error for " << spec;
    return {};
}

}  // namespace

TEST(EvidRead, Uai2014SingleLine) {
    EXPECT_EQ(evidFromText("2 1 2 0 1\n"), (StateEvidence{{1, 2}, {0, 1}}));
}

TEST(EvidRead, NoEvidence) { EXPECT_TRUE(evidFromText("0\n").empty()); }

TEST(EvidRead, OlderLayoutWithASampleCountLine) {
    EXPECT_EQ(evidFromText("1\n2 1 2 0 1\n"), (StateEvidence{{1, 2}, {0, 1}}));
    EXPECT_TRUE(evidFromText("1\n0\n").empty());
}

TEST(EvidRead, Uai2014ItemsMaySpanLines) {
    EXPECT_EQ(evidFromText("2\n1 2\n0 1\n"), (StateEvidence{{1, 2}, {0, 1}}));
}

TEST(EvidRead, IdenticalRepetitionIsAccepted) { EXPECT_EQ(evidFromText("2 1 1 1 1"), (StateEvidence{{1, 1}})); }

TEST(EvidRead, BenchmarkFiles) {
    const StateEvidence promedus = readUaiEvidFile(kData + "/uai/Promedus_24.uai.evid");
    EXPECT_EQ(promedus, (StateEvidence{{63, 1}, {25, 1}, {66, 1}, {44, 1}}));
    EXPECT_TRUE(readUaiEvidFile(kData + "/uai/Grids_11.uai.evid").empty());
}

TEST(EvidReadErrors, EmptyFile) { expectEvidError("", 1, "expected the number of observed variables"); }

TEST(EvidReadErrors, NonIntegerCount) { expectEvidError("x 1 2\n", 1, "found 'x'"); }

TEST(EvidReadErrors, MissingState) {
    expectEvidError("2 1 1 0\n", 1, "the file ends in the evidence, expected the state of observation 2 of 2");
}

TEST(EvidReadErrors, TrailingNumbers) { expectEvidError("1 1 1 0\n", 1, "do not add up"); }

TEST(EvidReadErrors, NegativeState) { expectEvidError("1 0 -1\n", 1, "the state of observation 1 of 1 is -1"); }

TEST(EvidReadErrors, ConflictingRepetition) { expectEvidError("2\n1 1\n1 0\n", 3, "observed twice"); }

TEST(EvidReadErrors, SeveralSamplesAreRefused) {
    expectEvidError("2\n1 0 1\n1 0 0\n", 1, "holds 2 evidence samples");
}

TEST(EvidReadErrors, UnknownVariableAgainstTheModel) {
    const DiscreteModel m = threeVariables();
    expectEvidError("1\n2 0 1 7 0\n", 2, "variable 7, which the model does not have", &m);
}

TEST(EvidReadErrors, StateOutOfRangeAgainstTheModel) {
    const DiscreteModel m = threeVariables();
    expectEvidError("1 1 3", 1, "state 3, expected 0..2", &m);
}

TEST(EvidenceFromStates, MakesOneHotVectorsForObservedVariables) {
    const Evidence e = evidenceFromStates({{1, 2}}, threeVariables());
    ASSERT_EQ(e.size(), 3u);
    EXPECT_TRUE(e[0].empty());
    EXPECT_EQ(e[1], (std::vector<double>{0, 0, 1}));
    EXPECT_TRUE(e[2].empty());
}

TEST(EvidenceFromStates, MatchesVariablesByLabel) {
    // A .fg model orders its variables by label; label "5" is index 1 here.
    DiscreteModel m;
    m.variables = {{"3", 3}, {"5", 2}};
    const Evidence e = evidenceFromStates({{5, 1}}, m);
    EXPECT_TRUE(e[0].empty());
    EXPECT_EQ(e[1], (std::vector<double>{0, 1}));
}

TEST(EvidenceFromStates, RejectsUnknownVariableAndStateOutOfRange) {
    EXPECT_THROW(evidenceFromStates({{3, 0}}, threeVariables()), FWError);
    EXPECT_THROW(evidenceFromStates({{0, 2}}, threeVariables()), FWError);
    EXPECT_THROW(evidenceFromStates({{0, -1}}, threeVariables()), FWError);
}

TEST(EvidenceSpec, ParsesLabelStatePairs) {
    const Evidence e = parseEvidenceSpec("sprinkler=2, rain = 0", namedVariables());
    ASSERT_EQ(e.size(), 2u);
    EXPECT_EQ(e[0], (std::vector<double>{1, 0}));
    EXPECT_EQ(e[1], (std::vector<double>{0, 0, 1}));
}

TEST(EvidenceSpec, EmptySpecMeansNoEvidence) {
    const Evidence e = parseEvidenceSpec("  ", namedVariables());
    ASSERT_EQ(e.size(), 2u);
    EXPECT_TRUE(e[0].empty());
    EXPECT_TRUE(e[1].empty());
}

TEST(EvidenceSpec, UnknownLabel) {
    EXPECT_NE(specError("rain=1,snow=0", namedVariables()).find("unknown variable 'snow' in item 2"),
              std::string::npos);
}

TEST(EvidenceSpec, StateOutOfRange) {
    EXPECT_NE(specError("sprinkler=3", namedVariables()).find("state 3 of 'sprinkler' is out of range 0..2"),
              std::string::npos);
}

TEST(EvidenceSpec, SyntaxErrors) {
    EXPECT_NE(specError("rain", namedVariables()).find("has no '='"), std::string::npos);
    EXPECT_NE(specError("=1", namedVariables()).find("no label"), std::string::npos);
    EXPECT_NE(specError("rain=1,", namedVariables()).find("item 2 is empty"), std::string::npos);
    EXPECT_NE(specError("rain=yes", namedVariables()).find("must be an integer from 0 to 1, found 'yes'"),
              std::string::npos);
}

TEST(EvidenceSpec, ConflictingRepetition) {
    EXPECT_NE(specError("rain=1,rain=0", namedVariables()).find("given twice"), std::string::npos);
}

TEST(EvidenceSpec, WorksWithNumericFgLabels) {
    std::istringstream in("1\n\n2\n5 3\n2 3\n0\n");
    const DiscreteModel m = readFg(in, "t.fg");
    const Evidence e = parseEvidenceSpec("5=1", m);
    EXPECT_EQ(e[1], (std::vector<double>{0, 1}));
}
