// The Python module fgcontrol (docs/python.md).
#include "python/Bindings.h"

#include "framework/FWError.h"

namespace py = pybind11;

PYBIND11_MODULE(fgcontrol, m) {
    m.doc() = "FGControl's setups, factor graphs, inference, trainers and experiments (docs/python.md)";
    // Every FWError becomes fgcontrol.Error: its message is the one line the
    // CLI prints after "fgcontrol-cli COMMAND: "; the attributes problem,
    // file and line (None when unknown) give the parts.
    static py::exception<FWError> error(m, "Error", PyExc_RuntimeError);
    py::register_exception_translator([](std::exception_ptr raised) {
        try {
            if (raised) std::rethrow_exception(raised);
        } catch (const FWError& e) {
            py::object instance = py::reinterpret_borrow<py::object>(error)(py::str(e.what()));
            instance.attr("problem") = py::str(FWError::oneLine(e.problem()));
            instance.attr("file") =
                e.where().file.empty() ? py::object(py::none()) : py::object(py::str(e.where().file));
            instance.attr("line") = e.where().line < 0 ? py::object(py::none()) : py::object(py::int_(e.where().line));
            PyErr_SetObject(error.ptr(), instance.ptr());
        }
    });
    Bindings::bindSetups(m);
    Bindings::bindGraphs(m);
    Bindings::bindTraining(m);
}
