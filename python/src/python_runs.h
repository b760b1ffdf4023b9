// ppcbed.run in C++: a scenario prepared with the controller a Python call names, run in process
// (the GIL released), its trace kept as one array and, with an output folder, written as
// `ppcbed run` writes it.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "run/prepared_run.h"
#include "trace/array_trace_sink.h"

namespace ppcbed::python {

namespace py = pybind11;

// The scenario file with its overrides and `controller`: None for the scenario's own, "outside"
// for none (every command from Python), or a Python controller object. Called with the GIL.
PreparedRun PrepareFor(const std::string& scenario, const std::vector<std::string>& overrides,
                       const py::object& controller);

// The trace's columns as (name, unit, role) and its rows as one C-ordered float64 array that
// owns the buffer (the sink is emptied).
py::tuple TraceArrays(ArrayTraceSink& trace);

// Rows a run of `run` sends to its trace (for the sink's reservation).
long TraceRows(const PreparedRun& run);

}  // namespace ppcbed::python
