#include "TestObjects.h"

#include "framework/FWBinaryArchive.h"
#include "framework/FWError.h"
#include "framework/FWSetupFile.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtEndian>

#include "support/SetupTestSupport.h"

#include <gtest/gtest.h>

#include <cstring>

namespace {

// A setup that uses every parameter type with non-default values, a hierarchy
// of shapes held as base pointers, and links in both load orders.
std::unique_ptr<FWRoot> makeSetup() {
    auto root = std::make_unique<FWRoot>();
    auto* linkerFirst = new TestLinker(QStringLiteral("linker before target"), root.get());
    auto* all = new TestAllTypes(QStringLiteral("all <types> & \"quotes\""), root.get());
    all->flag = true;
    all->count = 42;
    all->big = 1234567890123LL;
    all->ratio = 0.1;
    all->text = QStringLiteral("multi\nline ünïcode");
    all->mode = TestAllTypes::Mode::Gamma;
    all->position = QPointF(-1.25, 1e-300);
    all->extent = QSizeF(3, 4.5);
    all->words = QStringList({QStringLiteral("a b"), QStringLiteral(""), QStringLiteral("c")});
    all->integers = {1, -2, 3};
    all->reals = {0.1, 1.0 / 3.0, -2e-10};
    all->qreals = {7.5};
    all->traceLength = 5;
    all->trace = {1, 2, 3.5, -4, 1e100};
    auto* drawing = new TestDrawing(QStringLiteral("drawing"), root.get());
    auto* sq = new TestSquare(QStringLiteral("square"), drawing);
    sq->side = 7;
    sq->scale = 2;
    auto* ci = new TestCircle(QStringLiteral("circle"), drawing);
    ci->radius = 0.5;
    auto* linkerLast = new TestLinker(QStringLiteral("linker after target"), root.get());
    linkerFirst->drawing = drawing;
    linkerFirst->peer = linkerLast;
    linkerLast->drawing = drawing;
    linkerLast->peer = linkerFirst;
    all->other.set(ci);
    root->guiLayout()[QStringLiteral("geometry")] = QStringLiteral("AAEC");
    return root;
}

TEST(FWSetupFile, SaveLoadSaveGivesIdenticalBytes) {
    auto root = makeSetup();
    const QByteArray xml = FWSetupFile::toXml(*root);
    const QByteArray data = FWSetupFile::toData(*root);
    auto loaded = roundTrip(*root);
    EXPECT_EQ(FWSetupFile::toXml(*loaded), xml);
    EXPECT_EQ(FWSetupFile::toData(*loaded), data);
}

TEST(FWSetupFile, RestoresEveryParameterTypeAndTheData) {
    auto root = makeSetup();
    auto loaded = roundTrip(*root);
    auto* all = dynamic_cast<TestAllTypes*>(loaded->findByType(QStringLiteral("TestAllTypes")).at(0));
    ASSERT_NE(all, nullptr);
    EXPECT_EQ(all->name(), QStringLiteral("all <types> & \"quotes\""));
    EXPECT_TRUE(all->flag);
    EXPECT_EQ(all->count, 42);
    EXPECT_EQ(all->big, 1234567890123LL);
    EXPECT_EQ(all->ratio, 0.1);
    EXPECT_EQ(all->text, QStringLiteral("multi\nline ünïcode"));
    EXPECT_EQ(all->mode, TestAllTypes::Mode::Gamma);
    EXPECT_EQ(all->position, QPointF(-1.25, 1e-300));
    EXPECT_EQ(all->extent, QSizeF(3, 4.5));
    EXPECT_EQ(all->words, QStringList({"a b", "", "c"}));
    EXPECT_EQ(all->integers, std::vector<int>({1, -2, 3}));
    EXPECT_EQ(all->reals, std::vector<double>({0.1, 1.0 / 3.0, -2e-10}));
    EXPECT_EQ(all->qreals, QVector<double>({7.5}));
    EXPECT_EQ(all->trace, std::vector<double>({1, 2, 3.5, -4, 1e100}));
    ASSERT_NE(all->other.target(), nullptr);
    EXPECT_EQ(all->other.target()->name(), QStringLiteral("circle"));
    EXPECT_EQ(loaded->guiLayout().value(QStringLiteral("geometry")), QStringLiteral("AAEC"));
    EXPECT_EQ(loaded->setupUid(), root->setupUid());
}

TEST(FWSetupFile, IdsStayTheSameAcrossSaveAndLoad) {
    auto root = makeSetup();
    auto loaded = roundTrip(*root);
    std::vector<qint64> before, after;
    root->forEachDescendant([&](FWSerializable* s) { before.push_back(s->id()); });
    loaded->forEachDescendant([&](FWSerializable* s) { after.push_back(s->id()); });
    EXPECT_EQ(before, after);
    // New objects never reuse a loaded id.
    TestSquare fresh;
    for (qint64 id : after) EXPECT_NE(fresh.id(), id);
}

TEST(FWSetupFile, RestoresSubclassesHeldAsBasePointers) {
    auto root = makeSetup();
    auto loaded = roundTrip(*root);
    auto* drawing = dynamic_cast<TestDrawing*>(loaded->findByName(QStringLiteral("drawing")));
    ASSERT_NE(drawing, nullptr);
    const std::vector<TestShape*> shapes = drawing->shapes();
    ASSERT_EQ(shapes.size(), 2u);
    EXPECT_EQ(shapes[0]->getType(), QStringLiteral("TestSquare"));
    EXPECT_DOUBLE_EQ(shapes[0]->area(), 2 * 7 * 7);
    EXPECT_EQ(shapes[1]->getType(), QStringLiteral("TestCircle"));
    EXPECT_DOUBLE_EQ(shapes[1]->area(), 3.0 * 0.25);
}

TEST(FWSetupFile, RelinksWhateverTheLoadOrder) {
    auto root = makeSetup();
    auto loaded = roundTrip(*root);
    auto* first = dynamic_cast<TestLinker*>(loaded->findByName(QStringLiteral("linker before target")));
    auto* last = dynamic_cast<TestLinker*>(loaded->findByName(QStringLiteral("linker after target")));
    ASSERT_TRUE(first && last);
    EXPECT_EQ(first->drawing, loaded->findByName(QStringLiteral("drawing")));
    EXPECT_EQ(last->drawing, first->drawing);
    EXPECT_EQ(first->peer, last);
    EXPECT_EQ(last->peer, first);
}

TEST(FWSerializableReference, AReferenceToADeletedObjectReadsAsEmpty) {
    FWRoot root;
    auto* target = new TestSquare(QStringLiteral("t"), &root);
    FWSerializableReference ref(target);
    EXPECT_EQ(ref.target(), target);
    delete target;
    EXPECT_EQ(ref.target(), nullptr);
    EXPECT_EQ(ref.idForSaving(), 0);
}

TEST(FWSetupFile, RelinkedLinksAreStillNulledOnDeletion) {
    auto root = makeSetup();
    auto loaded = roundTrip(*root);
    auto* first = dynamic_cast<TestLinker*>(loaded->findByName(QStringLiteral("linker before target")));
    delete loaded->findByName(QStringLiteral("drawing"));
    EXPECT_EQ(first->drawing, nullptr);
    // Saving after the deletion writes an empty link, which loads again.
    auto again = roundTrip(*loaded);
    auto* firstAgain = dynamic_cast<TestLinker*>(again->findByName(QStringLiteral("linker before target")));
    EXPECT_EQ(firstAgain->drawing, nullptr);
    EXPECT_NE(firstAgain->peer, nullptr);
}

TEST(FWSetupFile, FilesOnDiskRoundTripAndWritesAreAtomic) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString xml = dir.filePath(QStringLiteral("setup.xml"));
    const QString data = FWSetupFile::dataPathFor(xml);
    EXPECT_EQ(data, dir.filePath(QStringLiteral("setup.data")));
    auto root = makeSetup();
    FWSetupFile::save(*root, xml, data);
    auto loaded = FWSetupFile::load(xml, data);
    EXPECT_EQ(FWSetupFile::toXml(*loaded), FWSetupFile::toXml(*root));

    // Saving into a folder that does not exist fails cleanly and leaves no
    // temporary files behind.
    const QString bad = dir.filePath(QStringLiteral("missing/setup.xml"));
    EXPECT_THROW(FWSetupFile::save(*root, bad, FWSetupFile::dataPathFor(bad)), FWError);
    EXPECT_EQ(QDir(dir.path()).entryList(QDir::Files).size(), 2);
}

TEST(FWSetupFile, ExistingFilesSurviveAFailedSave) {
    QTemporaryDir dir;
    const QString xml = dir.filePath(QStringLiteral("setup.xml"));
    const QString data = FWSetupFile::dataPathFor(xml);
    auto root = makeSetup();
    FWSetupFile::save(*root, xml, data);
    QFile f(xml);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QByteArray before = f.readAll();
    f.close();
    // The .data path is a directory: the save must fail before the XML is replaced.
    const QString blocked = dir.filePath(QStringLiteral("blocked.data"));
    ASSERT_TRUE(QDir().mkdir(blocked));
    dynamic_cast<TestAllTypes*>(root->findByType(QStringLiteral("TestAllTypes"))[0])->count = 7;
    EXPECT_THROW(FWSetupFile::save(*root, xml, blocked), FWError);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    EXPECT_EQ(f.readAll(), before);
}

// ---------------------------------------------------------------- bad XML

const char header[] = "<?xml version=\"1.0\"?>\n<fgcontrol-setup formatVersion=\"1\" setupUid=\"u\">\n";

std::string loadError(const std::string& body) {
    return messageOf([&] { FWSetupFile::fromXml(QByteArray((header + body + "</fgcontrol-setup>\n").c_str()), "bad.xml"); });
}

TEST(FWSetupFileErrors, MalformedXmlNamesFileLineAndColumn) {
    const std::string m = messageOf([] { FWSetupFile::fromXml("<fgcontrol-setup formatVersion=\"1\">\n<object", "bad.xml"); });
    EXPECT_NE(m.find("bad.xml:2:"), std::string::npos) << m;
    EXPECT_NE(m.find("malformed XML"), std::string::npos) << m;
}

TEST(FWSetupFileErrors, UnknownTypeIsNamed) {
    const std::string m = loadError("<object type=\"Nonsense\" name=\"x\" id=\"5\"/>\n");
    EXPECT_NE(m.find("bad.xml:3"), std::string::npos) << m;
    EXPECT_NE(m.find("unknown type 'Nonsense'"), std::string::npos) << m;
}

TEST(FWSetupFileErrors, AbstractTypeIsRefused) {
    EXPECT_NE(loadError("<object type=\"TestShape\" id=\"5\"/>\n").find("abstract"), std::string::npos);
}

TEST(FWSetupFileErrors, MissingDuplicateOrNonNumericIds) {
    EXPECT_NE(loadError("<object type=\"TestSquare\" name=\"x\"/>\n").find("no 'id'"), std::string::npos);
    EXPECT_NE(loadError("<object type=\"TestSquare\" id=\"12a\"/>\n").find("'12a' is not a positive integer"),
              std::string::npos);
    const std::string dup =
        loadError("<object type=\"TestSquare\" id=\"7\"/>\n<object type=\"TestCircle\" id=\"7\"/>\n");
    EXPECT_NE(dup.find("bad.xml:4"), std::string::npos) << dup;
    EXPECT_NE(dup.find("duplicate object id 7"), std::string::npos) << dup;
}

TEST(FWSetupFileErrors, DanglingReferenceIsNamed) {
    const std::string m = loadError(
        "<object type=\"TestLinker\" name=\"l\" id=\"8\"><section class=\"TestLinker\">"
        "<reference name=\"drawing\" id=\"999\"/></section></object>\n");
    EXPECT_NE(m.find("object 8 (TestLinker)"), std::string::npos) << m;
    EXPECT_NE(m.find("'drawing'"), std::string::npos) << m;
    EXPECT_NE(m.find("999, which does not exist"), std::string::npos) << m;
}

TEST(FWSetupFileErrors, ReferenceToWrongClassIsRefused) {
    const std::string m = loadError(
        "<object type=\"TestSquare\" id=\"3\"/>\n"
        "<object type=\"TestLinker\" id=\"8\"><section class=\"TestLinker\">"
        "<reference name=\"drawing\" id=\"3\"/></section></object>\n");
    EXPECT_NE(m.find("a TestDrawing is required"), std::string::npos) << m;
}

TEST(FWSetupFileErrors, ParameterOfWrongTypeOrOutOfRange) {
    const std::string wrongTag = loadError(
        "<object type=\"TestAllTypes\" id=\"9\"><section class=\"TestAllTypes\">\n"
        "<double name=\"count\">3</double></section></object>\n");
    EXPECT_NE(wrongTag.find("bad.xml:4"), std::string::npos) << wrongTag;
    EXPECT_NE(wrongTag.find("parameter 'count'"), std::string::npos) << wrongTag;
    EXPECT_NE(wrongTag.find("expected a <int>"), std::string::npos) << wrongTag;
    const std::string notNumber = loadError(
        "<object type=\"TestAllTypes\" id=\"9\"><section class=\"TestAllTypes\">"
        "<int name=\"count\">many</int></section></object>\n");
    EXPECT_NE(notNumber.find("expected an integer, found 'many'"), std::string::npos) << notNumber;
    const std::string range = loadError(
        "<object type=\"TestAllTypes\" id=\"9\"><section class=\"TestAllTypes\">"
        "<double name=\"ratio\">1.5</double></section></object>\n");
    EXPECT_NE(range.find("outside the allowed range"), std::string::npos) << range;
    const std::string badEnum = loadError(
        "<object type=\"TestAllTypes\" id=\"9\"><section class=\"TestAllTypes\">"
        "<enum name=\"mode\">delta</enum></section></object>\n");
    EXPECT_NE(badEnum.find("expected one of: alpha, beta, gamma"), std::string::npos) << badEnum;
}

TEST(FWSetupFileErrors, NewerFormatVersionIsRefused) {
    const std::string m = messageOf([] { FWSetupFile::fromXml("<fgcontrol-setup formatVersion=\"99\"/>", "new.xml"); });
    EXPECT_NE(m.find("newer FGControl"), std::string::npos) << m;
}

TEST(FWSetupFileErrors, MissingFileIsNamed) {
    const std::string m = messageOf([] { FWSetupFile::load(QStringLiteral("/nonexistent/x.xml")); });
    EXPECT_NE(m.find("/nonexistent/x.xml: file not found"), std::string::npos) << m;
}

// ---------------------------------------------------------------- bad .data

struct DataFixture : ::testing::Test {
    std::unique_ptr<FWRoot> root = makeSetup();
    QByteArray data = FWSetupFile::toData(*root);
    TestAllTypes* all() { return dynamic_cast<TestAllTypes*>(root->findByType(QStringLiteral("TestAllTypes"))[0]); }
    std::string load(const QByteArray& bytes) {
        return messageOf([&] { FWSetupFile::dataFromBytes(*root, bytes, QStringLiteral("bad.data")); });
    }
    // Offset of the first block's payload.
    int payloadStart() const {
        const int uidLength = static_cast<int>(qFromLittleEndian<quint32>(data.constData() + 12));
        const int revisionLength = static_cast<int>(qFromLittleEndian<quint32>(data.constData() + 16 + uidLength));
        const int blocks = 16 + uidLength + 4 + revisionLength + 4;
        const int typeLength = static_cast<int>(qFromLittleEndian<quint32>(data.constData() + blocks + 8));
        return blocks + 8 + 4 + typeLength + 8 + 4;
    }
};

TEST_F(DataFixture, TruncatedFileIsRefusedAndNothingChanges) {
    all()->trace = {9};
    const std::string m = load(data.left(data.size() - 3));
    EXPECT_NE(m.find("bad.data"), std::string::npos) << m;
    EXPECT_NE(m.find("past the end of the file"), std::string::npos) << m;
    EXPECT_EQ(all()->trace, std::vector<double>({9}));
}

TEST_F(DataFixture, WrongMagicOrVersion) {
    QByteArray bad = data;
    bad[1] = 'X';
    EXPECT_NE(load(bad).find("wrong magic number"), std::string::npos);
    bad = data;
    bad[8] = 7;
    EXPECT_NE(load(bad).find("unsupported .data format version 7"), std::string::npos);
}

TEST_F(DataFixture, ChecksumMismatchNamesTheObject) {
    QByteArray bad = data;
    bad[payloadStart() + 2] = static_cast<char>(bad[payloadStart() + 2] ^ 0x40);
    const std::string m = load(bad);
    EXPECT_NE(m.find("checksum mismatch"), std::string::npos) << m;
    EXPECT_NE(m.find(std::to_string(all()->id())), std::string::npos) << m;
}

TEST_F(DataFixture, BlockLengthPastEndOfFile) {
    QByteArray bad = data;
    const int lengthOffset = payloadStart() - 12;
    qToLittleEndian<quint64>(1ULL << 40, bad.data() + lengthOffset);
    EXPECT_NE(load(bad).find("past the end of the file"), std::string::npos);
}

TEST_F(DataFixture, ArrayWhoseSizeDoesNotMatchItsShape) {
    all()->traceLength = 4;  // the XML now says 4 entries; the file holds 5
    const std::string m = load(data);
    EXPECT_NE(m.find("stored array has 5 entries, but its shape needs 4"), std::string::npos) << m;
    EXPECT_NE(m.find("parameter 'trace'"), std::string::npos) << m;
}

TEST(FWBinaryArchiveErrors, AbsurdlyLargeArrayIsRefusedBeforeAllocating) {
    FWBinarySavingArchive out;
    std::vector<double> v = {1, 2};
    out.openSection(QStringLiteral("S"));
    out.synchronize(QStringLiteral("trace"), v);
    out.closeSection();
    QByteArray bytes = out.payload();
    const int at = bytes.indexOf("trace");
    ASSERT_GT(at, 0);
    qToLittleEndian<quint64>(1ULL << 60, bytes.data() + at + 5);
    const std::string m = messageOf([&] { FWBinaryLoadingArchive in(bytes, "x.data", 100, 5, "T"); });
    EXPECT_NE(m.find("array claims 1152921504606846976 entries, more than"), std::string::npos) << m;
    EXPECT_NE(m.find("x.data (byte 1"), std::string::npos) << m;
}

TEST(FWBinaryArchiveErrors, EntryOfWrongTypeIsNamed) {
    FWBinarySavingArchive out;
    int count = 3;
    out.synchronize(QStringLiteral("count"), count);
    FWBinaryLoadingArchive in(out.payload(), "x.data", 0, 5, "T");
    double d = 0;
    const std::string m = messageOf([&] { in.synchronize(QStringLiteral("count"), d); });
    EXPECT_NE(m.find("expected a double, found a int"), std::string::npos) << m;
}

TEST_F(DataFixture, DataOfAnotherSetupIsRefused) {
    auto other = makeSetup();
    const std::string m = load(FWSetupFile::toData(*other));
    EXPECT_NE(m.find("belongs to another setup"), std::string::npos) << m;
}

TEST_F(DataFixture, LoadingAppliesToObjectsMatchedById) {
    auto copy = roundTrip(*root);
    dynamic_cast<TestAllTypes*>(copy->findByType(QStringLiteral("TestAllTypes"))[0])->trace = {5, 4, 3, 2, 1};
    const QByteArray changed = FWSetupFile::toData(*copy);
    FWSetupFile::dataFromBytes(*root, changed, QStringLiteral("changed.data"));
    EXPECT_EQ(all()->trace, std::vector<double>({5, 4, 3, 2, 1}));
}

}  // namespace
