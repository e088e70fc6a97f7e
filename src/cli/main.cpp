#include "cli/CliCommands.h"

#include <QCoreApplication>

#include <iostream>

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("fgcontrol-cli"));
    return Cli::run(QCoreApplication::arguments(), std::cout, std::cerr);
}
