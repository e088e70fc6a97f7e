// What a save guarantees (docs/file-formats.md, "Saving"): the XML + .data
// pair opens as the complete old or the complete new setup after a kill at
// any instant, a missing .data is an error, and hostile XML is refused
// before it can exhaust the stack.
#include "TestObjects.h"

#include "framework/FWError.h"
#include "framework/FWSetupFile.h"

#include <QFile>
#include <QTemporaryDir>

#include "support/SetupTestSupport.h"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstring>
#include <functional>
#include <iostream>
#include <random>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

namespace {

QByteArray readAll(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return QByteArray();
    return f.readAll();
}

// A setup whose one object carries `generation` both in its XML parameters
// (big) and in every entry of its .data trace, so that a mixed pair (XML of
// one save, .data of another) is seen at once.
std::unique_ptr<FWRoot> generationSetup(int generation, int traceLength) {
    auto root = std::make_unique<FWRoot>();
    root->setSetupUid(QStringLiteral("kill-test"));
    auto* all = new TestAllTypes(QStringLiteral("payload"), root.get());
    all->setId(100);
    all->big = generation;
    all->traceLength = traceLength;
    all->trace.assign(static_cast<std::size_t>(traceLength), static_cast<double>(generation));
    return root;
}

// Opens the pair and returns the generation it holds; fails the test if the
// XML and the .data disagree.
int generationOnDisk(const QString& xml) {
    FWSetupFile::OpenedSetup opened = FWSetupFile::open(xml);
    auto* all = dynamic_cast<TestAllTypes*>(opened.root->findById(100));
    if (!all) {
        ADD_FAILURE() << "the payload object is missing";
        return -1;
    }
    for (double v : all->trace)
        if (v != static_cast<double>(all->big)) {
            ADD_FAILURE() << "XML of generation " << all->big << " with .data of generation " << v;
            return -1;
        }
    return static_cast<int>(all->big);
}

// Runs `work` in a child process and kills it with SIGKILL after `delay`
// (or lets it end, if it ends first).
void runAndKill(const std::function<void()>& work, std::chrono::microseconds delay) {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        work();
        ::_exit(0);
    }
    std::this_thread::sleep_for(delay);
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
}

}  // namespace

TEST(SetupPair, AKillBetweenAnyTwoStepsLeavesALoadableSetup) {
    QTemporaryDir dir;
    const QString xml = dir.filePath(QStringLiteral("s.xml"));
    const QString data = FWSetupFile::dataPathFor(xml);
    for (FWSetupFile::SaveStep stopAt : {FWSetupFile::SaveStep::PendingDataWritten, FWSetupFile::SaveStep::XmlReplaced,
                                         FWSetupFile::SaveStep::DataReplaced}) {
        auto old = generationSetup(1, 64);
        FWSetupFile::save(*old, xml, data);
        auto next = generationSetup(2, 64);
        const pid_t child = ::fork();
        ASSERT_GE(child, 0);
        if (child == 0) {
            FWSetupFile::save(*next, xml, data, [stopAt](FWSetupFile::SaveStep step) {
                if (step == stopAt) ::raise(SIGKILL);
            });
            ::_exit(0);
        }
        int status = 0;
        ::waitpid(child, &status, 0);
        ASSERT_TRUE(WIFSIGNALED(status)) << "the save was not interrupted";
        // Before the XML is in place the old setup stands; after, the new one.
        const int expected = stopAt == FWSetupFile::SaveStep::PendingDataWritten ? 1 : 2;
        EXPECT_EQ(generationOnDisk(xml), expected) << "killed after step " << static_cast<int>(stopAt);
        // The next save tidies up whatever the interrupted one left.
        FWSetupFile::save(*generationSetup(3, 64), xml, data);
        EXPECT_EQ(generationOnDisk(xml), 3);
        EXPECT_FALSE(QFile::exists(FWSetupFile::pendingDataPathFor(data)));
    }
}

// Two interrupted saves in a row: the first is killed after its XML is in
// place (the XML names DATA.new), the second before its XML. The second
// must not lose the pending .data the XML on disk still names.
TEST(SetupPair, ASaveAfterAnInterruptedOneKeepsThePendingData) {
    QTemporaryDir dir;
    const QString xml = dir.filePath(QStringLiteral("s.xml"));
    const QString data = FWSetupFile::dataPathFor(xml);
    FWSetupFile::save(*generationSetup(1, 64), xml, data);
    auto killedAfter = [&](int generation, FWSetupFile::SaveStep stopAt) {
        auto setup = generationSetup(generation, 64);
        const pid_t child = ::fork();
        ASSERT_GE(child, 0);
        if (child == 0) {
            FWSetupFile::save(*setup, xml, data, [stopAt](FWSetupFile::SaveStep step) {
                if (step == stopAt) ::raise(SIGKILL);
            });
            ::_exit(0);
        }
        int status = 0;
        ::waitpid(child, &status, 0);
        ASSERT_TRUE(WIFSIGNALED(status)) << "the save was not interrupted";
    };
    killedAfter(2, FWSetupFile::SaveStep::XmlReplaced);
    EXPECT_EQ(generationOnDisk(xml), 2);
    killedAfter(3, FWSetupFile::SaveStep::PendingDataWritten);
    EXPECT_EQ(generationOnDisk(xml), 2);
    FWSetupFile::save(*generationSetup(4, 64), xml, data);
    EXPECT_EQ(generationOnDisk(xml), 4);
    EXPECT_FALSE(QFile::exists(FWSetupFile::pendingDataPathFor(data)));
}

TEST(SetupPair, KillsAtRandomInstantsNeverMixTwoSaves) {
    QTemporaryDir dir;
    const QString xml = dir.filePath(QStringLiteral("s.xml"));
    const QString data = FWSetupFile::dataPathFor(xml);
    // 2^19 doubles: 4 MB of .data, so that a save takes milliseconds and
    // most kills land inside one.
    const int traceLength = 1 << 19;
    // The kills spread over one save's duration on this machine (building
    // the setup included) and a little beyond.
    const auto start = std::chrono::steady_clock::now();
    FWSetupFile::save(*generationSetup(0, traceLength), xml, data);
    const auto saveMicroseconds =
        std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - start).count();
    std::mt19937 random(20121);
    std::uniform_int_distribution<long> delayMicroseconds(0, saveMicroseconds * 3 / 2 + 1000);
    int previous = 0, changed = 0;
    const int kills = 200;
    for (int k = 1; k <= kills; ++k) {
        runAndKill([&] { FWSetupFile::save(*generationSetup(k, traceLength), xml, data); },
                   std::chrono::microseconds(delayMicroseconds(random)));
        const int onDisk = generationOnDisk(xml);
        ASSERT_TRUE(onDisk == previous || onDisk == k) << "kill " << k << " left generation " << onDisk;
        if (onDisk != previous) ++changed;
        previous = onDisk;
    }
    // How many of the random kills came after the replacement depends on
    // the machine's load (a loaded machine saves more slowly than the
    // calibration run): reported, not asserted. A kill at each step
    // boundary is AKillBetweenAnyTwoStepsLeavesALoadableSetup's job.
    std::cout << "[ SetupPair ] " << changed << " of " << kills << " interrupted saves had already replaced the pair\n";
}

TEST(SetupPair, AMissingDataFileIsAnErrorUnlessTheXmlAloneIsAsked) {
    QTemporaryDir dir;
    const QString xml = dir.filePath(QStringLiteral("s.xml"));
    FWSetupFile::save(*generationSetup(5, 3), xml, FWSetupFile::dataPathFor(xml));
    ASSERT_TRUE(QFile::remove(FWSetupFile::dataPathFor(xml)));
    try {
        FWSetupFile::open(xml);
        FAIL() << "opened without its .data";
    } catch (const FWSetupFile::MissingDataError& e) {
        EXPECT_NE(std::string(e.what()).find("s.data"), std::string::npos) << e.what();
    }
    FWSetupFile::OpenedSetup alone = FWSetupFile::open(xml, FWSetupFile::DataUse::Ignore);
    EXPECT_TRUE(alone.dataRead.isEmpty());
    EXPECT_TRUE(dynamic_cast<TestAllTypes*>(alone.root->findById(100))->trace.empty());
}

TEST(SetupPair, TheDataOfAnotherSaveIsRefusedByName) {
    QTemporaryDir dir;
    const QString xml = dir.filePath(QStringLiteral("s.xml"));
    const QString data = FWSetupFile::dataPathFor(xml);
    FWSetupFile::save(*generationSetup(1, 3), xml, data);
    const QByteArray firstData = readAll(data);
    FWSetupFile::save(*generationSetup(2, 3), xml, data);
    QFile f(data);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(firstData);
    f.close();
    const std::string m = messageOf([&] { FWSetupFile::open(xml); });
    EXPECT_NE(m.find("s.data"), std::string::npos) << m;
    EXPECT_NE(m.find("another save"), std::string::npos) << m;
}

TEST(SetupPair, UnknownBlocksAreReported) {
    QTemporaryDir dir;
    const QString xml = dir.filePath(QStringLiteral("s.xml"));
    auto root = generationSetup(1, 3);
    auto* extra = new TestAllTypes(QStringLiteral("extra"), root.get());
    extra->setId(200);
    extra->traceLength = 1;
    extra->trace = {1};
    FWSetupFile::save(*root, xml, FWSetupFile::dataPathFor(xml));
    // The XML loses the object; its block stays in the .data.
    QByteArray text = readAll(xml);
    const int from = text.indexOf("<object type=\"TestAllTypes\" name=\"extra\"");
    const int to = text.indexOf("</object>", from) + static_cast<int>(strlen("</object>"));
    ASSERT_GT(from, 0);
    text.remove(from, to - from);
    QFile f(xml);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(text);
    f.close();
    const FWSetupFile::OpenedSetup opened = FWSetupFile::open(xml);
    EXPECT_EQ(opened.skippedBlocks, QStringList{QStringLiteral("200 (TestAllTypes)")});
}

TEST(SetupXmlLimits, DeepNestingIsRefusedBeforeTheDomIsBuilt) {
    QByteArray xml = "<fgcontrol-setup formatVersion=\"1\">";
    for (int i = 0; i < 30000; ++i) xml += "<a>";
    for (int i = 0; i < 30000; ++i) xml += "</a>";
    xml += "</fgcontrol-setup>";
    const std::string m = messageOf([&] { FWSetupFile::fromXml(xml, QStringLiteral("deep.xml")); });
    EXPECT_NE(m.find("deep.xml:1:"), std::string::npos) << m;
    EXPECT_NE(m.find("nested deeper than 256"), std::string::npos) << m;
}

TEST(SetupXmlLimits, AnUndefinedEntityIsAnErrorNotAnEmptyString) {
    const QByteArray xml =
        "<fgcontrol-setup formatVersion=\"1\">\n<object type=\"TestAllTypes\" name=\"a&nothing;b\" id=\"5\"/>\n"
        "</fgcontrol-setup>";
    const std::string m = messageOf([&] { FWSetupFile::fromXml(xml, QStringLiteral("entity.xml")); });
    EXPECT_NE(m.find("entity.xml:2:"), std::string::npos) << m;
    EXPECT_NE(m.find("nothing"), std::string::npos) << m;
}

TEST(SetupXmlLimits, ListsSplitOnAnyXmlWhiteSpace) {
    auto root = std::make_unique<FWRoot>();
    auto* all = new TestAllTypes(QStringLiteral("a"), root.get());
    all->reals = {0, 1, 2.5};
    QByteArray xml = FWSetupFile::toXml(*root);
    const int at = xml.indexOf("0 1 2.5");
    ASSERT_GT(at, 0) << xml.constData();
    xml.replace(at, 7, "0\n1\t 2.5");
    auto loaded = FWSetupFile::fromXml(xml, QStringLiteral("ws.xml"));
    EXPECT_EQ(dynamic_cast<TestAllTypes*>(loaded->findByType(QStringLiteral("TestAllTypes"))[0])->reals,
              std::vector<double>({0, 1, 2.5}));
}

TEST(SetupXmlLimits, MessagesAreOneLineWhateverTheInput) {
    const QByteArray xml = "<fgcontrol-setup formatVersion=\"1\">\n<object type=\"No&#10;Such\" id=\"5\"/>\n</fgcontrol-setup>";
    const std::string m = messageOf([&] { FWSetupFile::fromXml(xml, QStringLiteral("nl.xml")); });
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    EXPECT_NE(m.find("No\\nSuch"), std::string::npos) << m;
}
