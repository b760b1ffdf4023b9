// The parts of the module ppcbed._ppcbed, one function each (module.cc calls them in order).
// The package's Python files (python/ppcbed/) are the public API; these are its machinery.
#pragma once

#include <pybind11/pybind11.h>

namespace ppcbed::python {

// ppcbed's errors as Python exceptions, by kind (base/error.h):
//   InputError(ValueError)        a scenario, a value, a file or a folder given (the message
//                                 names the file, line and key); ModelError(InputError) for MJCF
//   IoError(OSError)              a file that could not be read or written
//   RenderError(RuntimeError)     no GL context, no encoder, a video that could not be written
//   ControllerError(RuntimeError) a Python controller raised (python_controller.h)
void BindErrors(pybind11::module_& m);
// ControlContext, the registry of Python controllers (python_controller.h).
void BindControllers(pybind11::module_& m);
// run, prepare (python_runs.h).
void BindRuns(pybind11::module_& m);
// Simulation: the sampled loop stepped from Python.
void BindSimulation(pybind11::module_& m);
// sweep, league, read_suite, with progress and stop.
void BindStudies(pybind11::module_& m);
// bench_bare_mj_step: the baseline of bench/python_bench.py.
void BindBench(pybind11::module_& m);

}  // namespace ppcbed::python
