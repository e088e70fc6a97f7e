#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "factorgraph/io/FgFormat.h"
#include "factorgraph/io/UaiFormat.h"
#include "framework/FWError.h"

namespace fs = std::filesystem;

namespace {

const std::string kData = FGC_IO_TEST_DATA;

const char* const kInstances[] = {"Alchemy_11", "CSP_12", "DBN_11", "Grids_11", "Grids_12",
                                  "Pedigree_11", "Promedus_15", "Promedus_24", "Segmentation_11"};

DiscreteModel uaiFromText(const std::string& text, const ReadLimits& limits = {}) {
    std::istringstream in(text);
    return readUai(in, "test.uai", limits);
}

void expectUaiError(const std::string& text, long line, const std::string& fragment) {
    try {
        uaiFromText(text);
        ADD_FAILURE() << "no error for:\n" << text;
    } catch (const FWError& e) {
        EXPECT_EQ(e.where().file, "test.uai") << e.what();
        EXPECT_EQ(e.where().line, line) << e.what();
        EXPECT_NE(std::string(e.what()).find("test.uai:" + std::to_string(line) + ": "), std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
}

// Cardinalities listed in a .MAR file ("MAR", nvars, then per variable its
// cardinality and that many probabilities).
std::vector<int> marCardinalities(const std::string& path) {
    std::ifstream in(path);
    std::string tag;
    std::size_t n = 0;
    in >> tag >> n;
    std::vector<int> cards(n);
    for (int& c : cards) {
        in >> c;
        double p;
        for (int i = 0; i < c; ++i) in >> p;
    }
    return cards;
}

std::size_t referenceFactorCount(const std::string& path) {
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("# nfactors\t", 0) == 0) return std::stoul(line.substr(11));
    return 0;
}

const char* kSmallMarkov =
    "MARKOV\n"
    "3\n"
    "2 2 3\n"
    "3\n"
    "1 0\n"
    "2 0 1\n"
    "2 1 2\n"
    "\n"
    "2\n 0.436 0.564\n"
    "\n"
    "4\n 0.128 0.872\n 0.920 0.080\n"
    "\n"
    "6\n 0.210 0.333 0.457\n 0.811 0.000 0.189\n";

}  // namespace

TEST(UaiRead, EveryInstanceMatchesItsMarFileAndReferenceCounts) {
    for (const char* name : kInstances) {
        SCOPED_TRACE(name);
        const std::string base = kData + "/uai/" + name + ".uai";
        const DiscreteModel m = readUaiFile(base);
        EXPECT_NO_THROW(m.validate());
        const std::vector<int> cards = marCardinalities(base + ".MAR");
        ASSERT_EQ(m.variables.size(), cards.size());
        for (std::size_t i = 0; i < cards.size(); ++i) {
            EXPECT_EQ(m.variables[i].label, std::to_string(i));
            EXPECT_EQ(m.variables[i].states, cards[i]);
        }
        const StateEvidence evid = readUaiEvidFile(base + ".evid", m);
        // The reference ran on the .fg conversion, which adds one unary factor
        // per observed variable.
        EXPECT_EQ(m.factors.size() + evid.size(),
                  referenceFactorCount(kData + "/uai/reference/" + name + ".jtree.tsv"));
    }
}

TEST(UaiRead, InstanceSizesFromTheReadme) {
    const DiscreteModel grids = readUaiFile(kData + "/uai/Grids_11.uai");
    EXPECT_EQ(grids.variables.size(), 100u);
    EXPECT_EQ(grids.factors.size(), 300u);
    const DiscreteModel pedigree = readUaiFile(kData + "/uai/Pedigree_11.uai");
    EXPECT_EQ(pedigree.variables.size(), 385u);
    EXPECT_EQ(readUaiEvidFile(kData + "/uai/Pedigree_11.uai.evid").size(), 37u);
}

TEST(UaiRead, ReversesEachScopeAndCopiesTheTable) {
    const DiscreteModel m = uaiFromText(kSmallMarkov);
    ASSERT_EQ(m.variables.size(), 3u);
    EXPECT_EQ(m.variables[2].label, "2");
    EXPECT_EQ(m.variables[2].states, 3);
    ASSERT_EQ(m.factors.size(), 3u);
    EXPECT_EQ(m.factors[0].variables, (std::vector<int>{0}));
    EXPECT_EQ(m.factors[1].variables, (std::vector<int>{1, 0}));
    EXPECT_EQ(m.factors[2].variables, (std::vector<int>{2, 1}));
    EXPECT_EQ(m.factors[2].table, (std::vector<double>{0.210, 0.333, 0.457, 0.811, 0.000, 0.189}));
    // UAI: entry (x1=1, x2=0) is at 1*3+0 = 3; DiscreteFactor {2,1}: x2 + 3*x1 = 3.
    EXPECT_EQ(m.factors[2].table[3], 0.811);
}

TEST(UaiRead, BayesIsReadAsPlainFactors) {
    std::string text = kSmallMarkov;
    text.replace(0, 6, "BAYES");
    const DiscreteModel m = uaiFromText(text);
    EXPECT_EQ(m.factors.size(), 3u);
    for (const DiscreteFactor& f : m.factors) EXPECT_FALSE(f.cpd);
}

TEST(UaiRead, ToleratesCrlfCommentsAndLowerCaseType) {
    std::string text = "# comment\r\nmarkov\r\n1\r\n2\r\n1\r\n1 0\r\n2\r\n0.5 1.5\r\n";
    const DiscreteModel m = uaiFromText(text);
    EXPECT_EQ(m.factors[0].table, (std::vector<double>{0.5, 1.5}));
}

TEST(UaiVersusFg, EachInstanceAndItsConversionHaveTheSameTables) {
    for (const char* name : kInstances) {
        SCOPED_TRACE(name);
        const DiscreteModel uai = readUaiFile(kData + "/uai/" + name + ".uai");
        const StateEvidence evid = readUaiEvidFile(kData + "/uai/" + name + ".uai.evid");
        const DiscreteModel fg = readFgFile(kData + "/uai/fg/" + name + ".fg");
        ASSERT_EQ(fg.factors.size(), uai.factors.size() + evid.size());
        for (std::size_t i = 0; i < uai.factors.size(); ++i) {
            const DiscreteFactor& a = uai.factors[i];
            const DiscreteFactor& b = fg.factors[i];
            ASSERT_EQ(a.variables.size(), b.variables.size()) << "factor " << i;
            for (std::size_t j = 0; j < a.variables.size(); ++j)
                EXPECT_EQ(uai.variables[static_cast<std::size_t>(a.variables[j])].label,
                          fg.variables[static_cast<std::size_t>(b.variables[j])].label)
                    << "factor " << i;
            EXPECT_EQ(a.table, b.table) << "factor " << i;
        }
        // The appended unary factors are the evidence, one-hot, in file order.
        std::map<int, int> fromFactors;
        for (std::size_t i = uai.factors.size(); i < fg.factors.size(); ++i) {
            const DiscreteFactor& f = fg.factors[i];
            ASSERT_EQ(f.variables.size(), 1u);
            int state = -1;
            for (std::size_t s = 0; s < f.table.size(); ++s) {
                if (f.table[s] == 1) state = static_cast<int>(s);
                else EXPECT_EQ(f.table[s], 0);
            }
            fromFactors[std::stoi(fg.variables[static_cast<std::size_t>(f.variables[0])].label)] = state;
        }
        EXPECT_EQ(fromFactors, evid);
    }
}

TEST(UaiWrite, RoundTripGivesTheSameModelForEveryInstance) {
    for (const char* name : kInstances) {
        SCOPED_TRACE(name);
        const DiscreteModel m = readUaiFile(kData + "/uai/" + name + ".uai");
        std::ostringstream out;
        writeUai(out, m);
        std::string why;
        EXPECT_TRUE(sameModel(m, uaiFromText(out.str()), &why)) << why;
    }
}

TEST(UaiWrite, ReversesTheAxisOrderBack) {
    std::ostringstream out;
    writeUai(out, uaiFromText("MARKOV\n2\n2 3\n1\n2 0 1\n6\n1 2 3 4 5 6\n"));
    EXPECT_EQ(out.str(), "MARKOV\n2\n2 3\n1\n2 0 1\n\n6\n1 2 3 4 5 6\n");
}

TEST(UaiReadErrors, EmptyFile) { expectUaiError("", 1, "expected MARKOV or BAYES"); }

TEST(UaiReadErrors, UnknownType) { expectUaiError("\nCLIQUE\n", 2, "found 'CLIQUE'"); }

TEST(UaiReadErrors, NonIntegerCardinality) {
    expectUaiError("MARKOV\n2\n2 x\n", 3, "expected the cardinality of variable 1");
}

TEST(UaiReadErrors, CardinalityBelowOne) {
    expectUaiError("MARKOV\n1\n0\n0\n", 3, "expected an integer from 1 to 2147483647");
}

TEST(UaiReadErrors, AVariableWithAbsurdlyManyStatesIsRefusedBeforeAllocating) {
    // 22 bytes asking for one variable of 2^27 states.
    expectUaiError("MARKOV\n1\n134217728\n0\n", 3, "has 134217728 states, more than 1048576 (the limit)");
}

TEST(UaiReadErrors, ScopeVariableOutOfRange) {
    expectUaiError("MARKOV\n2\n2 2\n1\n2 0 2\n4\n1 1 1 1\n", 5, "variable 2 of 2 is 2");
}

TEST(UaiReadErrors, VariableRepeatedInAScope) {
    expectUaiError("MARKOV\n2\n2 2\n1\n2 1 1\n4\n1 1 1 1\n", 5, "variable 1 appears twice");
}

TEST(UaiReadErrors, TableCountDoesNotMatchTheScope) {
    expectUaiError("MARKOV\n2\n2 2\n1\n2 0 1\n3\n1 1 1\n", 6, "the number of entries is 3, expected 4");
}

TEST(UaiReadErrors, PrematureEndNamesTheFunction) {
    expectUaiError("MARKOV\n2\n2 2\n2\n1 0\n1 1\n2\n0.5 0.5\n2\n0.25", 10,
                   "the file ends in the table of function 2 of 2, expected entry 2 of 2");
}

TEST(UaiReadErrors, PrematureEndInAScope) {
    expectUaiError("MARKOV\n2\n2 2\n2\n1 0\n2 1", 6, "the file ends in the scope of function 2 of 2, expected variable 2 of 2");
}

TEST(UaiReadErrors, TooManyDeclaredVariablesForTheFileSize) {
    expectUaiError("MARKOV\n100000\n2 2\n", 2, "declares 100000 variables");
}

TEST(UaiReadErrors, TooManyDeclaredFunctionsForTheFileSize) {
    expectUaiError("MARKOV\n1\n2\n100000\n1 0\n", 4, "declares 100000 functions");
}

TEST(UaiReadErrors, NegativeValue) {
    expectUaiError("MARKOV\n1\n2\n1\n1 0\n2\n0.5\n-1\n", 8, "entry 2 of 2 is negative");
}

TEST(UaiReadErrors, NanValue) { expectUaiError("MARKOV\n1\n2\n1\n1 0\n2\nnan 1\n", 7, "is NaN"); }

TEST(UaiReadErrors, TrailingText) {
    expectUaiError("MARKOV\n1\n2\n1\n1 0\n2\n1 1\n1\n", 8, "do not add up");
}

TEST(UaiReadErrors, TableLargerThanTheLimit) {
    // 65536 states are within one variable's limit, 65536^2 entries are not.
    expectUaiError("MARKOV\n2\n65536 65536\n1\n2 0 1\n0\n", 5,
                   "more than " + std::to_string(ReadLimits().maxFactorEntries) + " entries (the limit)");
}

TEST(UaiReadErrors, TableLargerThanTheRestOfTheFile) {
    expectUaiError("MARKOV\n2\n1000 1000\n1\n2 0 1\n1000000\n1 2 3\n", 6, "declares 1000000 entries");
}
