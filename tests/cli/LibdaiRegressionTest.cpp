// Regression against libDAI: `fgcontrol-cli infer` (in-process) on every
// model of tests/data/libdai and tests/data/uai/fg that has reference TSVs
// (layout: tests/data/libdai/README.md), and on the UAI instances with
// their .evid against the competition's exact .MAR / .PR.
//
// Our BP runs with --loopy for the bp_* comparisons: libDAI iterates on trees
// too, and so its sweep counts compare with ours. The default (exact forest
// pass) is compared with the exact references on forests.
#include "CliTestUtil.h"

#include "factorgraph/engine/CompiledGraph.h"
#include "factorgraph/io/FgFormat.h"

#include <QDir>
#include <QFileInfo>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>

using namespace CliTest;

namespace {

struct Model {
    std::string name;     // base name, e.g. "alarm"
    std::string path;     // the .fg
    std::string refBase;  // reference/<name>
};

// For gtest's messages (instead of a byte dump).
void PrintTo(const Model& m, std::ostream* os) { *os << m.path; }

std::vector<Model> models() {
    std::vector<Model> list;
    for (const std::string& dir : {dataDir() + "/libdai", dataDir() + "/uai/fg"}) {
        const std::string refDir = dir == dataDir() + "/libdai" ? dir + "/reference" : dataDir() + "/uai/reference";
        const QStringList files = QDir(q(dir)).entryList({QStringLiteral("*.fg")}, QDir::Files, QDir::Name);
        for (const QString& f : files) {
            Model m;
            m.name = QFileInfo(f).completeBaseName().toStdString();
            m.path = dir + "/" + f.toStdString();
            m.refBase = refDir + "/" + m.name;
            if (QFileInfo::exists(q(m.refBase + ".bp_seqfix.tsv")) || QFileInfo::exists(q(m.refBase + ".jtree.tsv")))
                list.push_back(m);
        }
    }
    return list;
}

// Largest |ours - reference| over every entry; infinity on a missing
// variable or a length mismatch.
double maxDifference(const InferOutput& ours, const Reference& ref) {
    double d = 0.0;
    if (ours.labels.size() != ref.labels.size()) return INFINITY;
    for (const std::string& label : ref.labels) {
        auto it = ours.byLabel.find(label);
        if (it == ours.byLabel.end() || it->second.size() != ref.marginals.at(label).size()) return INFINITY;
        for (std::size_t k = 0; k < it->second.size(); ++k)
            d = std::max(d, std::fabs(it->second[k] - ref.marginals.at(label)[k]));
    }
    return d;
}

InferOutput infer(const Model& m, QStringList extra, CliResult* run = nullptr) {
    const CliResult r = cli(QStringList{"infer", q(m.path)} + extra);
    if (run) *run = r;
    InferOutput o;
    if (r.rc != 0) {
        o.problem = "exit " + std::to_string(r.rc) + ": " + r.err;
        return o;
    }
    return parseInfer(r.out);
}

bool isForest(const Model& m) { return CompiledGraph(readFgFile(m.path)).isForest(); }

// Models where our converged BP legitimately ends at another fixed point than
// libDAI's (see docs/results-engine.md): Pedigree_11 is symmetric under
// swapping the two parents' haplotype variables; BP SEQFIX has two mirror
// fixed points with the same Bethe free energy, and which one the sweep
// reaches is decided by rounding (sweep counts close, e.g. 262 vs 262 or 282 vs 262 depending on rounding).
const std::set<std::string> mirrorFixedPoint = {"Pedigree_11"};

class LibdaiRegression : public ::testing::TestWithParam<Model> {};

}  // namespace

TEST_P(LibdaiRegression, ExactMatchesExactAndJtree) {
    const Model& m = GetParam();
    const Reference exactRef = readReference(m.refBase + ".exact.tsv");
    const Reference jtree = readReference(m.refBase + ".jtree.tsv");
    if (!exactRef.exists && !jtree.exists) GTEST_SKIP() << "no exact reference";
    const InferOutput ours = infer(m, {"--method", "exact"});
    ASSERT_TRUE(ours.ok) << ours.problem;
    EXPECT_TRUE(ours.converged);
    EXPECT_EQ(ours.iterations, 1);
    for (const Reference* ref : {&exactRef, &jtree}) {
        if (!ref->exists) continue;
        const double dm = maxDifference(ours, *ref);
        std::printf("[ libDAI ] %-16s exact     max|dP| %.1e |dlogZ| %.1e vs %s\n", m.name.c_str(), dm,
                    std::fabs(ours.logZ - ref->logZ), ref->meta.at("method").substr(0, 5).c_str());
        EXPECT_LE(dm, 1e-9) << ref->meta.at("method");
        ASSERT_TRUE(ref->hasLogZ);
        EXPECT_NEAR(ours.logZ, ref->logZ, 1e-9 * std::max(1.0, std::fabs(ref->logZ))) << ref->meta.at("method");
    }
}

// The exact MAP (max-product on the junction tree) against libDAI's
// JTREE MAXPROD: the same log score and the same max-marginals (ties make
// the states themselves ambiguous, the max-marginals are not).
TEST_P(LibdaiRegression, ExactMapMatchesJtreeMap) {
    const Model& m = GetParam();
    const Reference map = readReference(m.refBase + ".jtree_map.tsv");
    if (!map.exists || !map.hasLogScore) GTEST_SKIP() << "no jtree_map reference";
    const InferOutput ours = infer(m, {"--method", "exact-map"});
    ASSERT_TRUE(ours.ok) << ours.problem;
    ASSERT_TRUE(ours.hasMap);
    ASSERT_EQ(ours.map.size(), ours.labels.size());
    std::printf("[ libDAI ] %-16s exact-map logScore ours %.12g JTREE MAP %.12g\n", m.name.c_str(), ours.logZ,
                map.logScore);
    EXPECT_NEAR(ours.logZ, map.logScore, 1e-9 * std::max(1.0, std::fabs(map.logScore)));
    EXPECT_LE(maxDifference(ours, map), 1e-9);
}

TEST_P(LibdaiRegression, BeliefPropagationMatchesLibdai) {
    const Model& m = GetParam();
    for (const auto& [tag, schedule] : std::vector<std::pair<std::string, std::string>>{
             {"bp_seqfix", "seq"}, {"bp_parall", "parallel"}}) {
        SCOPED_TRACE(m.name + "." + tag);
        const Reference ref = readReference(m.refBase + "." + tag + ".tsv");
        CliResult run;
        const InferOutput ours = infer(m, {"--schedule", q(schedule), "--loopy"}, &run);
        if (!ref.exists) {
            if (QFileInfo::exists(q(m.refBase + "." + tag + ".FAILED.txt"))) {
                // libDAI aborted ("Quantity not normalizable"); we either
                // converge or refuse cleanly, never crash.
                std::printf("[ libDAI ] %s %s: libDAI failed; ours: %s\n", m.name.c_str(), tag.c_str(),
                            run.rc == 0 ? "ran" : run.err.c_str());
                if (run.rc != 0) {
                    EXPECT_EQ(run.rc, 2);
                    EXPECT_TRUE(run.out.empty());
                    EXPECT_NE(run.err.find("probability zero"), std::string::npos) << run.err;
                }
            }
            continue;
        }
        ASSERT_TRUE(ours.ok) << ours.problem;
        const bool refConverged = ref.meta.at("converged") == "yes";
        const int refIterations = std::atoi(ref.meta.at("iters").c_str());
        const double dm = maxDifference(ours, ref);
        const double dz = std::fabs(ours.logZ - ref.logZ);
        std::printf("[ libDAI ] %-16s %-9s max|dP| %.1e |dlogZ| %.1e iterations %d/%d converged %s/%s\n",
                    m.name.c_str(), tag.c_str(), dm, dz, ours.iterations, refIterations,
                    ours.converged ? "yes" : "no", refConverged ? "yes" : "no");
        RecordProperty(tag + "_iterations_ours", ours.iterations);
        RecordProperty(tag + "_iterations_libdai", refIterations);
        EXPECT_EQ(ours.converged, refConverged);
        if (!refConverged) continue;  // no fixed point to compare with
        EXPECT_NEAR(ours.logZ, ref.logZ, 1e-6 * std::max(1.0, std::fabs(ref.logZ)));
        if (mirrorFixedPoint.count(m.name)) {
            // Which mirror fixed point is reached, and how fast, depends on
            // rounding (the optimiser's choices too): only logZ is compared,
            // and the sweep count must stay of the same order.
            EXPECT_LE(ours.iterations, 3 * refIterations);
            continue;
        }
        EXPECT_LE(dm, 1e-6);
        // Equal sweep counts except where libDAI's first sweep leaves every
        // belief unchanged (uniform marginals): libDAI then still makes a
        // second sweep, we stop after one.
        EXPECT_LE(std::abs(ours.iterations - refIterations), 1);
    }
}

TEST_P(LibdaiRegression, ForestPassIsExact) {
    const Model& m = GetParam();
    if (!isForest(m)) GTEST_SKIP() << "loopy";
    const Reference jtree = readReference(m.refBase + ".jtree.tsv");
    const Reference seq = readReference(m.refBase + ".bp_seqfix.tsv");
    const InferOutput ours = infer(m, {});
    ASSERT_TRUE(ours.ok) << ours.problem;
    EXPECT_TRUE(ours.converged);
    EXPECT_EQ(ours.iterations, 1);
    if (jtree.exists) {
        EXPECT_LE(maxDifference(ours, jtree), 1e-9);
        EXPECT_NEAR(ours.logZ, jtree.logZ, 1e-9);
    }
    if (seq.exists) {
        EXPECT_LE(maxDifference(ours, seq), 1e-6);
        EXPECT_NEAR(ours.logZ, seq.logZ, 1e-6);
    }
}

TEST_P(LibdaiRegression, MaxProductLogScore) {
    const Model& m = GetParam();
    const Reference map = readReference(m.refBase + ".jtree_map.tsv");
    if (!map.exists || !map.hasLogScore) GTEST_SKIP() << "no jtree_map reference";
    const InferOutput ours = infer(m, {"--method", "maxprod"});
    ASSERT_TRUE(ours.ok) << ours.problem;
    ASSERT_TRUE(ours.hasMap);
    ASSERT_EQ(ours.map.size(), ours.labels.size());
    std::printf("[ libDAI ] %-16s maxprod   logScore ours %.10g JTREE MAP %.10g converged %s (%d)\n",
                m.name.c_str(), ours.logZ, map.logScore, ours.converged ? "yes" : "no", ours.iterations);
    // No assignment scores higher than the exact MAP, and where the MAP has
    // positive probability the decode finds one that has too (greedy
    // decoding alone decodes probability zero on maxprodbug2 and
    // Pedigree_11; the search of MapSearch.h repairs that).
    EXPECT_LE(ours.logZ, map.logScore + 1e-9 * std::max(1.0, std::fabs(map.logScore)));
    if (std::isfinite(map.logScore)) {
        EXPECT_TRUE(std::isfinite(ours.logZ)) << "decoded probability zero";
    }
    if (isForest(m)) {
        // Max-product with backtracking is exact on forests (ties: compare
        // the score, not the states).
        EXPECT_NEAR(ours.logZ, map.logScore, 1e-9 * std::max(1.0, std::fabs(map.logScore)));
        EXPECT_LE(maxDifference(ours, map), 1e-9);
    }
}

// Loopy graphs with ties in the max-marginals: the consistent decoding
// (factor by factor, then iterated conditional modes) finds the exact MAP
// score where independent argmaxes gave an assignment of probability zero.
// On maxprodbug2 (every max-marginal uniform) only the decode along the
// graph does.
TEST(LibdaiRegressionMap, LoopyTiesDecodeToTheExactMapScore) {
    for (const Model& m : models()) {
        if (m.name != "maxprodbug" && m.name != "maxprodbug2" && m.name != "maxprodbug3") continue;
        const Reference map = readReference(m.refBase + ".jtree_map.tsv");
        ASSERT_TRUE(map.exists && map.hasLogScore) << m.name;
        const InferOutput ours = infer(m, {"--method", "maxprod"});
        ASSERT_TRUE(ours.ok) << ours.problem;
        EXPECT_NEAR(ours.logZ, map.logScore, 1e-9 * std::max(1.0, std::fabs(map.logScore))) << m.name;
    }
}

INSTANTIATE_TEST_SUITE_P(Models, LibdaiRegression, ::testing::ValuesIn(models()),
                         [](const ::testing::TestParamInfo<Model>& info) { return info.param.name; });

// UAI instances with their evidence against the competition's exact
// marginals (.MAR, 6 digits) and log10 Z (.PR).
namespace {

struct UaiInstance {
    std::string name, path;
};

void PrintTo(const UaiInstance& u, std::ostream* os) { *os << u.path; }

std::vector<UaiInstance> uaiInstances() {
    std::vector<UaiInstance> list;
    const std::string dir = dataDir() + "/uai";
    for (const QString& f : QDir(q(dir)).entryList({QStringLiteral("*.uai")}, QDir::Files, QDir::Name))
        if (QFileInfo::exists(q(dir + "/" + f.toStdString() + ".MAR")))
            list.push_back({QFileInfo(f).completeBaseName().toStdString(), dir + "/" + f.toStdString()});
    return list;
}

class UaiReference : public ::testing::TestWithParam<UaiInstance> {};

}  // namespace

TEST_P(UaiReference, MarginalsAndPartitionFunction) {
    const UaiInstance& u = GetParam();
    const QStringList method{"--method", "exact"};
    const CliResult r = cli(QStringList{"infer", q(u.path), "--evid", q(u.path + ".evid")} + method);
    ASSERT_EQ(r.rc, 0) << r.err;
    const InferOutput ours = parseInfer(r.out);
    ASSERT_TRUE(ours.ok) << ours.problem;

    std::istringstream mar(readAll(u.path + ".MAR"));
    std::string word;
    mar >> word;
    ASSERT_EQ(word, "MAR");
    std::size_t n = 0;
    mar >> n;
    ASSERT_EQ(n, ours.marginals.size());
    for (std::size_t v = 0; v < n; ++v) {
        std::size_t k = 0;
        mar >> k;
        ASSERT_EQ(k, ours.marginals[v].size());
        for (std::size_t s = 0; s < k; ++s) {
            double p = 0.0;
            mar >> p;
            EXPECT_NEAR(ours.marginals[v][s], p, 1e-5) << "variable " << v << " state " << s;
        }
    }
    std::istringstream pr(readAll(u.path + ".PR"));
    double log10Z = 0.0;
    pr >> word >> log10Z;
    ASSERT_EQ(word, "PR");
    EXPECT_NEAR(ours.logZ / std::log(10.0), log10Z, 1e-3);
}

// The .uai read with its .evid (evidence as clamping) reaches libDAI's BP
// SEQFIX fixed point on the .fg conversion (evidence as unary 0/1 factors).
TEST_P(UaiReference, UaiWithEvidMatchesLibdaiBpOnConversion) {
    const UaiInstance& u = GetParam();
    const Reference ref = readReference(dataDir() + "/uai/reference/" + u.name + ".bp_seqfix.tsv");
    if (!ref.exists) GTEST_SKIP() << "no bp_seqfix reference";
    if (ref.meta.at("converged") != "yes") GTEST_SKIP() << "libDAI's BP did not converge";
    const CliResult r = cli({"infer", q(u.path), "--evid", q(u.path + ".evid")});
    ASSERT_EQ(r.rc, 0) << r.err;
    const InferOutput ours = parseInfer(r.out);
    ASSERT_TRUE(ours.ok) << ours.problem;
    EXPECT_TRUE(ours.converged);
    EXPECT_NEAR(ours.logZ, ref.logZ, 1e-6 * std::max(1.0, std::fabs(ref.logZ)));
    std::printf("[ libDAI ] %-16s .uai+.evid bp seq: iterations %d/%s\n", u.name.c_str(), ours.iterations,
                ref.meta.at("iters").c_str());
    if (!mirrorFixedPoint.count(u.name)) {
        EXPECT_LE(maxDifference(ours, ref), 1e-6);
    }
}

INSTANTIATE_TEST_SUITE_P(Instances, UaiReference, ::testing::ValuesIn(uaiInstances()),
                         [](const ::testing::TestParamInfo<UaiInstance>& info) { return info.param.name; });
