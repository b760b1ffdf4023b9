// ppcbed._ppcbed: the library's calls for the Python package (python/ppcbed/).
#include <pybind11/pybind11.h>

#include "bindings.h"

PYBIND11_MODULE(_ppcbed, m) {
  m.doc() = "ppcbed's C++ library, for the Python package ppcbed (use that package, not this module)";
  ppcbed::python::BindErrors(m);
  ppcbed::python::BindControllers(m);
  ppcbed::python::BindRuns(m);
  ppcbed::python::BindSimulation(m);
  ppcbed::python::BindStudies(m);
  ppcbed::python::BindBench(m);
}
