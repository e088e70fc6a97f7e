// fgcontrol-cli commands run in-process: list-types, info, resave, convert,
// infer (output layout, evidence, setups) and every kind of bad input.
#include "CliTestUtil.h"

#include "factorgraph/FactorGraph.h"
#include "factorgraph/FactorNode.h"
#include "factorgraph/VariableNode.h"
#include "factorgraph/engine/ExactInference.h"
#include "factorgraph/io/FgFormat.h"
#include "factorgraph/io/UaiFormat.h"
#include "framework/FWRoot.h"
#include "framework/FWSetupFile.h"

#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cmath>
#include <regex>

using namespace CliTest;

namespace {

std::string libdai(const std::string& name) { return dataDir() + "/libdai/" + name; }

class CliTempDir : public ::testing::Test {
protected:
    void SetUp() override { ASSERT_TRUE(dir_.isValid()); }
    std::string path(const std::string& name) const { return dir_.filePath(q(name)).toStdString(); }
    QTemporaryDir dir_;
};

}  // namespace

TEST(CliListTypes, OneLinePerTypeWithParentAndKind) {
    const CliResult r = cli({"list-types"});
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_TRUE(r.err.empty());
    bool factorGraph = false, foo = false, variableNode = false;
    for (const std::string& line : lines(r.out)) {
        const std::vector<std::string> f = split(line, '\t');
        ASSERT_EQ(f.size(), 3u) << line;
        EXPECT_FALSE(f[0].empty());
        EXPECT_FALSE(f[1].empty()) << line;
        EXPECT_TRUE(f[2] == "instantiable" || f[2] == "abstract") << line;
        if (f[0] == "FactorGraph") factorGraph = f[1] == "FWConnectorClass" && f[2] == "instantiable";
        if (f[0] == "Foo") foo = f[2] == "instantiable";
        if (f[0] == "VariableNode") variableNode = f[1] == "Node";
    }
    EXPECT_TRUE(factorGraph) << r.out;
    EXPECT_TRUE(foo) << r.out;
    EXPECT_TRUE(variableNode) << r.out;
    EXPECT_EQ(cli({"list-types", "extra"}).rc, Cli::exitBadInput);
}

TEST(CliRun, UsageAndUnknownCommand) {
    CliResult r = cli({});
    EXPECT_EQ(r.rc, 2);
    EXPECT_TRUE(r.out.empty());
    r = cli({"--help"});
    EXPECT_EQ(r.rc, 0);
    EXPECT_NE(r.out.find("infer MODEL"), std::string::npos);
    r = cli({"frobnicate"});
    EXPECT_EQ(r.rc, 2);
    EXPECT_TRUE(r.out.empty());
    EXPECT_NE(r.err.find("unknown command 'frobnicate'"), std::string::npos);
}

TEST_F(CliTempDir, ConvertFgToSetupThenInfoAndResave) {
    const std::string xml = path("alarm.xml");
    CliResult r;
    r = cli({"convert", q(libdai("alarm.fg")), q(xml)});
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_NE(r.out.find("wrote"), std::string::npos);

    r = cli({"info", q(xml)});
    ASSERT_EQ(r.rc, 0) << r.err;
    const std::vector<std::string> l = lines(r.out);
    ASSERT_GE(l.size(), 3u);
    EXPECT_EQ(l[0].rfind("setup\t" + xml + "\t", 0), 0u) << l[0];
    EXPECT_TRUE(std::regex_match(l[1], std::regex("FactorGraph\talarm\t[0-9]+"))) << l[1];
    int variables = 0, factors = 0;
    for (const std::string& line : l) {
        if (line.rfind("  VariableNode\t", 0) == 0) ++variables;
        if (line.rfind("  FactorNode\t", 0) == 0) ++factors;
    }
    EXPECT_EQ(variables, 37);
    EXPECT_EQ(factors, 37);

    r = cli({"info", q(xml), "--params"});
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_NE(r.out.find("[FactorGraph]"), std::string::npos);
    EXPECT_NE(r.out.find("inference = bp[schedule=seq,"), std::string::npos) << r.out;

    // A resave of a resaved file is byte-identical but for the save revision
    // each save draws anew.
    const std::string b = path("b.xml"), c = path("c.xml");
    ASSERT_EQ(cli({"resave", q(xml), q(b)}).rc, 0);
    r = cli({"resave", q(b), q(c)});
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_EQ(r.out, "wrote " + c + " and " + path("c.data") + "\n");
    const std::string bx = readAll(b), cx = readAll(c);
    EXPECT_FALSE(bx.empty());
    EXPECT_NE(bx, cx);
    EXPECT_EQ(withoutSaveRevision(bx), withoutSaveRevision(cx));
    const std::string bd = readAll(path("b.data")), cd = readAll(path("c.data"));
    EXPECT_FALSE(bd.empty());
    EXPECT_EQ(dataWithoutSaveRevision(bd), dataWithoutSaveRevision(cd));

    // The resaved setup still infers the same as the .fg.
    const CliResult a = cli({"infer", q(libdai("alarm.fg"))});
    const CliResult s = cli({"infer", q(c)});
    ASSERT_EQ(a.rc, 0) << a.err;
    ASSERT_EQ(s.rc, 0) << s.err;
    EXPECT_EQ(a.out, s.out);
}

TEST_F(CliTempDir, ConvertFgSetupFgKeepsModelExactly) {
    for (const char* name : {"alarm.fg", "testfast.fg", "zeroes1.fg", "jtreemapbug.fg", "hoi4.fg"}) {
        SCOPED_TRACE(name);
        const std::string xml = path("m.xml"), fg = path("back.fg"), fg2 = path("back2.FG");
        ASSERT_EQ(cli({"convert", q(libdai(name)), q(xml)}).rc, 0);
        CliResult r = cli({"convert", q(xml), q(fg)});
        ASSERT_EQ(r.rc, 0) << r.err;
        EXPECT_EQ(r.out, "wrote " + fg + "\n");
        EXPECT_TRUE(r.err.empty()) << r.err;
        const DiscreteModel original = readFgFile(libdai(name));
        std::string difference;
        EXPECT_TRUE(sameModel(original, readFgFile(fg), &difference)) << difference;
        // Setup variable names are the labels.
        std::unique_ptr<FWRoot> root = FWSetupFile::load(q(xml), FWSetupFile::dataPathFor(q(xml)));
        ASSERT_EQ(root->children().size(), 1u);
        auto* graph = dynamic_cast<FactorGraph*>(root->children().front());
        ASSERT_NE(graph, nullptr);
        EXPECT_TRUE(sameModel(original, graph->toDiscreteModel(), &difference)) << difference;
        // .fg -> .fg (upper-case extension) too.
        ASSERT_EQ(cli({"convert", q(libdai(name)), q(fg2)}).rc, 0);
        EXPECT_TRUE(sameModel(original, readFgFile(fg2), &difference)) << difference;
    }
}

TEST_F(CliTempDir, ConvertUaiToFgAndSetup) {
    const std::string uai = dataDir() + "/uai/Promedus_24.uai";
    const std::string fg = path("p.fg"), xml = path("p.xml");
    CliResult r = cli({"convert", q(uai), q(fg)});
    ASSERT_EQ(r.rc, 0) << r.err;
    const DiscreteModel original = readUaiFile(uai);
    std::string difference;
    EXPECT_TRUE(sameModel(original, readFgFile(fg), &difference)) << difference;
    r = cli({"convert", q(uai), q(xml)});
    ASSERT_EQ(r.rc, 0) << r.err;
    r = cli({"info", q(xml)});
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_TRUE(std::regex_search(r.out, std::regex("\nFactorGraph\tPromedus_24\t"))) << r.out.substr(0, 200);
    // Inference on the .uai, its .fg and its setup agrees exactly.
    const std::string a = cli({"infer", q(uai)}).out;
    EXPECT_FALSE(a.empty());
    EXPECT_EQ(a, cli({"infer", q(fg)}).out);
    EXPECT_EQ(a, cli({"infer", q(xml)}).out);
}

// .fg -> .uai -> .fg: the same variables (state counts) and factors (scopes
// and every table entry, to the last bit). Labels survive only where they
// are 0..n-1 (a .uai has indices only); hoi4.fg's are not, and convert says so.
TEST_F(CliTempDir, ConvertFgToUaiAndBackKeepsTheFactors) {
    for (const char* name : {"alarm.fg", "testfast.fg", "hoi4.fg", "zeroes1.fg"}) {
        SCOPED_TRACE(name);
        const std::string uai = path("m.uai"), back = path("back.fg");
        CliResult r = cli({"convert", q(libdai(name)), q(uai)});
        ASSERT_EQ(r.rc, 0) << r.err;
        EXPECT_EQ(r.out, "wrote " + uai + "\n");
        const bool labelsAreIndices = std::string(name) != "hoi4.fg";
        EXPECT_EQ(r.err.find("stores no labels") == std::string::npos, labelsAreIndices) << r.err;
        ASSERT_EQ(cli({"convert", q(uai), q(back)}).rc, 0);
        const DiscreteModel original = readFgFile(libdai(name));
        const DiscreteModel viaUai = readUaiFile(uai);
        const DiscreteModel again = readFgFile(back);
        for (const DiscreteModel* m : {&viaUai, &again}) {
            ASSERT_EQ(m->variables.size(), original.variables.size());
            for (std::size_t v = 0; v < original.variables.size(); ++v)
                EXPECT_EQ(m->variables[v].states, original.variables[v].states) << "variable " << v;
            ASSERT_EQ(m->factors.size(), original.factors.size());
            for (std::size_t f = 0; f < original.factors.size(); ++f) {
                EXPECT_EQ(m->factors[f].variables, original.factors[f].variables) << "factor " << f;
                ASSERT_EQ(m->factors[f].table.size(), original.factors[f].table.size()) << "factor " << f;
                for (std::size_t e = 0; e < original.factors[f].table.size(); ++e)
                    EXPECT_EQ(m->factors[f].table[e], original.factors[f].table[e]) << "factor " << f << " entry " << e;
            }
        }
        std::string difference;
        if (labelsAreIndices) {
            EXPECT_TRUE(sameModel(original, again, &difference)) << difference;
        }
    }
}

// A setup whose variables have names: the .uai numbers them, and says so.
TEST_F(CliTempDir, ConvertSetupToUaiNotesTheLostLabels) {
    FWRoot root;
    auto* graph = new FactorGraph(QStringLiteral("named"), &root);
    VariableNode* a = graph->addVariable(QStringLiteral("angle"), 3);
    VariableNode* b = graph->addVariable(QStringLiteral("speed"), 2);
    graph->addFactor(QStringLiteral("f"), {a, b})->setTable({1, 2, 3, 4, 5, 6});
    const std::string xml = path("named.xml"), uai = path("named.uai");
    FWSetupFile::save(root, q(xml), FWSetupFile::dataPathFor(q(xml)));
    const CliResult r = cli({"convert", q(xml), q(uai)});
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_NE(r.err.find("convert: note: .uai stores no labels"), std::string::npos) << r.err;
    const DiscreteModel m = readUaiFile(uai);
    ASSERT_EQ(m.variables.size(), 2u);
    EXPECT_EQ(m.variables[0].states, 3);
    EXPECT_EQ(m.variables[1].states, 2);
    ASSERT_EQ(m.factors.size(), 1u);
    EXPECT_EQ(m.factors[0].variables, (std::vector<int>{0, 1}));
    EXPECT_EQ(m.factors[0].table, (std::vector<double>{1, 2, 3, 4, 5, 6}));
}

TEST_F(CliTempDir, ConvertRefusals) {
    const std::string xml = path("m.xml");
    ASSERT_EQ(cli({"convert", q(libdai("testfast.fg")), q(xml)}).rc, 0);
    struct Case {
        QStringList args;
        std::string message;
    };
    const std::vector<Case> cases = {
        {{"convert", q(libdai("testfast.fg")), q(path("out.txt"))}, "unknown output format '.txt'"},
        {{"convert", q(path("in.dat")), q(path("out.fg"))}, "unknown input format '.dat'"},
        {{"convert", q(path("missing.fg")), q(path("out.fg"))}, "missing.fg: cannot open"},
        {{"convert", q(path("missing.xml")), q(path("out.fg"))}, "missing.xml: cannot open"},
        {{"convert", q(xml), q(path("out.fg")), "--graph", "nope"}, "no FactorGraph named 'nope'"},
        {{"convert", q(libdai("testfast.fg"))}, "needs IN and OUT"},
        {{"convert", q(libdai("testfast.fg")), q(path("a.fg")), q(path("b.fg"))}, "too many arguments"},
        {{"convert", "--frob", q(libdai("testfast.fg")), q(path("a.fg"))}, "unknown option '--frob'"},
        {{"convert", q(libdai("testfast.fg")), q(path("no-such-dir/out.uai"))}, "no-such-dir/out.uai"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.args.join(' ').toStdString());
        const CliResult r = cli(c.args);
        EXPECT_EQ(r.rc, 2);
        EXPECT_TRUE(r.out.empty());
        EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    }
    EXPECT_FALSE(QFileInfo::exists(q(path("out.fg"))));
    const CliResult help = cli({"convert", "--help"});
    EXPECT_EQ(help.rc, 0);
    EXPECT_NE(help.out.find("usage: fgcontrol-cli convert"), std::string::npos);
}

TEST(CliInfer, OutputLayoutIsExact) {
    // tiny_2var_order from FORMAT.md: label 5 (2 states) first, then label 3
    // (3 states); value = idx + 1 with idx = x5 + 2 * x3; Z = 21.
    QTemporaryDir dir;
    const std::string fg = dir.filePath("tiny.fg").toStdString();
    writeAll(fg, "1\n\n2\n5 3\n2 3\n6\n0 1.0\n1 2.0\n2 3.0\n3 4.0\n4 5.0\n5 6.0\n");
    CliResult r = cli({"infer", q(fg)});
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_TRUE(r.err.empty());
    const std::vector<std::string> l = lines(r.out);
    ASSERT_EQ(l.size(), 4u) << r.out;
    // Tree: exact, one forest pass.
    const std::regex num("-?[0-9.]+(e[-+][0-9]+)?");
    std::smatch m;
    ASSERT_TRUE(std::regex_match(l[0], m, std::regex("logZ\t(.*)"))) << l[0];
    EXPECT_NEAR(std::strtod(m[1].str().c_str(), nullptr), std::log(21.0), 1e-14);
    // Variables in ascending label order: 3 then 5.
    ASSERT_TRUE(std::regex_match(l[1], m, std::regex("3\t(\\S+) (\\S+) (\\S+)"))) << l[1];
    EXPECT_NEAR(std::strtod(m[1].str().c_str(), nullptr), 3.0 / 21, 1e-15);
    EXPECT_NEAR(std::strtod(m[2].str().c_str(), nullptr), 7.0 / 21, 1e-15);
    EXPECT_NEAR(std::strtod(m[3].str().c_str(), nullptr), 11.0 / 21, 1e-15);
    ASSERT_TRUE(std::regex_match(l[2], m, std::regex("5\t(\\S+) (\\S+)"))) << l[2];
    EXPECT_NEAR(std::strtod(m[1].str().c_str(), nullptr), 9.0 / 21, 1e-15);
    EXPECT_NEAR(std::strtod(m[2].str().c_str(), nullptr), 12.0 / 21, 1e-15);
    EXPECT_EQ(l[3], "converged\tyes\t1");
    // At least 10 significant digits (we print 17).
    EXPECT_GE(split(split(l[1], '\t')[1], ' ')[0].size(), 12u);

    r = cli({"infer", q(fg), "--method", "exact"});
    ASSERT_EQ(r.rc, 0) << r.err;
    const InferOutput exact = parseInfer(r.out);
    ASSERT_TRUE(exact.ok) << exact.problem;
    EXPECT_TRUE(exact.converged);
    EXPECT_EQ(exact.iterations, 1);
    EXPECT_FALSE(exact.hasMap);
    EXPECT_NEAR(exact.logZ, std::log(21.0), 1e-14);

    // Max-product: log score of the MAP (x5 = 1, x3 = 2: value 6), the
    // max-marginals, and the map line in variable-line order (3, 5).
    r = cli({"infer", q(fg), "--method=maxprod"});
    ASSERT_EQ(r.rc, 0) << r.err;
    const std::vector<std::string> lm = lines(r.out);
    ASSERT_EQ(lm.size(), 5u) << r.out;
    EXPECT_EQ(lm[3], "map\t2 1");
    const InferOutput mp = parseInfer(r.out);
    ASSERT_TRUE(mp.ok) << mp.problem;
    EXPECT_NEAR(mp.logZ, std::log(6.0), 1e-14);
    ASSERT_EQ(mp.labels, (std::vector<std::string>{"3", "5"}));
    // Max-marginal of x3: max over x5 = (2, 4, 6) normalised.
    EXPECT_NEAR(mp.marginals[0][2], 0.5, 1e-14);

    // The exact MAP by the junction tree prints the same.
    r = cli({"infer", q(fg), "--method", "exact-map"});
    ASSERT_EQ(r.rc, 0) << r.err;
    const std::vector<std::string> le = lines(r.out);
    ASSERT_EQ(le.size(), 5u) << r.out;
    EXPECT_EQ(le[3], "map\t2 1");
    EXPECT_EQ(le[4], "converged\tyes\t1");
    const InferOutput em = parseInfer(r.out);
    ASSERT_TRUE(em.ok) << em.problem;
    EXPECT_NEAR(em.logZ, std::log(6.0), 1e-14);
    EXPECT_NEAR(em.marginals[0][2], 0.5, 1e-14);
    EXPECT_NEAR(mp.marginals[0][0], 1.0 / 6, 1e-14);

    // Evidence: x3 = 1 leaves entries 3 and 4: P(x5) = (3, 4) / 7, Z = 7.
    r = cli({"infer", q(fg), "--evidence", "3=1"});
    ASSERT_EQ(r.rc, 0) << r.err;
    const InferOutput ev = parseInfer(r.out);
    ASSERT_TRUE(ev.ok) << ev.problem;
    EXPECT_NEAR(ev.logZ, std::log(7.0), 1e-14);
    EXPECT_NEAR(ev.byLabel.at("5")[0], 3.0 / 7, 1e-15);
    EXPECT_NEAR(ev.byLabel.at("3")[1], 1.0, 1e-15);

    const CliResult help = cli({"infer", "--help"});
    EXPECT_EQ(help.rc, 0);
    EXPECT_TRUE(help.err.empty());
    EXPECT_NE(help.out.find("usage: fgcontrol-cli infer MODEL"), std::string::npos);
    EXPECT_NE(help.out.find("log score"), std::string::npos);
}

TEST(CliInfer, TimingGoesToStderrAndLeavesStdoutAlone) {
    // Every method, with evidence: stdout is the same byte for byte, and
    // stderr holds exactly the three phase lines with non-negative seconds.
    const std::string uai = dataDir() + "/uai/Promedus_24.uai";
    for (const char* method : {"bp", "maxprod", "exact", "exact-map"}) {
        SCOPED_TRACE(method);
        const QStringList args{"infer", q(uai), "--evid", q(uai + ".evid"), "--method", method};
        const CliResult plain = cli(args);
        const CliResult timed = cli(args + QStringList{"--timing"});
        ASSERT_EQ(plain.rc, 0) << plain.err;
        ASSERT_EQ(timed.rc, 0) << timed.err;
        EXPECT_TRUE(plain.err.empty()) << plain.err;
        EXPECT_EQ(timed.out, plain.out);
        const std::vector<std::string> l = lines(timed.err);
        ASSERT_EQ(l.size(), 3u) << timed.err;
        const char* phases[] = {"read", "compile", "run"};
        for (std::size_t i = 0; i < 3; ++i) {
            std::smatch m;
            ASSERT_TRUE(std::regex_match(l[i], m, std::regex(std::string("time\t") + phases[i] + "\t([0-9]+\\.[0-9]+)")))
                << l[i];
            const std::string number = m[1].str();  // strtod's end points into it
            char* end = nullptr;
            const double seconds = std::strtod(number.c_str(), &end);
            EXPECT_EQ(*end, '\0') << l[i];
            EXPECT_GE(seconds, 0.0) << l[i];
            EXPECT_TRUE(std::isfinite(seconds)) << l[i];
        }
    }
    // A failing run prints its one error line and no timing.
    QTemporaryDir dir;
    const std::string bad = dir.filePath("bad.fg").toStdString();
    writeAll(bad, "1\n\n2\n0 1\n2 2\n");
    const CliResult failed = cli({"infer", q(bad), "--timing"});
    EXPECT_EQ(failed.rc, 2);
    EXPECT_TRUE(failed.out.empty());
    EXPECT_EQ(std::count(failed.err.begin(), failed.err.end(), '\n'), 1) << failed.err;
    EXPECT_EQ(failed.err.find("time\t"), std::string::npos) << failed.err;
    const CliResult help = cli({"infer", "--help"});
    EXPECT_NE(help.out.find("--timing"), std::string::npos);
}

TEST(CliInfer, UaiVariablesInIndexOrderAndEvidFile) {
    const std::string uai = dataDir() + "/uai/Promedus_24.uai";
    CliResult r = cli({"infer", q(uai), "--evid", q(uai + ".evid")});
    ASSERT_EQ(r.rc, 0) << r.err;
    const InferOutput o = parseInfer(r.out);
    ASSERT_TRUE(o.ok) << o.problem;
    ASSERT_EQ(o.labels.size(), 200u);
    for (std::size_t i = 0; i < o.labels.size(); ++i) EXPECT_EQ(o.labels[i], std::to_string(i));
    // The .evid's evidence equals the same given with --evidence.
    const StateEvidence states = readUaiEvidFile(uai + ".evid");
    ASSERT_FALSE(states.empty());
    std::string spec;
    for (const auto& kv : states) spec += (spec.empty() ? "" : ",") + std::to_string(kv.first) + "=" + std::to_string(kv.second);
    EXPECT_EQ(r.out, cli({"infer", q(uai), "--evidence", q(spec)}).out);
    for (const auto& kv : states)
        EXPECT_NEAR(o.marginals[static_cast<std::size_t>(kv.first)][static_cast<std::size_t>(kv.second)], 1.0, 1e-12);
}

TEST_F(CliTempDir, SetupEvidenceAndGraphChoice) {
    const std::string xml = path("s.xml");
    ASSERT_EQ(cli({"convert", q(libdai("testfast.fg")), q(xml)}).rc, 0);
    // Clamp variable "3" in the setup and add a second graph.
    {
        std::unique_ptr<FWRoot> root = FWSetupFile::load(q(xml), FWSetupFile::dataPathFor(q(xml)));
        auto* graph = dynamic_cast<FactorGraph*>(root->children().front());
        ASSERT_NE(graph, nullptr);
        graph->variableByName("3")->clamp(1);
        auto* other = new FactorGraph(QStringLiteral("other"), root.get());
        other->appendModel(readFgFile(libdai("twofactors.fg")));
        FWSetupFile::save(*root, q(xml), FWSetupFile::dataPathFor(q(xml)));
    }
    CliResult r = cli({"infer", q(xml)});
    EXPECT_EQ(r.rc, 2);
    EXPECT_TRUE(r.out.empty());
    EXPECT_NE(r.err.find("2 FactorGraphs ('testfast', 'other'); choose one with --graph NAME"), std::string::npos) << r.err;

    r = cli({"infer", q(xml), "--graph", "testfast"});
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_EQ(r.out, cli({"infer", q(libdai("testfast.fg")), "--evidence", "3=1"}).out);
    // --evidence on top of the setup's evidence.
    r = cli({"infer", q(xml), "--graph", "testfast", "--evidence", "3=0,7=1"});
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_EQ(r.out, cli({"infer", q(libdai("testfast.fg")), "--evidence", "7=1,3=0"}).out);

    r = cli({"infer", q(xml), "--graph=other"});
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_EQ(r.out, cli({"infer", q(libdai("twofactors.fg"))}).out);

    r = cli({"infer", q(libdai("testfast.fg")), "--graph", "x"});
    EXPECT_EQ(r.rc, 2);
    EXPECT_NE(r.err.find("--graph applies only to a setup"), std::string::npos);
}

TEST(CliInfer, ThreadsAndScheduleOptions) {
    const std::string fg = libdai("testfast.fg");
    const CliResult seq = cli({"infer", q(fg)});
    const CliResult par = cli({"infer", q(fg), "--schedule", "parallel"});
    const CliResult par2 = cli({"infer", q(fg), "--schedule", "parallel", "--threads", "2"});
    ASSERT_EQ(seq.rc, 0);
    ASSERT_EQ(par.rc, 0);
    ASSERT_EQ(par2.rc, 0);
    EXPECT_EQ(par.out, par2.out);  // the engine's parallel schedule is bit-identical
    EXPECT_EQ(parseInfer(seq.out).iterations, 20);
    EXPECT_EQ(parseInfer(par.out).iterations, 30);
    const InferOutput capped = parseInfer(cli({"infer", q(fg), "--max-iter", "3"}).out);
    ASSERT_TRUE(capped.ok);
    EXPECT_FALSE(capped.converged);
    EXPECT_EQ(capped.iterations, 3);
    const InferOutput damped = parseInfer(cli({"infer", q(fg), "--damping", "0.5", "--tol", "1e-6"}).out);
    ASSERT_TRUE(damped.ok);
    EXPECT_TRUE(damped.converged);
    EXPECT_NEAR(damped.byLabel.at("0")[0], parseInfer(seq.out).byLabel.at("0")[0], 1e-5);
}

// Every kind of bad input: exit 2, nothing on stdout, one line on stderr
// that says where (file:line for file contents).
TEST_F(CliTempDir, BadInputGivesExit2AndOneMessage) {
    const std::string good = path("good.fg");
    writeAll(good, "1\n\n1\n0\n2\n2\n0 1\n1 1\n");
    struct Case {
        std::string file, text;  // written first when file is not empty
        QStringList extra;       // after "infer MODEL"
        std::string message;     // expected in stderr
    };
    const std::vector<Case> cases = {
        {"header.fg", "x\n", {}, "header.fg:1:"},
        {"count.fg", "1\n\n1\n0\n2\n3\n0 1\n1 1\n", {}, "count.fg:6:"},
        {"fewfactors.fg", "2\n\n1\n0\n2\n2\n0 1\n1 1\n", {}, "fewfactors.fg:"},
        {"index.fg", "1\n\n1\n0\n2\n2\n0 1\n5 1\n", {}, "index.fg:8: factor 1 of 1: index 5"},
        {"neg.fg", "1\n\n1\n0\n2\n2\n0 1\n1 -1\n", {}, "neg.fg:8:"},
        {"nan.fg", "1\n\n1\n0\n2\n2\n0 1\n1 nan\n", {}, "neg.fg:8:"},
        {"inf.fg", "1\n\n1\n0\n2\n2\n0 1\n1 inf\n", {}, "inf.fg:8:"},
        {"card.fg", "2\n\n1\n0\n2\n1\n0 1\n\n1\n0\n3\n1\n0 1\n", {}, "card.fg:"},
        {"header.uai", "FOO\n1\n2\n1\n1 0\n\n2\n 0.5 0.5\n", {}, "header.uai:1:"},
        {"count.uai", "MARKOV\n1\n2\n1\n1 0\n\n3\n 0.5 0.5 0.5\n", {}, "count.uai:7:"},
        {"neg.uai", "MARKOV\n1\n2\n1\n1 0\n\n2\n 0.5 -0.5\n", {}, "neg.uai:8:"},
        {"scope.uai", "MARKOV\n1\n2\n1\n1 3\n\n2\n 0.5 0.5\n", {}, "scope.uai:"},
        {"unk.evid", "1 5 0\n", {"--evid", "EVID"}, "unk.evid:1:"},
        {"state.evid", "1 0 7\n", {"--evid", "EVID"}, "state.evid:1:"},
        {"", "", {"--evid", "MISSING.evid"}, "MISSING.evid: cannot open"},
        {"", "", {"--evidence", "9=0"}, "unknown variable '9'"},
        {"", "", {"--evidence", "0=2"}, "state 2 of '0' is out of range"},
        {"", "", {"--evidence", "0=x"}, "'--evidence'"},
        {"", "", {"--evidence", "0=0", "--evidence", "0=1"}, "--evidence given twice"},
        {"", "", {"--damping", "2"}, "'--damping': bad value '2'"},
        {"", "", {"--damping", "-0.1"}, "'--damping': bad value"},
        {"", "", {"--damping", "abc"}, "'--damping': bad value"},
        {"", "", {"--threads", "0"}, "'--threads': bad value '0'"},
        {"", "", {"--threads", "1.5"}, "'--threads': bad value"},
        {"", "", {"--max-iter", "0"}, "'--max-iter': bad value '0'"},
        {"", "", {"--max-iter", "99999999999999"}, "'--max-iter': bad value"},
        {"", "", {"--tol", "-1"}, "'--tol': bad value"},
        {"", "", {"--tol", "nan"}, "'--tol': bad value"},
        {"", "", {"--method", "gibbs"}, "'--method': bad value 'gibbs'"},
        {"", "", {"--schedule", "random"}, "'--schedule': bad value 'random'"},
        {"", "", {"--bogus"}, "unknown option '--bogus'"},
        {"", "", {"--tol"}, "option --tol needs a value"},
        {"", "", {"second.fg"}, "more than one model"},
    };
    for (const Case& c : cases) {
        std::string model = good;
        QStringList args{"infer"};
        if (!c.file.empty()) {
            writeAll(path(c.file), c.text);
            if (c.file.size() < 5 || c.file.substr(c.file.size() - 5) != ".evid") model = path(c.file);
        }
        args << q(model);
        for (QString a : c.extra) {
            if (a == "EVID") a = q(path(c.file));
            if (a == "MISSING.evid") a = q(path("MISSING.evid"));
            args << a;
        }
        SCOPED_TRACE(args.join(' ').toStdString());
        const CliResult r = cli(args);
        EXPECT_EQ(r.rc, 2);
        EXPECT_TRUE(r.out.empty()) << r.out;
        const std::string expected = c.message == "neg.fg:8:" && c.file == "nan.fg" ? "nan.fg:8:" : c.message;
        EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    }
    // Missing model, unknown extension, no model at all.
    for (const auto& c : std::vector<std::pair<QStringList, std::string>>{
             {{"infer", q(path("missing.fg"))}, "missing.fg: cannot open"},
             {{"infer", q(path("missing.uai"))}, "missing.uai: cannot open"},
             {{"infer", q(path("missing.xml"))}, "missing.xml: cannot open"},
             {{"infer", q(path("model.bif"))}, "unknown model format '.bif'"},
             {{"infer", q(path("noext"))}, "unknown model format"},
             {{"infer"}, "no model given"},
         }) {
        const CliResult r = cli(c.first);
        EXPECT_EQ(r.rc, 2);
        EXPECT_TRUE(r.out.empty());
        EXPECT_NE(r.err.find(c.second), std::string::npos) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    }
    // Evidence of probability zero (the only non-zero entry is x0 = 1).
    const std::string zero = path("zero.fg");
    writeAll(zero, "1\n\n1\n0\n2\n1\n1 1\n");
    for (const char* method : {"bp", "exact", "maxprod", "exact-map"}) {
        const CliResult r = cli({"infer", q(zero), "--evidence", "0=0", "--method", method});
        EXPECT_EQ(r.rc, 2) << method;
        EXPECT_TRUE(r.out.empty()) << method;
        EXPECT_NE(r.err.find("probability zero"), std::string::npos) << method << ": " << r.err;
    }
    // A setup whose XML is broken.
    const std::string broken = path("broken.xml");
    writeAll(broken, "<?xml version=\"1.0\"?>\n<setup>\n<object\n");
    const CliResult r = cli({"infer", q(broken)});
    EXPECT_EQ(r.rc, 2);
    EXPECT_TRUE(r.out.empty());
    EXPECT_NE(r.err.find("broken.xml:"), std::string::npos) << r.err;
}

TEST_F(CliTempDir, ExactRefusesHugeJunctionTree) {
    // A complete graph on 40 binary variables: one clique of 2^40 entries,
    // beyond the default limit (half the machine's memory) of any machine.
    std::string text = "780\n";
    for (int a = 0; a < 40; ++a)
        for (int b = a + 1; b < 40; ++b)
            text += "\n2\n" + std::to_string(a) + " " + std::to_string(b) + "\n2 2\n4\n0 1\n1 2\n2 2\n3 1\n";
    const std::string fg = path("complete40.fg");
    writeAll(fg, text);
    for (const char* method : {"exact", "exact-map"}) {
        const CliResult r = cli({"infer", q(fg), "--method", method});
        EXPECT_EQ(r.rc, 2);
        EXPECT_TRUE(r.out.empty());
        EXPECT_NE(r.err.find("exact inference refused"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find(fg), std::string::npos) << r.err;
    }
    // --max-entries lowers (or raises) the limit.
    const std::string alarm = dataDir() + "/libdai/alarm.fg";
    const CliResult low = cli({"infer", q(alarm), "--method", "exact", "--max-entries", "10"});
    EXPECT_EQ(low.rc, 2);
    EXPECT_NE(low.err.find("limit 10;"), std::string::npos) << low.err;
    EXPECT_EQ(cli({"infer", q(alarm), "--method", "exact", "--max-entries=100000000"}).rc, 0);
    // 0 is the default limit (half the machine's memory), as maxentries=0.
    EXPECT_EQ(cli({"infer", q(alarm), "--method", "exact", "--max-entries", "0"}).rc, 0);
    EXPECT_EQ(cli({"infer", q(alarm), "--method", "exact", "--max-entries", "-1"}).rc, 2);
    // The full form carries the same settings; a shorthand flag wins over its key.
    const CliResult full = cli({"infer", q(alarm), "--method", "exact[maxentries=10]"});
    EXPECT_EQ(full.rc, 2);
    EXPECT_NE(full.err.find("limit 10;"), std::string::npos) << full.err;
    EXPECT_EQ(cli({"infer", q(alarm), "--method", "exact[maxentries=10]", "--max-entries", "0"}).rc, 0);
    // BP still runs on it.
    EXPECT_EQ(cli({"infer", q(fg), "--max-iter", "5"}).rc, 0);
}
