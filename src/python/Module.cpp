// The Python module fgcontrol (docs/python.md).
#include "python/Bindings.h"

#include "framework/FWError.h"

namespace py = pybind11;

PYBIND11_MODULE(fgcontrol, m) {
    m.doc() = "FGControl's setups, factor graphs, inference, trainers and experiments (docs/python.md)";
    // Every FWError becomes fgcontrol.Error with the one-line message the
    // CLI prints after "fgcontrol-cli COMMAND: ".
    py::register_exception<FWError>(m, "Error", PyExc_RuntimeError);
    Bindings::bindSetups(m);
    Bindings::bindGraphs(m);
    Bindings::bindTraining(m);
}
