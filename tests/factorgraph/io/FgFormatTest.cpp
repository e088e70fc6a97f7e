#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "factorgraph/io/FgFormat.h"
#include "framework/FWError.h"

namespace fs = std::filesystem;

namespace {

const std::string kData = FGC_IO_TEST_DATA;

DiscreteModel fgFromText(const std::string& text, const ReadLimits& limits = {}) {
    std::istringstream in(text);
    return readFg(in, "test.fg", limits);
}

// The reader must throw an FWError that names the file and the line, and
// whose message contains `fragment`.
void expectFgError(const std::string& text, long line, const std::string& fragment, const ReadLimits& limits = {}) {
    try {
        fgFromText(text, limits);
        ADD_FAILURE() << "no error for:\n" << text;
    } catch (const FWError& e) {
        EXPECT_EQ(e.where().file, "test.fg") << e.what();
        EXPECT_EQ(e.where().line, line) << e.what();
        EXPECT_NE(std::string(e.what()).find("test.fg:" + std::to_string(line) + ": "), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
}

struct ReferenceFacts {
    std::size_t nvars = 0;
    std::size_t nfactors = 0;
    std::vector<std::pair<std::string, int>> variables;  // label, states (ascending label)
};

// nvars, nfactors and the "var" lines of a libDAI reference TSV.
ReferenceFacts readReference(const std::string& path) {
    ReferenceFacts facts;
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream fields(line);
        std::string key, value, probs;
        std::getline(fields, key, '\t');
        std::getline(fields, value, '\t');
        if (key == "# nvars") facts.nvars = std::stoul(value);
        if (key == "# nfactors") facts.nfactors = std::stoul(value);
        if (key == "var") {
            std::getline(fields, probs, '\t');
            int states = 1;
            for (char c : probs) states += c == ',';
            facts.variables.emplace_back(value, states);
        }
    }
    return facts;
}

std::string writeToString(const DiscreteModel& m, const FgWriteOptions& options = {}) {
    std::ostringstream out;
    writeFg(out, m, options);
    return out.str();
}

const char* kTiny =
    "1\n"
    "\n"
    "2\n"
    "5 3\n"
    "2 3\n"
    "6\n"
    "0 1.0\n1 2.0\n2 3.0\n3 4.0\n4 5.0\n5 6.0\n";

}  // namespace

TEST(FgRead, EveryLibdaiFileMatchesItsReferenceCountsAndCardinalities) {
    int files = 0;
    for (const auto& entry : fs::directory_iterator(kData + "/libdai")) {
        if (entry.path().extension() != ".fg") continue;
        ++files;
        SCOPED_TRACE(entry.path().string());
        const DiscreteModel m = readFgFile(entry.path().string());
        EXPECT_NO_THROW(m.validate());
        const ReferenceFacts ref =
            readReference(kData + "/libdai/reference/" + entry.path().stem().string() + ".jtree.tsv");
        EXPECT_EQ(m.variables.size(), ref.nvars);
        EXPECT_EQ(m.factors.size(), ref.nfactors);
        ASSERT_EQ(m.variables.size(), ref.variables.size());
        for (std::size_t i = 0; i < m.variables.size(); ++i) {
            EXPECT_EQ(m.variables[i].label, ref.variables[i].first);
            EXPECT_EQ(m.variables[i].states, ref.variables[i].second);
        }
    }
    EXPECT_EQ(files, 14);
}

TEST(FgRead, EveryUaiConversionMatchesItsReferenceCounts) {
    int files = 0;
    for (const auto& entry : fs::directory_iterator(kData + "/uai/fg")) {
        ++files;
        SCOPED_TRACE(entry.path().string());
        const DiscreteModel m = readFgFile(entry.path().string());
        const ReferenceFacts ref =
            readReference(kData + "/uai/reference/" + entry.path().stem().string() + ".jtree.tsv");
        EXPECT_EQ(m.variables.size(), ref.nvars);
        EXPECT_EQ(m.factors.size(), ref.nfactors);
    }
    EXPECT_EQ(files, 9);
}

TEST(FgRead, HandCheckedExampleKeepsFileAxisOrderAndTable) {
    const DiscreteModel m = fgFromText(kTiny);
    ASSERT_EQ(m.variables.size(), 2u);
    // Variables by ascending label; the factor keeps the file order (5 first).
    EXPECT_EQ(m.variables[0].label, "3");
    EXPECT_EQ(m.variables[0].states, 3);
    EXPECT_EQ(m.variables[1].label, "5");
    EXPECT_EQ(m.variables[1].states, 2);
    ASSERT_EQ(m.factors.size(), 1u);
    EXPECT_EQ(m.factors[0].variables, (std::vector<int>{1, 0}));
    EXPECT_EQ(m.factors[0].table, (std::vector<double>{1, 2, 3, 4, 5, 6}));
    EXPECT_FALSE(m.factors[0].cpd);
    // P(x5) = (1+3+5, 2+4+6)/21 with the first variable fastest.
    double p5[2] = {0, 0};
    for (int idx = 0; idx < 6; ++idx) p5[idx % 2] += m.factors[0].table[static_cast<std::size_t>(idx)];
    EXPECT_EQ(p5[0], 9);
    EXPECT_EQ(p5[1], 12);
}

TEST(FgRead, UnlistedEntriesAreZeroAndRepeatedIndexLastWins) {
    const DiscreteModel m = fgFromText("1\n\n1\n0\n4\n3\n2 5\n1 7\n2 0.5\n");
    EXPECT_EQ(m.factors[0].table, (std::vector<double>{0, 7, 0.5, 0}));
}

TEST(FgRead, ZeroesFileListsAZeroEntry) {
    const DiscreteModel m = readFgFile(kData + "/libdai/zeroes1.fg");
    ASSERT_EQ(m.factors.size(), 3u);
    EXPECT_EQ(m.factors[0].table, (std::vector<double>{0, 1}));
}

TEST(FgRead, LabelsNeedNotBeContiguousAndAreSortedNumerically) {
    const DiscreteModel m = fgFromText("2\n\n1\n10\n2\n0\n\n2\n9 007\n3 2\n0\n");
    ASSERT_EQ(m.variables.size(), 3u);
    EXPECT_EQ(m.variables[0].label, "7");
    EXPECT_EQ(m.variables[1].label, "9");
    EXPECT_EQ(m.variables[2].label, "10");
    EXPECT_EQ(m.factors[1].variables, (std::vector<int>{1, 0}));
}

TEST(FgRead, SkipsCommentLinesAnywhereAndToleratesCrlf) {
    const std::string text =
        "# top\r\n1\r\n# after header\r\n\r\n2\r\n  # indented comment\r\n5 3\r\n2 3\r\n6\r\n0 1.0\r\n1 2.0\r\n"
        "# between entries\r\n2 3.0\r\n3 4.0\r\n4 5.0\r\n5 6.0\r\n# trailing";
    const DiscreteModel m = fgFromText(text);
    EXPECT_TRUE(sameModel(m, fgFromText(kTiny)));
}

TEST(FgRead, AcceptsValueSpellingsAndTabs) {
    const DiscreteModel m = fgFromText("1\n1\n0\n5\n5\n0\t1\n1 2.0\n2 1e0\n3 .5e1\n4 +3\n");
    EXPECT_EQ(m.factors[0].table, (std::vector<double>{1, 2, 1, 5, 3}));
}

TEST(FgRead, EmptyModelHasNoFactors) {
    const DiscreteModel m = fgFromText("0\n");
    EXPECT_TRUE(m.variables.empty());
    EXPECT_TRUE(m.factors.empty());
}

TEST(FgRoundTrip, ReadWriteReadGivesTheSameModelForEveryLibdaiFile) {
    for (const auto& entry : fs::directory_iterator(kData + "/libdai")) {
        if (entry.path().extension() != ".fg") continue;
        SCOPED_TRACE(entry.path().string());
        const DiscreteModel m = readFgFile(entry.path().string());
        for (bool onlyNonZeros : {false, true}) {
            FgWriteOptions options;
            options.onlyNonZeros = onlyNonZeros;
            options.comment = "round trip\nsecond line";
            std::string why;
            EXPECT_TRUE(sameModel(m, fgFromText(writeToString(m, options)), &why)) << why;
        }
    }
}

TEST(FgRoundTrip, KeepsFullPrecision) {
    DiscreteModel m;
    m.variables = {{"0", 3}};
    DiscreteFactor f;
    f.variables = {0};
    f.table = {0.1, 1.0 / 3.0, 5e-324};
    m.factors.push_back(f);
    const DiscreteModel back = fgFromText(writeToString(m));
    EXPECT_EQ(back.factors[0].table, m.factors[0].table);
}

TEST(FgWrite, WritesVariablesInAxisOrderAndAllEntries) {
    const std::string text = writeToString(fgFromText(kTiny));
    EXPECT_EQ(text, "1\n\n2\n5 3\n2 3\n6\n0 1\n1 2\n2 3\n3 4\n4 5\n5 6\n");
}

TEST(FgWrite, OnlyNonZerosLeavesZeroEntriesOut) {
    FgWriteOptions options;
    options.onlyNonZeros = true;
    const std::string text = writeToString(fgFromText("1\n1\n0\n3\n2\n0 0\n2 4\n"), options);
    EXPECT_EQ(text, "1\n\n1\n0\n3\n1\n2 4\n");
}

TEST(FgWrite, NonIntegerLabelsAreReplacedByVariableIndices) {
    DiscreteModel m;
    m.variables = {{"rain", 2}, {"wet", 2}};
    DiscreteFactor f;
    f.variables = {1, 0};
    f.table = {1, 2, 3, 4};
    m.factors.push_back(f);
    EXPECT_FALSE(fgLabelsUsable(m));
    EXPECT_EQ(writeToString(m), "1\n\n2\n1 0\n2 2\n4\n0 1\n1 2\n2 3\n3 4\n");
    const DiscreteModel back = fgFromText(writeToString(m));
    EXPECT_EQ(back.variables[0].label, "0");
    EXPECT_EQ(back.factors[0].variables, (std::vector<int>{1, 0}));
}

TEST(FgWrite, NonCanonicalOrDuplicateLabelsAreNotUsable) {
    DiscreteModel m;
    m.variables = {{"07", 2}};
    EXPECT_FALSE(fgLabelsUsable(m));
    m.variables = {{"-1", 2}};
    EXPECT_FALSE(fgLabelsUsable(m));
    m.variables = {{"4", 2}, {"4", 2}};
    EXPECT_FALSE(fgLabelsUsable(m));
    m.variables = {{"4", 2}, {"0", 2}};
    EXPECT_TRUE(fgLabelsUsable(m));
}

TEST(FgWrite, RejectsAnInvalidModel) {
    DiscreteModel m;
    m.variables = {{"0", 2}};
    DiscreteFactor f;
    f.variables = {0};
    f.table = {1};  // should have 2 entries
    m.factors.push_back(f);
    std::ostringstream out;
    EXPECT_THROW(writeFg(out, m), FWError);
}

TEST(FgWrite, FileThatCannotBeOpenedNamesThePath) {
    try {
        writeFgFile("/nonexistent-dir/x.fg", fgFromText(kTiny));
        ADD_FAILURE();
    } catch (const FWError& e) {
        EXPECT_EQ(e.where().file, "/nonexistent-dir/x.fg");
    }
}

TEST(FgReadErrors, EmptyFileNeedsAHeader) { expectFgError("", 1, "expected the number of factors"); }

TEST(FgReadErrors, NonIntegerHeader) { expectFgError("# c\nMARKOV\n", 2, "found 'MARKOV'"); }

TEST(FgReadErrors, NegativeHeader) { expectFgError("-1\n", 1, "expected the number of factors"); }

TEST(FgReadErrors, HeaderMustBeAloneOnItsLine) { expectFgError("1 1\n0\n1\n", 1, "alone on its line"); }

TEST(FgReadErrors, NonIntegerLabel) { expectFgError("1\n\n1\nx\n2\n0\n", 4, "expected variable label 1 of 1"); }

TEST(FgReadErrors, NonIntegerIndex) { expectFgError("1\n\n1\n0\n2\n1\n0.5 1\n", 7, "expected the index of entry 1 of 1"); }

TEST(FgReadErrors, NegativeLabel) { expectFgError("1\n\n1\n-5\n2\n0\n", 4, "is -5, expected an integer >= 0"); }

TEST(FgReadErrors, PrematureEndNamesTheFactor) {
    expectFgError("2\n\n1\n0\n2\n0\n\n2\n10    11\n", 9,
                  "the file ends in factor 2 of 2, expected the cardinality of variable 10");
}

TEST(FgReadErrors, PrematureEndInEntries) {
    expectFgError("1\n\n1\n0\n2\n2\n0 0.25\n1", 8,
                  "the file ends in factor 1 of 1, expected the value of entry 2 of 2");
}

TEST(FgReadErrors, TooManyDeclaredFactorsForTheFileSize) {
    expectFgError("1000000\n\n1\n0\n2\n0\n", 1, "declares 1000000 factors");
}

TEST(FgReadErrors, TooManyDeclaredEntriesForTheFileSize) {
    expectFgError("1\n\n1\n0\n2\n99999999999\n0 1\n", 6, "declares 99999999999 entries");
}

TEST(FgReadErrors, TooManyDeclaredVariablesForTheFileSize) {
    expectFgError("1\n\n500\n0 1\n", 3, "declares 500 variables");
}

TEST(FgReadErrors, CountsThatDoNotAddUp) {
    expectFgError("1\n\n1\n0\n2\n1\n0 1\n1 1\n", 8, "do not add up");
}

TEST(FgReadErrors, LabelRepeatedInsideAFactor) {
    expectFgError("1\n\n2\n4 4\n2 2\n0\n", 4, "label 4 appears twice");
}

TEST(FgReadErrors, InconsistentCardinalityNamesBothFactors) {
    expectFgError("2\n\n1\n3\n2\n0\n\n1\n3\n4\n0\n", 10, "variable 3 has 4 states here but 2 in factor 1 (line 5)");
}

TEST(FgReadErrors, CardinalityBelowOne) {
    expectFgError("1\n\n1\n0\n0\n0\n", 5, "expected an integer from 1 to 2147483647");
}

TEST(FgReadErrors, IndexOutsideTheTable) {
    expectFgError("1\n\n2\n0 1\n2 3\n1\n6 1\n", 7, "index 6 of entry 1 of 1 is outside the table (0..5)");
}

TEST(FgReadErrors, NegativeIndex) { expectFgError("1\n\n1\n0\n2\n1\n-1 1\n", 7, "outside the table"); }

TEST(FgReadErrors, NegativeValue) { expectFgError("1\n\n1\n0\n2\n1\n0 -1\n", 7, "is negative"); }

TEST(FgReadErrors, NanValue) { expectFgError("1\n\n1\n0\n2\n1\n0 nan\n", 7, "is NaN"); }

TEST(FgReadErrors, InfiniteValue) {
    expectFgError("1\n\n1\n0\n2\n1\n0 inf\n", 7, "is infinite");
    expectFgError("1\n\n1\n0\n2\n1\n0 1e999\n", 7, "is infinite");
}

TEST(FgReadErrors, ValueThatIsNotANumber) { expectFgError("1\n\n1\n0\n2\n1\n0 abc\n", 7, "is not a number"); }

TEST(FgRead, TinyValuesUnderflowToZero) {
    EXPECT_EQ(fgFromText("1\n\n1\n0\n2\n1\n0 1e-400\n").factors[0].table[0], 0.0);
}

TEST(FgReadErrors, TableLargerThanTheLimitIsRefusedBeforeAllocating) {
    // 65536^2 = 2^32 entries: refused although nothing is listed.
    const std::string limit = "more than " + std::to_string(ReadLimits().maxFactorEntries) + " entries (the limit)";
    expectFgError("1\n\n2\n0 1\n65536 65536\n0\n", 5, limit);
    // One line of 28 binary variables asks for 2^28 entries (2 GiB).
    std::string labels, states;
    for (int v = 0; v < 28; ++v) {
        labels += (v ? " " : "") + std::to_string(v);
        states += v ? " 2" : "2";
    }
    expectFgError("1\n\n28\n" + labels + "\n" + states + "\n0\n", 5, limit);
}

TEST(FgReadErrors, TableSizeOverflowIsCaught) {
    expectFgError("1\n\n3\n0 1 2\n2147483647 2147483647 2147483647\n0\n", 5, "entries (the limit)");
}

TEST(FgReadErrors, TotalSizeLimitCoversAllTables) {
    ReadLimits limits;
    limits.maxTotalEntries = 5;
    expectFgError("2\n\n1\n0\n3\n0\n\n1\n1\n3\n0\n", 10, "entries in all", limits);
}

TEST(FgReadErrors, MissingFileNamesThePath) {
    try {
        readFgFile(kData + "/no-such-file.fg");
        ADD_FAILURE();
    } catch (const FWError& e) {
        EXPECT_EQ(e.where().file, kData + "/no-such-file.fg");
    }
}
