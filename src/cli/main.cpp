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
    // The plugins' classes (and their experiments' runners) are known to
    // every command; `plugins` lists them.
    FWPluginHost::instance().addRegistry(ExperimentRunners::pluginRegistry());
    for (const QString& refusal : FWPluginHost::instance().loadAll(QStringLiteral("cli")))
        std::cerr << "fgcontrol-cli: " << refusal.toStdString() << "\n";
    const int status = Cli::run(QCoreApplication::arguments(), std::cout, std::cerr);
    // Everything is out before MPI_Finalize lets mpirun end the job.
    std::cout.flush();
    return status;
}
