// GraphWorld and MazeWorld as objects of a setup: parameters, validation,
// saving and loading (XML + .data), the noise of execute().
#include "datasources/worlds/GraphWorld.h"
#include "datasources/worlds/MazeWorld.h"
#include "framework/FWBinaryArchive.h"
#include "framework/FWError.h"
#include "framework/FWRoot.h"
#include "framework/FWSerializableFactory.h"
#include "framework/FWSetupFile.h"

#include "support/SetupTestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>

namespace {

// `m` names the object and the parameter and is one line.
void expectLocated(const std::string& m, const FWSerializable& object, const std::string& parameter) {
    const std::string at = "object " + std::to_string(object.id()) + " (" + object.getType().toStdString() + ")";
    EXPECT_NE(m.find(at), std::string::npos) << m;
    EXPECT_NE(m.find("parameter '" + parameter + "'"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
}

// Loads a .data payload for `world` as a setup's .data block would.
void loadTable(NavigationWorld& world, const std::vector<double>& next) {
    FWBinarySavingArchive saving;
    saving.openSection(QStringLiteral("NavigationWorld"));
    std::vector<double> copy = next;
    saving.synchronizeArray(QStringLiteral("next"), copy, copy.size());
    saving.closeSection();
    FWBinaryLoadingArchive loading(saving.payload(), "world.data", 0, world.id(), world.getType());
    world.serializeData(loading);
}

std::vector<double> tableOf(const NavigationWorld& world) {
    return std::vector<double>(world.graph().next.begin(), world.graph().next.end());
}

TEST(NavigationWorlds, AreRegisteredWithTheFactory) {
    FWSerializableFactory& factory = FWSerializableFactory::instance();
    EXPECT_TRUE(factory.isAbstract(QStringLiteral("NavigationWorld")));
    EXPECT_TRUE(factory.isA(QStringLiteral("NavigationWorld"), QStringLiteral("ExtendedConnectorClass")));
    for (const char* type : {"GraphWorld", "MazeWorld"}) {
        EXPECT_FALSE(factory.isAbstract(QLatin1String(type))) << type;
        EXPECT_TRUE(factory.isA(QLatin1String(type), QStringLiteral("NavigationWorld"))) << type;
        std::unique_ptr<FWSerializable> made(factory.create(QLatin1String(type)));
        ASSERT_NE(made, nullptr);
        EXPECT_EQ(made->getType(), QLatin1String(type));
    }
}

TEST(GraphWorld, DefaultsAreTheDissertationsGraphs) {
    GraphWorld world;
    EXPECT_EQ(world.positionCount(), 36);
    EXPECT_EQ(world.actionCount(), 4);
    EXPECT_EQ(world.graph().selfEdgeCount(), 58);
    EXPECT_EQ(world.graph().diameter(), 16);
    EXPECT_EQ(world.trainingNoise(), 0);
    EXPECT_EQ(world.evaluationNoise(), 0);
    EXPECT_GT(world.generationStats().proposedMoves, 0u);
    EXPECT_EQ(world.graph().next, randomNavigationGraph(RandomGraphSpec(), 1).next);
    const std::vector<int> before = world.graph().next;
    world.setSeed(2);
    EXPECT_NE(world.graph().next, before);
    world.setDiameter(10);
    EXPECT_EQ(world.graph().diameter(), 10);
}

TEST(GraphWorld, ChangesThatCannotBeMetAreRefusedAndTheWorldStays) {
    GraphWorld world;
    const std::vector<int> table = world.graph().next;
    const std::pair<const char*, std::function<void()>> cases[] = {
        {"positions", [&] { world.setPositions(0); }},
        {"positions", [&] { world.setPositions(GraphWorld::maximumPositions + 1); }},
        {"diameter", [&] { world.setPositions(10); }},  // diameter 16 on 10 positions
        {"diameter", [&] { world.setDiameter(36); }},
        {"actionsPerPosition", [&] { world.setActionsPerPosition(0); }},
        {"selfEdgeFraction", [&] { world.setSelfEdgeFraction(1); }},
        {"selfEdgeFraction", [&] { world.setSelfEdgeFraction(0.95); }},
        {"trainingNoise", [&] { world.setTrainingNoise(1.5); }},
        {"trainingNoise", [&] { world.setTrainingNoise(std::nan("")); }},
        {"evaluationNoise", [&] { world.setEvaluationNoise(-0.1); }},
    };
    for (const auto& [parameter, change] : cases) {
        expectLocated(messageOf(change), world, parameter);
        EXPECT_EQ(world.graph().next, table) << parameter;
    }
    EXPECT_EQ(world.positions(), 36);
    EXPECT_EQ(world.diameter(), 16);
    EXPECT_EQ(world.seed(), 1);
    // Several at once can go where one at a time cannot.
    RandomGraphSpec small;
    small.positions = 12;
    small.diameter = 6;
    world.setGeneration(small, 5);
    EXPECT_EQ(world.positionCount(), 12);
    EXPECT_EQ(world.graph().diameter(), 6);
}

TEST(GraphWorld, SavesAndLoadsItsTableAndParameters) {
    FWRoot root;
    auto* world = new GraphWorld(QStringLiteral("graph"), &root);
    RandomGraphSpec spec;
    spec.positions = 30;
    spec.actions = 5;
    spec.selfEdgeFraction = 0.3;
    spec.diameter = 12;
    world->setGeneration(spec, 7);
    world->setTrainingNoise(0.2);
    world->setEvaluationNoise(0.05);

    const QByteArray xml = FWSetupFile::toXml(root), data = FWSetupFile::toData(root);
    auto loaded = FWSetupFile::fromXml(xml, QStringLiteral("worlds.xml"));
    FWSetupFile::dataFromBytes(*loaded, data, QStringLiteral("worlds.data"));
    EXPECT_EQ(FWSetupFile::toXml(*loaded), xml);
    EXPECT_EQ(FWSetupFile::toData(*loaded), data);
    auto* copy = dynamic_cast<GraphWorld*>(loaded->findByName(QStringLiteral("graph")));
    ASSERT_NE(copy, nullptr);
    EXPECT_EQ(copy->graph().next, world->graph().next);
    EXPECT_EQ(copy->positions(), 30);
    EXPECT_EQ(copy->actionsPerPosition(), 5);
    EXPECT_EQ(copy->selfEdgeFraction(), 0.3);
    EXPECT_EQ(copy->diameter(), 12);
    EXPECT_EQ(copy->seed(), 7);
    EXPECT_EQ(copy->trainingNoise(), 0.2);
    EXPECT_EQ(copy->evaluationNoise(), 0.05);

    // The XML alone: the same table again, from the parameters.
    auto xmlOnly = FWSetupFile::fromXml(xml, QStringLiteral("worlds.xml"));
    EXPECT_EQ(dynamic_cast<GraphWorld*>(xmlOnly->findByName(QStringLiteral("graph")))->graph().next,
              world->graph().next);

    // The .data table wins over the parameters: a seed edited in the XML
    // does not replace the saved graph.
    QString edited = QString::fromUtf8(xml);
    ASSERT_TRUE(edited.contains(QStringLiteral("<int64 name=\"seed\">7</int64>")));
    edited.replace(QStringLiteral("<int64 name=\"seed\">7</int64>"), QStringLiteral("<int64 name=\"seed\">8</int64>"));
    auto reseeded = FWSetupFile::fromXml(edited.toUtf8(), QStringLiteral("worlds.xml"));
    FWSetupFile::dataFromBytes(*reseeded, data, QStringLiteral("worlds.data"));
    EXPECT_EQ(dynamic_cast<GraphWorld*>(reseeded->findByName(QStringLiteral("graph")))->graph().next,
              world->graph().next);
}

TEST(GraphWorld, BadTablesInTheDataFileAreRefused) {
    GraphWorld world;
    const std::vector<double> good = tableOf(world);
    std::vector<double> outside = good, fraction = good, cutOff = good;
    outside[17] = 36;
    fraction[3] = 1.5;
    // Position 5 keeps the agent whatever it does: it reaches no other one.
    for (int k = 0; k < 4; ++k) cutOff[static_cast<std::size_t>(5 * 4 + k)] = 5;
    for (const auto& [table, says] : {std::pair{outside, "position 4, action 1 leads to 36"},
                                      {fraction, "position 0, action 3 leads to 1.5"},
                                      {cutOff, "cannot reach position 0"}}) {
        const std::string m = messageOf([&, t = table] { loadTable(world, t); });
        expectLocated(m, world, "next");
        EXPECT_NE(m.find(says), std::string::npos) << m;
        EXPECT_EQ(tableOf(world), good);
    }
    const std::string m = messageOf([&] { loadTable(world, std::vector<double>(good.begin(), good.end() - 1)); });
    expectLocated(m, world, "next");
    EXPECT_NE(m.find("143"), std::string::npos) << m;
    EXPECT_EQ(tableOf(world), good);
    // A good table of another graph of the same shape loads.
    GraphWorld other;
    other.setSeed(3);
    loadTable(world, tableOf(other));
    EXPECT_EQ(world.graph().next, other.graph().next);
}

TEST(GraphWorld, ABadValueInTheXmlIsOneLineNamingFileObjectAndParameter) {
    FWRoot root;
    auto* world = new GraphWorld(QStringLiteral("graph"), &root);
    const QString xml = QString::fromUtf8(FWSetupFile::toXml(root));
    auto loadWith = [&](const QString& from, const QString& to) {
        EXPECT_TRUE(xml.contains(from)) << from.toStdString();
        QString broken = xml;
        broken.replace(from, to);
        return messageOf([&] { FWSetupFile::fromXml(broken.toUtf8(), QStringLiteral("bad.xml")); });
    };
    std::string m = loadWith(QStringLiteral("<int name=\"diameter\">16</int>"),
                             QStringLiteral("<int name=\"diameter\">35</int>"));
    EXPECT_EQ(m.rfind("bad.xml:", 0), 0u) << m;
    expectLocated(m, *world, "diameter");
    m = loadWith(QStringLiteral("<double name=\"trainingNoise\">0</double>"),
                 QStringLiteral("<double name=\"trainingNoise\">2</double>"));
    EXPECT_EQ(m.rfind("bad.xml:", 0), 0u) << m;
    expectLocated(m, *world, "trainingNoise");
}

TEST(MazeWorld, DefaultsGenerateAndTheTextFollows) {
    MazeWorld world;
    EXPECT_EQ(world.width(), 6);
    EXPECT_EQ(world.height(), 6);
    EXPECT_EQ(world.positionCount(), 36);
    EXPECT_EQ(world.maze().passageCount(), 35);
    EXPECT_EQ(world.maze(), generateMaze(6, 6, 0, 1));
    EXPECT_EQ(world.mazeText().toStdString(), formatMaze(world.maze()));
    world.setLoopFraction(0.5);
    EXPECT_EQ(world.maze(), generateMaze(6, 6, 0.5, 1));
    world.setWidth(9);
    world.setSeed(4);
    EXPECT_EQ(world.maze(), generateMaze(9, 6, 0.5, 4));
    EXPECT_EQ(world.positionCount(), 54);
    world.setMazeText(QStringLiteral("#####\n#   #\n#####\n"));
    EXPECT_EQ(world.width(), 2);
    EXPECT_EQ(world.height(), 1);
    EXPECT_EQ(world.graph().next, (std::vector<int>{0, 0, 0, 1, 1, 1, 0, 1}));
}

TEST(MazeWorld, BadTextsAndCutsAreRefusedAndTheMazeStays) {
    MazeWorld world;
    const Maze before = world.maze();
    std::string m = messageOf([&] { world.setMazeText(QStringLiteral("#####\n# x #\n#####\n")); });
    expectLocated(m, world, "mazeText");
    EXPECT_NE(m.find("line 2, column 3: unknown character 'x'"), std::string::npos) << m;
    // Cell (2, 0) walled in.
    m = messageOf([&] { world.setMazeText(QStringLiteral("#######\n#   # #\n### ###\n#     #\n#######\n")); });
    expectLocated(m, world, "mazeText");
    EXPECT_NE(m.find("not connected: cell (2, 0) cannot be reached"), std::string::npos) << m;
    m = messageOf([&] { world.setWidth(0); });
    expectLocated(m, world, "width");
    m = messageOf([&] { world.setHeight(maximumMazeSide + 1); });
    expectLocated(m, world, "height");
    m = messageOf([&] { world.setLoopFraction(1.5); });
    expectLocated(m, world, "loopFraction");
    EXPECT_EQ(world.maze(), before);
    EXPECT_EQ(world.graph().next, mazeNavigationGraph(before).next);
}

TEST(MazeWorld, WallsToggleUnlessTheMazeWouldFallApart) {
    MazeWorld world;
    world.setMazeText(QStringLiteral(
        "#######\n"
        "#     #\n"
        "# ### #\n"
        "#     #\n"
        "#######\n"));  // a ring of 3 x 2 cells
    EXPECT_FALSE(world.hasWallBetween(0, 1));
    EXPECT_TRUE(world.hasWallBetween(1, 4));
    world.toggleWall(0, 1);  // the ring opens: still connected
    EXPECT_TRUE(world.hasWallBetween(1, 0));
    EXPECT_EQ(world.graph().nextOf(0, Maze::Right), 0);
    const std::string m = messageOf([&] { world.toggleWall(1, 2); });  // would cut cell (1, 0) off
    expectLocated(m, world, "mazeText");
    EXPECT_NE(m.find("closing the wall between cell (1, 0) and cell (2, 0) would cut the maze in two"),
              std::string::npos)
        << m;
    EXPECT_FALSE(world.hasWallBetween(1, 2));
    world.toggleWall(1, 4);  // opening is always fine
    EXPECT_EQ(world.graph().nextOf(1, Maze::Down), 4);
    EXPECT_NE(messageOf([&] { world.toggleWall(0, 5); }).find("are not neighbours"), std::string::npos);
    EXPECT_NE(messageOf([&] { world.hasWallBetween(0, 6); }).find("outside [0, 6)"), std::string::npos);
}

TEST(MazeWorld, SavesAndLoadsTheMazeAndItsTable) {
    FWRoot root;
    auto* world = new MazeWorld(QStringLiteral("maze"), &root);
    world->setGeneration(8, 5, 0.2, 3);
    // An edit by hand, which no seed reproduces.
    if (world->hasWallBetween(9, 10)) world->toggleWall(9, 10);
    world->setTrainingNoise(0.2);

    const QByteArray xml = FWSetupFile::toXml(root), data = FWSetupFile::toData(root);
    auto loaded = roundTrip(root);
    EXPECT_EQ(FWSetupFile::toXml(*loaded), xml);
    EXPECT_EQ(FWSetupFile::toData(*loaded), data);
    auto* copy = dynamic_cast<MazeWorld*>(loaded->findByName(QStringLiteral("maze")));
    ASSERT_NE(copy, nullptr);
    EXPECT_EQ(copy->maze(), world->maze());
    EXPECT_FALSE(copy->hasWallBetween(9, 10));
    EXPECT_EQ(copy->graph().next, world->graph().next);
    EXPECT_EQ(copy->loopFraction(), 0.2);
    EXPECT_EQ(copy->seed(), 3);
    EXPECT_EQ(copy->trainingNoise(), 0.2);

    // The maze text in the XML can be edited by hand; an error in it names
    // the maze's line and column.
    QString edited = QString::fromUtf8(xml);
    const QString text = world->mazeText();
    ASSERT_TRUE(edited.contains(text));
    QString broken = text;
    broken[world->maze().width * 2 + 2 + 3] = QLatin1Char('x');  // line 2, column 4
    edited.replace(text, broken);
    const std::string m = messageOf([&] { FWSetupFile::fromXml(edited.toUtf8(), QStringLiteral("bad.xml")); });
    EXPECT_EQ(m.rfind("bad.xml:", 0), 0u) << m;
    expectLocated(m, *world, "mazeText");
    EXPECT_NE(m.find("line 2, column 4: unknown character 'x'"), std::string::npos) << m;

    // A table that is not the maze's is refused: up from (0, 0) leads to
    // (1, 0) instead of staying.
    const std::vector<double> good = tableOf(*copy);
    std::vector<double> other = good;
    other[0] = 1;
    const std::string refused = messageOf([&] { loadTable(*copy, other); });
    expectLocated(refused, *copy, "next");
    EXPECT_EQ(tableOf(*copy), good);
}

TEST(NavigationWorld, ExecuteReplacesTheActionWithTheTrainingNoise) {
    // The middle cell of an open 3 x 3 maze: each action leads elsewhere,
    // so the position reached tells the action executed.
    MazeWorld world;
    world.setGeneration(3, 3, 1, 1);
    const int middle = 4;
    std::map<int, int> actionOf;
    for (int a = 0; a < 4; ++a) actionOf[world.graph().nextOf(middle, a)] = a;
    ASSERT_EQ(actionOf.size(), 4u);

    world.setTrainingNoise(0.2);
    RandomEngine random(2024);
    const int draws = 20000;
    int differs = 0;
    int replacedBy[4] = {};
    for (int i = 0; i < draws; ++i) {
        const int chosen = i % 4;
        const int executed = actionOf.at(world.execute(middle, chosen, random));
        if (executed != chosen) {
            ++differs;
            ++replacedBy[(executed - chosen + 4) % 4];
        }
    }
    // p (K - 1) / K = 0.15; the binomial's standard deviation is 50.5:
    // five of them either way.
    const double expected = draws * 0.2 * 3 / 4, sd = std::sqrt(draws * 0.15 * 0.85);
    EXPECT_NEAR(differs, expected, 5 * sd);
    // The replacing action is uniform over the other three.
    for (int shift = 1; shift < 4; ++shift) EXPECT_NEAR(replacedBy[shift], expected / 3, 5 * std::sqrt(expected / 3));

    world.setTrainingNoise(0);
    for (int a = 0; a < 4; ++a) EXPECT_EQ(world.execute(middle, a, random), world.graph().nextOf(middle, a));
    // The evaluation noise is given explicitly.
    int differsAtOne = 0;
    for (int i = 0; i < 4000; ++i) differsAtOne += actionOf.at(world.execute(middle, 0, 1.0, random)) != 0;
    EXPECT_NEAR(differsAtOne, 3000, 5 * std::sqrt(4000 * 0.75 * 0.25));

    expectLocated(messageOf([&] { world.setTrainingNoise(1.01); }), world, "trainingNoise");
    EXPECT_NE(messageOf([&] { world.execute(9, 0, random); }).find("position 9 is outside [0, 9)"),
              std::string::npos);
    EXPECT_NE(messageOf([&] { world.execute(0, 4, random); }).find("action 4 is outside [0, 4)"),
              std::string::npos);
}

}  // namespace
