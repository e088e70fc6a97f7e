#include <QApplication>
#include <QTest>

#include <functional>
#include <map>
#include <memory>

std::unique_ptr<QObject> makeAutoLayoutTest();
std::unique_ptr<QObject> makeCanvasTest();
std::unique_ptr<QObject> makeCanvasExportTest();
std::unique_ptr<QObject> makeCanvasRegistryTest();
std::unique_ptr<QObject> makeConfigurationTest();
std::unique_ptr<QObject> makeCoalescingTest();
std::unique_ptr<QObject> makeFactorDialogTest();
std::unique_ptr<QObject> makeFilesTest();
std::unique_ptr<QObject> makeHnnCanvasTest();
std::unique_ptr<QObject> makeHnnViewsTest();
std::unique_ptr<QObject> makeJobRunnerTest();
std::unique_ptr<QObject> makeKatanaViewsTest();
std::unique_ptr<QObject> makeModelFilesTest();
std::unique_ptr<QObject> makePropertiesTest();

// `test_gui SUITE [QTest options]` runs one suite; without a suite, all.
int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("FGControlTests"));
    const std::map<QString, std::function<std::unique_ptr<QObject>()>> suites = {
        {QStringLiteral("autolayout"), makeAutoLayoutTest},
        {QStringLiteral("canvas"), makeCanvasTest},
        {QStringLiteral("canvasexport"), makeCanvasExportTest},
        {QStringLiteral("canvasregistry"), makeCanvasRegistryTest},
        {QStringLiteral("configuration"), makeConfigurationTest},
        {QStringLiteral("coalescing"), makeCoalescingTest},
        {QStringLiteral("factordialog"), makeFactorDialogTest},
        {QStringLiteral("files"), makeFilesTest},
        {QStringLiteral("hnncanvas"), makeHnnCanvasTest},
        {QStringLiteral("hnnviews"), makeHnnViewsTest},
        {QStringLiteral("jobs"), makeJobRunnerTest},
        {QStringLiteral("katana"), makeKatanaViewsTest},
        {QStringLiteral("modelfiles"), makeModelFilesTest},
        {QStringLiteral("properties"), makePropertiesTest}};
    QStringList args = QApplication::arguments();
    const QString chosen = args.size() > 1 && suites.count(args[1]) ? args.takeAt(1) : QString();
    int failures = 0;
    for (const auto& suite : suites) {
        if (!chosen.isEmpty() && suite.first != chosen) continue;
        std::unique_ptr<QObject> test = suite.second();
        failures += QTest::qExec(test.get(), args);
    }
    return failures == 0 ? 0 : 1;
}
