#include "FactorGraphTestUtil.h"

#include "factorgraph/engine/InferenceRegistry.h"
#include "examplemodule/Foo.h"
#include "framework/FWError.h"
#include "framework/FWSerializableFactory.h"
#include "framework/FWSetupFile.h"

#include "support/SetupTestSupport.h"

#include <gtest/gtest.h>

namespace {

TEST(FactorGraphSerialization, GraphRoundTripKeepsStructureTablesAndEvidence) {
    FWRoot root;
    auto* g = new FactorGraph(QStringLiteral("graph"), &root);
    buildRandomGraph(*g, 6, 7, 11);
    g->variables()[0]->clamp(1);
    g->variables()[1]->setSoftEvidence(std::vector<double>(static_cast<std::size_t>(g->variables()[1]->states()), 0.5));
    g->variables()[2]->setObserved(true);
    g->variables()[3]->setPosition(QPointF(12.5, -3));
    g->factors()[0]->setCpdMode(true);
    g->setInference("maxprod");
    auto loaded = roundTrip(root);
    EXPECT_EQ(FWSetupFile::toXml(*loaded), FWSetupFile::toXml(root));
    EXPECT_EQ(FWSetupFile::toData(*loaded), FWSetupFile::toData(root));
    auto* lg = dynamic_cast<FactorGraph*>(loaded->findByName(QStringLiteral("graph")));
    ASSERT_NE(lg, nullptr);
    ASSERT_EQ(lg->factors().size(), g->factors().size());
    for (std::size_t i = 0; i < g->factors().size(); ++i) {
        EXPECT_EQ(lg->factors()[i]->table(), g->factors()[i]->table());
        ASSERT_EQ(lg->factors()[i]->dimensionality(), g->factors()[i]->dimensionality());
        for (int k = 0; k < g->factors()[i]->dimensionality(); ++k)
            EXPECT_EQ(lg->factors()[i]->variables()[static_cast<std::size_t>(k)]->name(),
                      g->factors()[i]->variables()[static_cast<std::size_t>(k)]->name());
    }
    EXPECT_EQ(lg->variables()[0]->clampedState(), 1);
    EXPECT_TRUE(lg->variables()[2]->observed());
    EXPECT_EQ(lg->variables()[3]->position(), QPointF(12.5, -3));
    EXPECT_TRUE(lg->factors()[0]->cpdMode());
    EXPECT_EQ(lg->inference().toString(), g->inference().toString());
    EXPECT_EQ(lg->inference().method(), "maxprod");
}

TEST(FactorGraphSerialization, XmlWithoutDataGivesUniformTablesOfTheRightShape) {
    FWRoot root;
    auto* g = new FactorGraph(QStringLiteral("graph"), &root);
    buildRandomGraph(*g, 3, 2, 5);
    auto loaded = FWSetupFile::fromXml(FWSetupFile::toXml(root), QStringLiteral("mem.xml"));
    auto* lg = dynamic_cast<FactorGraph*>(loaded->findByName(QStringLiteral("graph")));
    for (std::size_t i = 0; i < g->factors().size(); ++i) {
        EXPECT_EQ(lg->factors()[i]->tableSize(), g->factors()[i]->tableSize());
        for (double x : lg->factors()[i]->table()) EXPECT_EQ(x, 1.0);
    }
}

TEST(FactorGraphSerialization, DataOfTheWrongShapeIsRefusedAndNothingChanges) {
    FWRoot root;
    auto* g = new FactorGraph(QStringLiteral("graph"), &root);
    VariableNode* a = g->addVariable("a", 2);
    FactorNode* f = g->addFactor("f", {a});
    f->setTable({1, 2});
    FactorNode* f2 = g->addFactor("f2", {a});
    f2->setTable({5, 6});
    const QByteArray data = FWSetupFile::toData(root);
    a->setStates(3);
    f->setTable({7, 8, 9});
    const std::string m = messageOf([&] { FWSetupFile::dataFromBytes(root, data, QStringLiteral("x.data")); });
    EXPECT_NE(m.find("shape needs 3"), std::string::npos) << m;
    EXPECT_EQ(f->table(), std::vector<double>({7, 8, 9}));
}

TEST(FactorGraphSerialization, NegativeEntriesInDataAreRefused) {
    FWRoot root;
    auto* g = new FactorGraph(QStringLiteral("graph"), &root);
    FactorNode* f = g->addFactor("f", {g->addVariable("a", 2)});
    f->setTable({1, 2});
    auto copy = roundTrip(root);
    // Write a negative entry by going around setTable's check, through the archive.
    FactorNode* cf = dynamic_cast<FactorGraph*>(copy->findByName("graph"))->factors()[0];
    const_cast<std::vector<double>&>(cf->table())[0] = -1;
    const std::string m = messageOf([&] { FWSetupFile::dataFromBytes(root, FWSetupFile::toData(*copy), "neg.data"); });
    EXPECT_NE(m.find("finite and >= 0"), std::string::npos) << m;
    EXPECT_EQ(f->table(), std::vector<double>({1, 2}));
}

TEST(FactorGraphSerialization, FactorShapeThatContradictsItsVariablesIsRefused) {
    FWRoot root;
    auto* g = new FactorGraph(QStringLiteral("graph"), &root);
    g->addFactor("f", {g->addVariable("a", 2)});
    QByteArray xml = FWSetupFile::toXml(root);
    xml.replace("<ints name=\"shape\">2</ints>", "<ints name=\"shape\">3</ints>");
    const std::string m = messageOf([&] { FWSetupFile::fromXml(xml, "shape.xml"); });
    EXPECT_NE(m.find("shape.xml"), std::string::npos) << m;
    EXPECT_NE(m.find("does not match"), std::string::npos) << m;
}

TEST(FactorGraphSerialization, ConnectionToAVariableOfAnotherGraphIsRefused) {
    FWRoot root;
    auto* g1 = new FactorGraph(QStringLiteral("g1"), &root);
    auto* g2 = new FactorGraph(QStringLiteral("g2"), &root);
    VariableNode* a = g1->addVariable("a", 2);
    VariableNode* b = g2->addVariable("b", 2);
    g1->addFactor("f", {a});
    QByteArray xml = FWSetupFile::toXml(root);
    xml.replace(QByteArray("id=\"") + QByteArray::number(a->id()) + "\"/>",
                QByteArray("id=\"") + QByteArray::number(b->id()) + "\"/>");
    const std::string m = messageOf([&] { FWSetupFile::fromXml(xml, "cross.xml"); });
    EXPECT_NE(m.find("belongs to another graph"), std::string::npos) << m;
}

TEST(Foo, LinksToAFactorGraphAndRoundTrips) {
    FWRoot root;
    auto* foo = new Foo(QStringLiteral("foo"), &root);
    auto* g = new FactorGraph(QStringLiteral("graph"), &root);
    EXPECT_EQ(foo->content, QStringLiteral("Hello World!"));
    foo->content = QStringLiteral("changed");
    foo->setConnectedSerializable(QStringLiteral("factorGraph"), g);
    auto loaded = roundTrip(root);
    auto* lfoo = dynamic_cast<Foo*>(loaded->findByName(QStringLiteral("foo")));
    ASSERT_NE(lfoo, nullptr);
    EXPECT_EQ(lfoo->content, QStringLiteral("changed"));
    EXPECT_EQ(lfoo->factorGraph, loaded->findByName(QStringLiteral("graph")));
    delete lfoo->factorGraph;
    EXPECT_EQ(lfoo->factorGraph, nullptr);
}

// Every registered class of every library: tests/control/EveryTypeRoundTripTest.cpp.

}  // namespace

// A small XML that asks for far more table memory than one file may: ten
// factors over the same 27 binary variables (2^27 entries each) are refused
// at the second factor, before its table is allocated, naming the object.
TEST(FactorGraphSerialization, ASetupAskingForTooManyEntriesIsRefusedBeforeAllocating) {
    std::string xml = "<fgcontrol-setup formatVersion=\"1\">\n<object type=\"FactorGraph\" name=\"g\" id=\"1\">\n";
    std::string references, shape;
    for (int v = 0; v < 27; ++v) {
        xml += "<object type=\"VariableNode\" name=\"v" + std::to_string(v) + "\" id=\"" + std::to_string(100 + v) +
               "\"><section class=\"VariableNode\"><int name=\"states\">2</int></section></object>\n";
        references += "<reference name=\"variable" + std::to_string(v) + "\" id=\"" + std::to_string(100 + v) + "\"/>";
        shape += v ? " 2" : "2";
    }
    for (int f = 0; f < 10; ++f)
        xml += "<object type=\"FactorNode\" name=\"f" + std::to_string(f) + "\" id=\"" + std::to_string(200 + f) +
               "\"><section class=\"FactorNode\"><int name=\"connections\">27</int>" + references +
               "<ints name=\"shape\">" + shape + "</ints></section></object>\n";
    xml += "</object>\n</fgcontrol-setup>\n";
    ASSERT_LT(xml.size(), 40000u);
    const std::string m = messageOf([&] { FWSetupFile::fromXml(QByteArray::fromStdString(xml), "huge.xml"); });
    EXPECT_NE(m.find("huge.xml:"), std::string::npos) << m;
    EXPECT_NE(m.find("object 201 (FactorNode)"), std::string::npos) << m;
    EXPECT_NE(m.find("table entries in all"), std::string::npos) << m;
}

TEST(FactorGraphSerialization, NodesLiveOnlyInsideAGraph) {
    const std::string m = messageOf([] {
        FWSetupFile::fromXml("<fgcontrol-setup formatVersion=\"1\">\n<object type=\"VariableNode\" name=\"v\" id=\"2\">\n"
                             "<object type=\"FactorGraph\" name=\"g\" id=\"3\"/>\n</object>\n</fgcontrol-setup>\n",
                             "nested.xml");
    });
    EXPECT_NE(m.find("nested.xml:2:"), std::string::npos) << m;
    EXPECT_NE(m.find("a VariableNode cannot be placed inside a FWRoot"), std::string::npos) << m;
    const std::string inner = messageOf([] {
        FWSetupFile::fromXml("<fgcontrol-setup formatVersion=\"1\">\n<object type=\"FactorGraph\" name=\"g\" id=\"2\">\n"
                             "<object type=\"VariableNode\" name=\"v\" id=\"3\">\n<object type=\"FactorGraph\" "
                             "name=\"h\" id=\"4\"/>\n</object>\n</object>\n</fgcontrol-setup>\n",
                             "nested.xml");
    });
    EXPECT_NE(inner.find("a FactorGraph cannot be placed inside a VariableNode"), std::string::npos) << inner;
}

// The junction-tree limit is a parameter of the graph (the editor's
// properties window): a small one refuses exact inference, 0 is the
// machine's default.
TEST(FactorGraphSerialization, TheExactInferenceLimitIsAGraphParameter) {
    auto root = FWSetupFile::load(QStringLiteral(FGC_SOURCE_DIR "/examples/default.xml"),
                                  QStringLiteral(FGC_SOURCE_DIR "/examples/default.data"));
    QByteArray xml = FWSetupFile::toXml(*root);
    const QByteArray bp = "<string name=\"inference\">" +
                          QByteArray::fromStdString(InferenceRegistry::canonical("bp").toString()) + "</string>";
    ASSERT_TRUE(xml.contains(bp)) << xml.toStdString();
    xml.replace(bp, "<string name=\"inference\">exact[maxentries=5]</string>");
    auto limited = FWSetupFile::fromXml(xml, QStringLiteral("limited.xml"));
    auto* graph = dynamic_cast<FactorGraph*>(limited->findByName(QStringLiteral("sprinkler")));
    ASSERT_TRUE(graph);
    EXPECT_EQ(InferenceRegistry::maxExactEntries(graph->inference()), 5);
    const std::string m = messageOf([&] { graph->runInference(); });
    EXPECT_NE(m.find("limit 5;"), std::string::npos) << m;
    xml.replace("exact[maxentries=5]", "exact[maxentries=0]");
    auto unlimited = FWSetupFile::fromXml(xml, QStringLiteral("default-limit.xml"));
    EXPECT_NO_THROW(dynamic_cast<FactorGraph*>(unlimited->findByName(QStringLiteral("sprinkler")))->runInference());
}

namespace {

// A setup written before the settings became one value: its separate
// parameters are read into `inference`.
TEST(FactorGraphSerialization, SeparateSettingsOfOlderFilesAreRead) {
    auto root = FWSetupFile::load(QStringLiteral(FGC_SOURCE_DIR "/examples/default.xml"),
                                  QStringLiteral(FGC_SOURCE_DIR "/examples/default.data"));
    const QByteArray xml = FWSetupFile::toXml(*root);
    const QByteArray current = "<string name=\"inference\">" +
                               QByteArray::fromStdString(InferenceRegistry::canonical("bp").toString()) + "</string>";
    ASSERT_TRUE(xml.contains(current));
    auto graphIn = [&](const QByteArray& section) {
        QByteArray old = xml;
        old.replace(current, section);
        static std::vector<std::unique_ptr<FWRoot>> keep;
        keep.push_back(FWSetupFile::fromXml(old, QStringLiteral("old.xml")));
        return dynamic_cast<FactorGraph*>(keep.back()->findByName(QStringLiteral("sprinkler")));
    };
    FactorGraph* g = graphIn("<enum name=\"method\">maxprod</enum><enum name=\"schedule\">parallel</enum>"
                             "<double name=\"damping\">0.25</double><double name=\"tolerance\">1e-06</double>"
                             "<int name=\"maxIterations\">50</int><int name=\"threads\">2</int>"
                             "<int64 name=\"maxExactEntries\">0</int64>");
    ASSERT_TRUE(g);
    EXPECT_EQ(g->inference().toString(),
              "maxprod[schedule=parallel,tol=1e-06,maxiter=50,damping=0.25,threads=2,loopy=0]");
    g = graphIn("<enum name=\"method\">exact</enum><int64 name=\"maxExactEntries\">5</int64>");
    ASSERT_TRUE(g);
    EXPECT_EQ(g->inference().toString(), "exact[maxentries=5]");
    // The next save writes the one value.
    EXPECT_TRUE(FWSetupFile::toXml(*dynamic_cast<FWRoot*>(g->root())).contains("<string name=\"inference\">exact[maxentries=5]</string>"));
}

TEST(FactorGraphSerialization, BadInferenceSettingsNameFileGraphAndParameter) {
    auto root = FWSetupFile::load(QStringLiteral(FGC_SOURCE_DIR "/examples/default.xml"),
                                  QStringLiteral(FGC_SOURCE_DIR "/examples/default.data"));
    QByteArray xml = FWSetupFile::toXml(*root);
    xml.replace(QByteArray::fromStdString(InferenceRegistry::canonical("bp").toString()), "bp[schedule=sideways]");
    const std::string m = messageOf([&] { FWSetupFile::fromXml(xml, QStringLiteral("bad.xml")); });
    EXPECT_NE(m.find("bad.xml:"), std::string::npos) << m;
    EXPECT_NE(m.find("inference"), std::string::npos) << m;
    EXPECT_NE(m.find("schedule='sideways' is not seq, parallel or residual"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
}

}  // namespace
