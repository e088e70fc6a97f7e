#include "cli/CliCommands.h"
#include "cli/MpiWorld.h"
#include "control/ExperimentRunner.h"
#include "framework/FWPluginHost.h"

#include <QCoreApplication>

#include <iostream>

int main(int argc, char** argv) {
    // Before anything else, as MPI asks; it does nothing unless mpirun
    // started the process.
    Cli::MpiSession mpi(argc, argv);
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("fgcontrol-cli"));
    // A plugin is loaded when a setup needs one of its classes (list-types
    // and plugins load them all), with its experiments' runners; a refused
    // plugin is reported then.
    FWPluginHost& plugins = FWPluginHost::instance();
    plugins.addRegistry(ExperimentRunners::pluginRegistry());
    plugins.loadOnDemand(QStringLiteral("cli"), [](const QString& refusal) {
        std::cerr << "fgcontrol-cli: " << refusal.toStdString() << "\n";
    });
    const int status = Cli::run(QCoreApplication::arguments(), std::cout, std::cerr);
    // Everything is out before MPI_Finalize lets mpirun end the job.
    std::cout.flush();
    return status;
}
