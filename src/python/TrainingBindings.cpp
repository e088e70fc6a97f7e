// Training and experiments: GraphTrainer on a DataModel, the pendulum as a
// data source, and the experiments of Chapters 3 and 4 with their metrics.
// Everything long runs with the GIL released and the setup marked busy.
#include "python/Bindings.h"

#include "python/Conversions.h"
#include "python/Handles.h"

#include "control/PendulumExperiment.h"
#include "control/hnn/HnnExperiment.h"
#include "control/katana/KatanaExperiment.h"
#include "datasources/DataModel.h"
#include "datasources/TraceCsv.h"
#include "factorgraph/FactorGraph.h"
#include "datasources/pendulum/PendulumBaseModel.h"
#include "trainers/GraphTrainer.h"

#include <pybind11/stl.h>

#include <optional>

namespace py = pybind11;
using Conversions::qstr;
using Conversions::str;

namespace {

py::dict roundDict(const GraphTrainer::RoundReport& r) {
    py::dict d;
    d["log_likelihood"] = r.logLikelihood;
    d["points"] = r.points;
    d["seconds"] = r.seconds;
    d["exact"] = r.exact;
    return d;
}

py::list train(const TrainerHandle& self, const std::optional<int>& rounds) {
    GraphTrainer& trainer = self.as<GraphTrainer>();
    if (rounds && *rounds < 1)
        throw FWError("rounds must be at least 1, not " + std::to_string(*rounds), trainer.errorLocation("rounds"));
    std::vector<GraphTrainer::RoundReport> reports;
    {
        BusyScope busy(*self.setup(), "training with '" + str(trainer.name()) + "'");
        py::gil_scoped_release nogil;
        trainer.validate();
        reports = trainer.train(rounds.value_or(0));
    }
    py::list list;
    for (const GraphTrainer::RoundReport& r : reports) list.append(roundDict(r));
    return list;
}

double logLikelihood(const TrainerHandle& self) {
    GraphTrainer& trainer = self.as<GraphTrainer>();
    BusyScope busy(*self.setup(), "log_likelihood() of '" + str(trainer.name()) + "'");
    py::gil_scoped_release nogil;
    return trainer.logLikelihood();
}

py::dict observationDict(const PendulumBaseModel::Observation& o) {
    py::dict d;
    d["angle"] = o.angleDegrees;
    d["speed"] = o.speedDegreesPerSecond;
    d["motor"] = o.motorCommand;
    return d;
}

py::dict stepPendulum(const PendulumHandle& self, int steps) {
    PendulumBaseModel& pendulum = self.as<PendulumBaseModel>();
    if (steps < 1) throw FWError("steps must be at least 1, not " + std::to_string(steps), pendulum.errorLocation());
    PendulumBaseModel::Observation last;
    {
        BusyScope busy(*self.setup(), "step() of '" + str(pendulum.name()) + "'");
        py::gil_scoped_release nogil;
        for (int i = 0; i < steps; ++i) pendulum.step();
        last = pendulum.currentObservation();
    }
    return observationDict(last);
}

int explore(const PendulumHandle& self, int steps) {
    PendulumBaseModel& pendulum = self.as<PendulumBaseModel>();
    BusyScope busy(*self.setup(), "explore() of '" + str(pendulum.name()) + "'");
    py::gil_scoped_release nogil;
    return pendulum.explore(steps);
}

// The recorded trace: one row per step, one column per quantity (a copy).
py::array_t<double> traceOf(const DataModelHandle& self) {
    const DataModel& model = self.as<DataModel>();
    const int steps = model.recordedSteps();
    const int columns = model.quantities().size();
    py::array_t<double> array({steps, columns});
    auto a = array.mutable_unchecked<2>();
    for (int s = 0; s < steps; ++s)
        for (int c = 0; c < columns; ++c) a(s, c) = model.recorded(s, c);
    return array;
}

// Replaces the trace by a CSV file's (TraceCsv: all or nothing); the
// number of values clamped into their variables' ranges, with a Python
// warning saying where when there were any.
int importCsv(const DataModelHandle& self, const std::string& path, bool clamp) {
    DataModel& model = self.as<DataModel>();
    const QString file = QString::fromStdString(path);
    const TraceCsv::Imported imported = TraceCsv::read(file, model, clamp);
    TraceCsv::install(model, imported.trace);
    if (imported.clamped > 0)
        py::module_::import("warnings").attr("warn")(path + ": " + imported.clampWarning());
    return imported.clamped;
}

// The experiment's kind decides how it runs; HNN experiments take the
// worlds and threads of HnnExperiment::RunOptions.
py::dict runExperiment(const ExperimentHandle& self, int firstWorlds, int threads) {
    FWSerializable& object = self.object();
    auto* pendulum = dynamic_cast<PendulumExperiment*>(&object);
    auto* hnn = dynamic_cast<HnnExperiment*>(&object);
    auto* katana = dynamic_cast<KatanaExperiment*>(&object);
    if (!hnn && (firstWorlds != -1 || threads != 0))
        throw FWError("first_worlds and threads apply only to an HnnExperiment", object.errorLocation());
    QJsonObject metrics;
    {
        BusyScope busy(*self.setup(), "experiment '" + str(object.name()) + "'");
        py::gil_scoped_release nogil;
        if (pendulum) {
            pendulum->run();
            metrics = pendulum->metrics();
        } else if (hnn) {
            HnnExperiment::RunOptions options;
            options.firstWorlds = firstWorlds;
            options.threads = threads;
            hnn->run(options);
            metrics = hnn->metrics();
        } else {
            katana->run();
            metrics = katana->metrics();
        }
    }
    return Conversions::toDict(metrics);
}

py::dict metricsOf(const ExperimentHandle& self) {
    FWSerializable& object = self.object();
    if (auto* e = dynamic_cast<PendulumExperiment*>(&object)) return Conversions::toDict(e->metrics());
    if (auto* e = dynamic_cast<HnnExperiment*>(&object)) return Conversions::toDict(e->metrics());
    return Conversions::toDict(static_cast<KatanaExperiment&>(object).metrics());
}

}  // namespace

namespace Bindings {

void bindTraining(py::module_& m) {
    py::class_<TrainerHandle, ObjectHandle>(m, "GraphTrainer",
                                            "Trains the factors of its graph on the data points of its data model")
        .def("train", &train, py::arg("rounds") = py::none(),
             "Runs ROUNDS training rounds (default: the trainer's 'rounds'); one dict per round")
        .def("log_likelihood", &logLikelihood, "sum_i log p(Y^i) of the current parameters, without training")
        .def_property_readonly("graph",
                               [](const TrainerHandle& t) { return wrap(t.setup(), t.as<GraphTrainer>().graph()); })
        .def_property_readonly("data_model",
                               [](const TrainerHandle& t) { return wrap(t.setup(), t.as<GraphTrainer>().dataModel()); })
        .def_property_readonly("steps_done", [](const TrainerHandle& t) { return t.as<GraphTrainer>().stepsDone(); })
        .def_property_readonly(
            "history", [](const TrainerHandle& t) { return t.as<GraphTrainer>().logLikelihoodHistory(); },
            "The log-likelihood of every completed round, oldest first")
        .def("clear_history", [](const TrainerHandle& t) { t.as<GraphTrainer>().clearHistory(); });

    py::class_<DataModelHandle, ObjectHandle>(m, "DataModel", "A source of data points (recorded trace, simulation)")
        .def_property_readonly("quantities",
                               [](const DataModelHandle& d) {
                                   std::vector<std::string> q;
                                   for (const QString& s : d.as<DataModel>().quantities()) q.push_back(str(s));
                                   return q;
                               })
        .def_property_readonly("recorded_steps",
                               [](const DataModelHandle& d) { return d.as<DataModel>().recordedSteps(); })
        .def_property_readonly("data_points",
                               [](const DataModelHandle& d) { return d.as<DataModel>().dataPointCount(); })
        .def("trace", &traceOf, "The recorded trace (a copy): one row per step, one column per quantity")
        .def("clear_trace", [](const DataModelHandle& d) { d.as<DataModel>().clearTrace(); })
        .def("import_csv", &importCsv, py::arg("path"), py::arg("clamp") = false,
             "Replaces the trace by a trace CSV file (docs/file-formats.md); refused whole, with the file, line and "
             "column, unless every value fits (clamp=True moves out-of-range values into range and warns)")
        .def(
            "export_csv",
            [](const DataModelHandle& d, const std::string& path) {
                TraceCsv::write(d.as<DataModel>(), QString::fromStdString(path));
            },
            py::arg("path"), "Writes the trace as a trace CSV file (atomically)");

    py::class_<PendulumHandle, DataModelHandle>(m, "Pendulum", "A pendulum (simulated or serial) as a data model")
        .def_property(
            "motor_command", [](const PendulumHandle& p) { return p.as<PendulumBaseModel>().motorCommand(); },
            [](const PendulumHandle& p, double command) {
                PendulumBaseModel& pendulum = p.as<PendulumBaseModel>();
                if (!(command >= -1.0 && command <= 1.0))
                    throw FWError("a motor command is in [-1, 1], not " + std::to_string(command),
                                  pendulum.errorLocation());
                pendulum.setMotorCommand(command);
            },
            "The command applied from the next step on, in [-1, 1]")
        .def("step", &stepPendulum, py::arg("steps") = 1,
             "Advances STEPS data steps; returns the last observation {'angle', 'speed', 'motor'} (degrees, deg/s)")
        .def_property_readonly(
            "observation",
            [](const PendulumHandle& p) { return observationDict(p.as<PendulumBaseModel>().currentObservation()); })
        .def_property(
            "recording", [](const PendulumHandle& p) { return p.as<PendulumBaseModel>().isRecording(); },
            [](const PendulumHandle& p, bool on) { p.as<PendulumBaseModel>().setRecording(on); },
            "Whether step() appends each observation to the trace")
        .def("explore", &explore, py::arg("steps"),
             "Records STEPS steps of exploration for training data; returns the steps recorded");

    py::class_<ExperimentHandle, ObjectHandle>(m, "Experiment",
                                               "A PendulumExperiment, HnnExperiment or KatanaExperiment")
        .def("run", &runExperiment, py::arg("first_worlds") = -1, py::arg("threads") = 0,
             "Runs the experiment as `fgcontrol-cli run` does and returns its metrics")
        .def_property_readonly("metrics", &metricsOf, "The metrics of the last run (empty before one)");
}

}  // namespace Bindings
