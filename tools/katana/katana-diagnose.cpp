// fgc-katana-diagnose TRAINED.xml [--experiment NAME] [--targets N] [--decay D] [--iterations N] [--maximum]
// Where the factor-graph controller's error comes from, on a trained
// Katana setup (fgcontrol-cli run ... --save TRAINED.xml):
//  - "at target": the arm already at a target pose; the tip error of the
//    decision (a controller at rest there would stay; its error is the
//    model's bias at that pose);
//  - "from home": one decision from the home pose;
//  - "quantised": the tip error of the target pose with every angle moved
//    to its bin centre (the floor the discretisation alone sets).
#include "control/katana/KatanaController.h"
#include "control/katana/KatanaEvaluation.h"
#include "control/katana/KatanaExperiment.h"
#include "datasources/DataVariable.h"
#include "datasources/katana/KatanaBaseModel.h"
#include "framework/FWError.h"
#include "framework/FWSetupFile.h"

#include <QCoreApplication>

#include <algorithm>
#include <iostream>
#include <random>
#include <vector>

namespace {
double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v[v.size() / 2];
}
}  // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    QStringList args = app.arguments().mid(1);
    QString experimentName;
    int targets = 200, iterations = 0;
    double decay = 0;
    bool maximum = false;
    QStringList positional;
    for (int i = 0; i < args.size(); ++i) {
        if (args[i] == "--experiment" && i + 1 < args.size()) experimentName = args[++i];
        else if (args[i] == "--targets" && i + 1 < args.size()) targets = args[++i].toInt();
        else if (args[i] == "--decay" && i + 1 < args.size()) decay = args[++i].toDouble();
        else if (args[i] == "--iterations" && i + 1 < args.size()) iterations = args[++i].toInt();
        else if (args[i] == "--maximum") maximum = true;
        else positional << args[i];
    }
    if (positional.size() != 1 || targets < 1) {
        std::cerr << "usage: fgc-katana-diagnose TRAINED.xml [--experiment NAME] [--targets N]\n";
        return 2;
    }
    try {
        auto root = FWSetupFile::open(positional[0]).root;
        KatanaExperiment* e = nullptr;
        for (FWSerializable* o : root->findByType(QStringLiteral("KatanaExperiment")))
            if (experimentName.isEmpty() || o->name() == experimentName) e = static_cast<KatanaExperiment*>(o);
        if (!e) throw FWError("no such Katana experiment");
        KatanaController& controller = *e->controller();
        KatanaBaseModel& arm = *e->arm();
        if (decay > 0) controller.setAngleDecay(decay);
        if (iterations > 0) controller.setIterations(iterations);
        if (maximum)
            for (int j = 0; j < katana::jointCount; ++j)
                arm.variable(QString::fromLatin1(katana::joints()[j].name))->setDecoder(DataVariable::Decoder::Maximum);
        std::mt19937_64 random(static_cast<std::uint64_t>(e->evaluation()->targetSeed()));
        std::vector<double> atTarget, fromHome, quantised;
        for (int k = 0; k < targets; ++k) {
            const katana::JointAngles pose = arm.randomSafePose(random);
            const katana::Point target = katana::tipPosition(pose);
            if (k == 0 && qEnvironmentVariableIsSet("FGC_DEBUG")) {
                controller.decide(target, pose);
                const auto& m = controller.lastMessages();
                for (std::size_t r = 0; r < m.inputs.size(); ++r) {
                    std::cout << "in ";
                    for (double x : m.inputs[r]) std::cout << x << " ";
                    std::cout << "\nout ";
                    for (double x : m.outputs[r]) std::cout << x << " ";
                    std::cout << "\n";
                }
            }
            atTarget.push_back(katana::distance(katana::tipPosition(controller.decide(target, pose)), target));
            fromHome.push_back(
                katana::distance(katana::tipPosition(controller.decide(target, katana::homePose())), target));
            katana::JointAngles centres = pose;
            for (int j = 0; j < katana::jointCount; ++j) {
                const DataVariable* v = arm.variable(QString::fromLatin1(katana::joints()[j].name));
                centres[j] = v->centre(v->stateOf(pose[j]));
            }
            quantised.push_back(katana::distance(katana::tipPosition(centres), target));
        }
        std::cout << "median tip error (mm) over " << targets << " target poses\n"
                  << "  decision at the target pose: " << median(atTarget) << "\n"
                  << "  one decision from home:      " << median(fromHome) << "\n"
                  << "  angles at their bin centres: " << median(quantised) << "\n";
    } catch (const FWError& error) {
        std::cerr << "fgc-katana-diagnose: " << error.what() << "\n";
        return 2;
    }
    return 0;
}
