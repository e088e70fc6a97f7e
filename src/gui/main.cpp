#include "gui/app/EditorPlugins.h"
#include "gui/app/MainWindow.h"
#include "gui/app/ScreenshotScript.h"

#include <QApplication>
#include <QCommandLineParser>

#include <iostream>

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("FGControl"));
    QApplication::setApplicationName(QStringLiteral("fgcontrol"));
    QApplication::setApplicationVersion(QStringLiteral("0.1.0"));
    // Before any window: the palette and the menus list what plugins add.
    for (const QString& refusal : loadEditorPlugins()) std::cerr << "fgcontrol: " << refusal.toStdString() << "\n";

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("FGControl: edit, run and watch factor graphs."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("setup"), QStringLiteral("A setup (NAME.xml) to open."));
    const QCommandLineOption screenshot(QStringLiteral("screenshot"),
                                        QStringLiteral("Render the window to OUT.png and exit."), QStringLiteral("OUT"));
    const QCommandLineOption size(QStringLiteral("size"), QStringLiteral("Window size for --screenshot (default 1600x1000)."),
                                  QStringLiteral("WxH"), QStringLiteral("1600x1000"));
    const QCommandLineOption part(QStringLiteral("part"),
                                  QStringLiteral("What --screenshot renders: main, factor-dialog, dialog, create-dialog, "
                                                 "properties, configuration, visualizer (the first opened), visualizer:KIND."),
                                  QStringLiteral("PART"), QStringLiteral("main"));
    const QCommandLineOption select(QStringLiteral("select"), QStringLiteral("Select the object with this name."),
                                    QStringLiteral("NAME"));
    const QCommandLineOption visualize(QStringLiteral("visualize"),
                                       QStringLiteral("Open a visualizer for the object with this name (repeatable; NAME:KIND picks the kind)."),
                                       QStringLiteral("NAME"));
    const QCommandLineOption infer(QStringLiteral("infer"), QStringLiteral("Run inference before the screenshot."));
    const QCommandLineOption autoLayout(QStringLiteral("auto-layout"),
                                        QStringLiteral("Lay the canvas graph out (Edit > Auto layout) before the screenshot."));
    const QCommandLineOption messages(QStringLiteral("messages"),
                                      QStringLiteral("Drop N message displays on the canvas before the screenshot."),
                                      QStringLiteral("N"), QStringLiteral("0"));
    const QCommandLineOption explore(QStringLiteral("explore"),
                                     QStringLiteral("Let every pendulum explore (and record) N steps, and every Katana arm record N "
                                                    "points of reaching movements, before the screenshot."),
                                     QStringLiteral("N"), QStringLiteral("0"));
    const QCommandLineOption train(QStringLiteral("train"),
                                   QStringLiteral("Then train every GraphTrainer N rounds before the screenshot."),
                                   QStringLiteral("N"), QStringLiteral("0"));
    const QCommandLineOption runViews(QStringLiteral("run"),
                                      QStringLiteral("Let the open visualizers run what they run (HNN training, "
                                                     "experiments) and wait for the end before the screenshot."));
    const QCommandLineOption noData(QStringLiteral("no-data"),
                                    QStringLiteral("Open the setup's XML alone, without its .data file."));
    parser.addOptions({screenshot, size, part, select, visualize, infer, autoLayout, messages, explore, train, runViews, noData});
    parser.process(app);

    MainWindow window;
    const QStringList positional = parser.positionalArguments();
    if (parser.isSet(screenshot)) {
        ScreenshotScript script;
        script.output = parser.value(screenshot);
        script.setup = positional.value(0);
        const QStringList wh = parser.value(size).split(QLatin1Char('x'));
        if (wh.size() == 2 && wh[0].toInt() > 0 && wh[1].toInt() > 0) script.size = QSize(wh[0].toInt(), wh[1].toInt());
        script.part = parser.value(part);
        script.select = parser.value(select);
        script.visualize = parser.values(visualize);
        script.infer = parser.isSet(infer);
        script.autoLayout = parser.isSet(autoLayout);
        script.messageDisplays = parser.value(messages).toInt();
        script.explore = parser.value(explore).toInt();
        script.train = parser.value(train).toInt();
        script.noData = parser.isSet(noData);
        script.runViews = parser.isSet(runViews);
        return script.run(window);
    }
    window.show();
    if (!positional.isEmpty())
        window.openFile(positional.first(),
                        parser.isSet(noData) ? FWSetupFile::DataUse::Ignore : FWSetupFile::DataUse::Required);
    return app.exec();
}
