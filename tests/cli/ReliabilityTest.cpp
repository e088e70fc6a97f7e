// fgcontrol-cli on hostile ground: a full disk, a missing .data, bad option
// lists. Every failure is exit 2 with one line on stderr that names the
// file, nothing on stdout, and the previous files untouched.
#include "CliTestUtil.h"

#include "support/SmallTmpfs.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <algorithm>

using namespace CliTest;

namespace {

std::string example(const std::string& name) { return std::string(FGC_SOURCE_DIR) + "/examples/" + name; }

int lineCount(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

// The files of a directory but the filler, to see that no temporary file
// was left behind.
QStringList filesIn(const SmallTmpfs& disk) {
    QStringList names = QDir(disk.filePath(QString())).entryList(QDir::Files | QDir::Hidden, QDir::Name);
    names.removeAll(QStringLiteral("filler"));
    return names;
}

void expectRefusedForDiskFull(const CliResult& r, const std::string& file) {
    EXPECT_EQ(r.rc, 2);
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_NE(r.err.find("disk full"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
    EXPECT_EQ(lineCount(r.err), 1) << r.err;
}

#define REQUIRE_TMPFS(disk) \
    if (!(disk).mounted()) GTEST_SKIP() << (disk).whyNot()

}  // namespace

TEST(CliDiskFull, ResaveAndConvertKeepThePreviousFiles) {
    SmallTmpfs disk(1 << 20);
    REQUIRE_TMPFS(disk);
    const std::string xml = disk.path("out.xml"), data = disk.path("out.data"), fg = disk.path("out.fg");
    ASSERT_EQ(cli({"resave", q(example("default.xml")), q(xml)}).rc, 0);
    ASSERT_EQ(cli({"convert", q(dataDir() + "/libdai/testfast.fg"), q(fg)}).rc, 0);
    const std::string xmlBefore = readAll(xml), dataBefore = readAll(data), fgBefore = readAll(fg);
    const QStringList before = filesIn(disk);
    disk.fill();

    expectRefusedForDiskFull(cli({"resave", q(example("pendulum-a.xml")), q(xml)}), "out.data");
    expectRefusedForDiskFull(cli({"convert", q(dataDir() + "/libdai/alarm.fg"), q(xml)}), "out.data");
    expectRefusedForDiskFull(cli({"convert", q(dataDir() + "/libdai/alarm.fg"), q(fg)}), fg);
    expectRefusedForDiskFull(cli({"convert", q(example("default.xml")), q(fg)}), fg);
    EXPECT_EQ(readAll(xml), xmlBefore);
    EXPECT_EQ(readAll(data), dataBefore);
    EXPECT_EQ(readAll(fg), fgBefore);
    EXPECT_EQ(filesIn(disk), before);
    // What is on disk still opens.
    EXPECT_EQ(cli({"info", q(xml)}).rc, 0);
}

TEST(CliDiskFull, RunWritesNoResultItCannotStore) {
    SmallTmpfs disk(1 << 20);
    REQUIRE_TMPFS(disk);
    const std::string json = disk.path("out.json"), saved = disk.path("trained.xml");
    const QStringList run = {"run", q(example("pendulum-a.xml")), "--targets", "1", "--quiet"};
    ASSERT_EQ(cli(run + QStringList{"--results", q(json)}).rc, 0);
    const std::string jsonBefore = readAll(json);
    ASSERT_FALSE(jsonBefore.empty());
    disk.fill();
    expectRefusedForDiskFull(cli(run + QStringList{"--results", q(json)}), json);
    EXPECT_EQ(readAll(json), jsonBefore);
    expectRefusedForDiskFull(cli(run + QStringList{"--series", q(disk.path("series"))}), "pendulum-a-series.csv");
    expectRefusedForDiskFull(cli(run + QStringList{"--save", q(saved)}), "trained.data");
    EXPECT_FALSE(QFileInfo::exists(q(saved)));
}

TEST(CliOptions, EveryCommandReadsOptionsTheSameWay) {
    QTemporaryDir dir;
    const QString setup = q(example("pendulum-a.xml"));
    // A missing value is an error, never a silent no-op.
    for (const char* option : {"--results", "--save", "--series", "--experiment", "--targets"}) {
        SCOPED_TRACE(option);
        const CliResult r = cli({"run", setup, option});
        EXPECT_EQ(r.rc, 2);
        EXPECT_NE(r.err.find(std::string("option ") + option + " needs a value"), std::string::npos) << r.err;
        EXPECT_EQ(lineCount(r.err), 1) << r.err;
    }
    // --name=value works for run as for infer and convert.
    const std::string json = dir.filePath(QStringLiteral("r.json")).toStdString();
    const CliResult inlineValues = cli({"run", setup, "--targets=1", "--quiet", "--results=" + q(json)});
    EXPECT_EQ(inlineValues.rc, 0) << inlineValues.err;
    EXPECT_TRUE(QFileInfo::exists(q(json)));
    EXPECT_EQ(cli({"infer", q(dataDir() + "/libdai/alarm.fg"), "--max-iter=3"}).rc, 0);
    // An unknown option is one line, not a usage dump, in every command.
    for (const QStringList& args : std::vector<QStringList>{{"run", setup, "--frob"},
                                                            {"info", setup, "--frob"},
                                                            {"resave", setup, "x.xml", "--frob"},
                                                            {"infer", setup, "--frob"},
                                                            {"convert", setup, "x.fg", "--frob"},
                                                            {"list-types", "--frob"},
                                                            {"no-such-command"}}) {
        SCOPED_TRACE(args.join(' ').toStdString());
        const CliResult r = cli(args);
        EXPECT_EQ(r.rc, 2);
        EXPECT_EQ(lineCount(r.err), 1) << r.err;
        EXPECT_TRUE(r.out.empty());
    }
    // A flag takes no value.
    EXPECT_EQ(cli({"info", setup, "--params=yes"}).rc, 2);
}

TEST(CliMissingData, ASetupWithoutItsDataIsAnErrorUnlessAskedFor) {
    QTemporaryDir dir;
    const QString xml = dir.filePath(QStringLiteral("s.xml"));
    ASSERT_EQ(cli({"resave", q(example("default.xml")), xml}).rc, 0);
    ASSERT_TRUE(QFile::remove(dir.filePath(QStringLiteral("s.data"))));
    for (const QStringList& args : std::vector<QStringList>{{"info", xml},
                                                            {"infer", xml},
                                                            {"resave", xml, dir.filePath(QStringLiteral("t.xml"))},
                                                            {"convert", xml, dir.filePath(QStringLiteral("t.fg"))}}) {
        SCOPED_TRACE(args.join(' ').toStdString());
        const CliResult r = cli(args);
        EXPECT_EQ(r.rc, 2);
        EXPECT_NE(r.err.find("s.data: file not found"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("--no-data"), std::string::npos) << r.err;
        EXPECT_EQ(lineCount(r.err), 1) << r.err;
    }
    EXPECT_EQ(cli({"info", xml, "--no-data"}).rc, 0);
    EXPECT_EQ(cli({"infer", xml, "--no-data"}).rc, 0);
    EXPECT_EQ(cli({"info", xml, "--no-data", "--data", "x.data"}).rc, 2);
}

TEST(CliErrors, EngineErrorsNameTheModelFile) {
    QTemporaryDir dir;
    const std::string fg = dir.filePath(QStringLiteral("zero.fg")).toStdString();
    writeAll(fg, "1\n\n1\n0\n2\n2\n0 0\n1 0\n");
    const CliResult r = cli({"infer", q(fg)});
    EXPECT_EQ(r.rc, 2);
    EXPECT_NE(r.err.find(fg + ":"), std::string::npos) << r.err;
    EXPECT_EQ(lineCount(r.err), 1) << r.err;
}

TEST(CliErrors, ControlCharactersInTheInputStayOnOneLine) {
    QTemporaryDir dir;
    const std::string xml = dir.filePath(QStringLiteral("nl.xml")).toStdString();
    writeAll(xml, "<fgcontrol-setup formatVersion=\"1\">\n<object type=\"A&#10;B&#13;C\" id=\"3\"/>\n</fgcontrol-setup>\n");
    const CliResult r = cli({"info", q(xml)});
    EXPECT_EQ(r.rc, 2);
    EXPECT_EQ(lineCount(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("A\\nB\\rC"), std::string::npos) << r.err;
}
