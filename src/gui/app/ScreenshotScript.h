#pragma once

#include <QSize>
#include <QString>
#include <QStringList>

class MainWindow;

// What `fgcontrol --screenshot` does: open a setup, prepare the window the
// way the options say (select an object, run inference, drop message
// displays, open visualizers, lay the canvas out), render one part of the editor to a PNG.
// Runs under QT_QPA_PLATFORM=offscreen; the user guide's figures are made
// with it.
struct ScreenshotScript {
    QString output;
    QString setup;
    QSize size{1600, 1000};
    // main | factor-dialog | create-dialog | properties | configuration |
    // visualizer (the first one opened, in its dock) | visualizer:KIND (the
    // first of that kind, floated at `size`)
    QString part = QStringLiteral("main");
    QString select;            // object name to select (properties follow)
    QStringList visualize;     // object names to open visualizers for ("NAME:KIND" picks the kind)
    bool infer = false;
    bool autoLayout = false;   // Edit -> Auto layout on the canvas graph first (--auto-layout)
    int messageDisplays = 0;   // drop this many message displays
    int explore = 0;           // every pendulum explores (and records) this many steps first, every
                               // Katana arm records this many points of reaching movements (seed 1)
    int train = 0;             // then every GraphTrainer trains this many rounds
    bool noData = false;       // open the setup's XML alone (--no-data)
    bool runViews = false;     // let the open visualizers run what they run (--run) and wait

    // Returns the process exit code (0 ok, 2 the setup did not open, 1 other).
    int run(MainWindow& window) const;
};
