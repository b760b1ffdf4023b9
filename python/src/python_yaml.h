// YAML values as Python objects and back: a scenario's `controller:` keys handed to a Python
// controller's constructor, and the `set=` and `grid=` values of a Python call written as the
// command line's "key=value" overrides.
#pragma once

#include <pybind11/pybind11.h>
#include <yaml-cpp/yaml.h>

#include <string>

namespace ppcbed::python {

namespace py = pybind11;

// A scalar as bool, int, float (YAML's .inf and .nan included) or str; a sequence as a list; a
// mapping as a dict.
py::object FromYaml(const YAML::Node& node);

// A Python value as the YAML text of an override value: numbers exactly (shortest round trip),
// bools as true/false, sequences and dicts in flow style; a str as it is (it is YAML already).
std::string OverrideValue(const py::handle value);

}  // namespace ppcbed::python
