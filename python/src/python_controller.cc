#include "python_controller.h"

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>

#include "base/input_error.h"
#include "base/number_format.h"
#include "bindings.h"
#include "config/yaml_section.h"
#include "loop/controller_failure.h"
#include "python_roles.h"
#include "python_yaml.h"

namespace ppcbed::python {
namespace {

// A role a controller may declare for a signal (the loop's own columns have the others).
OutputRole SignalRole(const std::string& role, const std::string& where) {
  const std::optional<OutputRole> named = RoleNamed(role);
  const bool declarable = named && (*named == OutputRole::kPlain || *named == OutputRole::kFunnel ||
                                    *named == OutputRole::kFunnelIndex || *named == OutputRole::kDecayRate);
  if (!declarable) throw InputError(where + ": role '" + role + "' is not one of plain, funnel, funnel_index, decay_rate");
  return *named;
}

// `states` or `signals` of a Python controller: entries "name", (name, unit) or (name, unit, role).
OutputLayout Declared(const py::object& impl, const char* attribute, const std::string& controller) {
  OutputLayout layout;
  if (!py::hasattr(impl, attribute)) return layout;
  const std::string where = "controller '" + controller + "': " + attribute;
  for (const py::handle entry : py::iter(impl.attr(attribute))) {
    std::vector<std::string> parts;
    if (py::isinstance<py::str>(entry)) {
      parts = {entry.cast<std::string>()};
    } else {
      for (const py::handle part : py::iter(entry)) parts.push_back(py::str(part).cast<std::string>());
    }
    if (parts.empty() || parts.size() > 3 || parts[0].empty()) {
      throw InputError(where + ": each entry is a name, (name, unit) or (name, unit, role)");
    }
    const std::string unit = parts.size() > 1 ? parts[1] : "-";
    const OutputRole role = parts.size() > 2 ? SignalRole(parts[2], where) : OutputRole::kPlain;
    try {
      if (role == OutputRole::kPlain) {
        layout.Add(parts[0], unit);
      } else {
        if (parts[0] != RoleColumn(role)) {
          throw InputError(where + ": a " + parts[2] + " signal is written '" + RoleColumn(role) + "' in the trace, not '" +
                           parts[0] + "'");
        }
        layout.Add(role, unit);
      }
    } catch (const std::logic_error& repeated) {
      throw InputError(where + ": " + repeated.what());
    }
  }
  return layout;
}

std::string NameOf(const py::object& impl) {
  if (py::hasattr(impl, "name")) return py::str(impl.attr("name")).cast<std::string>();
  return py::str(py::type::of(impl).attr("__name__")).cast<std::string>();
}

py::array_t<double> Array(const double* data, long size) { return py::array_t<double>(size, data); }

py::object ContextObject(const ControlContext& c) {
  return py::cast(PythonContext{c.t, Array(c.x.data(), c.x.size()),
                                Array(c.reference.value.data(), static_cast<long>(c.reference.value.size())),
                                c.input_limit});
}

// A returned sequence of exactly `size` numbers, or why not.
void ReadInto(const py::handle values, long size, const char* what, Eigen::VectorXd* out, std::string* problem) {
  if (values.is_none()) {
    if (size != 0) *problem = std::string("returned None for its ") + what + " (" + std::to_string(size) + " declared)";
    return;
  }
  const auto array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(values);
  if (!array || array.ndim() > 1 || array.size() != size) {
    *problem = std::string("returned ") + (array ? std::to_string(array.size()) : "a non-numeric") + " " + what +
               " for " + std::to_string(size) + " declared";
    return;
  }
  for (long i = 0; i < size; ++i) (*out)[i] = array.data()[i];
}

}  // namespace

std::shared_ptr<py::object> ShareObject(py::object object) {
  return std::shared_ptr<py::object>(new py::object(std::move(object)), [](py::object* o) {
    if (!Py_IsInitialized()) return;  // after the interpreter ended (a registration at exit): nothing to release
    py::gil_scoped_acquire gil;
    delete o;
  });
}

PythonController::PythonController(py::object impl) : name_(NameOf(impl)) {
  for (const char* method : {"initial_state", "evaluate"}) {
    if (!py::hasattr(impl, method)) throw InputError("controller '" + name_ + "' has no method " + method);
  }
  states_ = Declared(impl, "states", name_);
  signals_ = Declared(impl, "signals", name_);
  funnel_ = signals_.Find(OutputRole::kFunnel);
  impl_ = ShareObject(std::move(impl));
}

void PythonController::Raised(py::error_already_set& error, const char* method, double t) const {
  std::string where;
  const py::object tb = error.trace();
  if (!tb.is_none()) {
    const py::list frames = py::module_::import("traceback").attr("extract_tb")(tb);
    if (!frames.empty()) {
      const py::object last = frames[frames.size() - 1];
      where = " (" + py::str(last.attr("filename")).cast<std::string>() + ":" +
              py::str(last.attr("lineno")).cast<std::string>() + " in " + py::str(last.attr("name")).cast<std::string>() +
              ")";
    }
  }
  const std::string type = py::str(error.type().attr("__name__")).cast<std::string>();
  throw ControllerFailure("controller '" + name_ + "' raised " + type + " in " + method + " at t = " + FormatDouble(t) +
                          " s: " + py::str(error.value()).cast<std::string>() + where);
}

Eigen::VectorXd PythonController::InitialState(const ControlContext& context) const {
  py::gil_scoped_acquire gil;
  Eigen::VectorXd s(states_.size());
  try {
    std::string problem;
    ReadInto(impl_->attr("initial_state")(ContextObject(context)), s.size(), "state entries", &s, &problem);
    if (!problem.empty()) throw ControllerFailure("controller '" + name_ + "': initial_state " + problem);
  } catch (py::error_already_set& error) {
    Raised(error, "initial_state", context.t);
  }
  return s;
}

void PythonController::Evaluate(const ControlContext& context, const Eigen::VectorXd& state,
                                ControlOutput* output) const {
  py::gil_scoped_acquire gil;
  std::string problem;
  try {
    const py::object result = impl_->attr("evaluate")(ContextObject(context), Array(state.data(), state.size()));
    const py::tuple parts = py::reinterpret_borrow<py::object>(result).cast<py::tuple>();
    if (parts.size() != 3) {
      problem = "returned " + std::to_string(parts.size()) + " values; evaluate returns (v, state_dot, signals)";
    } else {
      output->v = parts[0].cast<double>();
      ReadInto(parts[1], states_.size(), "state derivatives", &output->state_dot, &problem);
      if (problem.empty()) ReadInto(parts[2], signals_.size(), "signals", &output->signals, &problem);
    }
  } catch (py::error_already_set& error) {
    Raised(error, "evaluate", context.t);
  } catch (const py::cast_error&) {
    problem = "returned something that is not (v, state_dot, signals) with a number v";
  }
  if (!problem.empty()) {
    throw ControllerFailure("controller '" + name_ + "': evaluate at t = " + FormatDouble(context.t) + " s " + problem);
  }
  if (funnel_ >= 0) {
    const double e = context.x[0] - context.reference.value[0];
    output->funnel_violated = !(std::abs(e) < output->signals[funnel_]);
  }
}

ControllerEntry PythonControllerEntry(const std::string& name, py::object factory, std::vector<std::string> keys,
                                      const std::string& summary) {
  ControllerEntry entry;
  entry.name = name;
  entry.summary = summary;
  entry.keys = keys;
  const std::shared_ptr<py::object> shared = ShareObject(std::move(factory));
  entry.make = [shared, keys, name](YamlSection& params, int /*plant_order*/) -> std::unique_ptr<Controller> {
    py::gil_scoped_acquire gil;
    py::dict kwargs;
    for (const auto& key : keys) {
      if (key == "name") continue;
      if (std::optional<YAML::Node> value = params.Node(key)) kwargs[py::str(key)] = FromYaml(*value);
    }
    try {
      return std::make_unique<PythonController>((*shared)(**kwargs));
    } catch (py::error_already_set& error) {
      throw InputError(params.Where("name") + ": controller '" + name + "' could not be made: " +
                       py::str(error.value()).cast<std::string>());
    }
  };
  return entry;
}

void BindControllers(py::module_& m) {
  py::class_<PythonContext>(m, "ControlContext", "What a controller sees at one control update.")
      .def_readonly("t", &PythonContext::t, "time [s]")
      .def_readonly("x", &PythonContext::x, "the plant state x1..xn as measured")
      .def_readonly("reference", &PythonContext::reference, "y_d and its derivatives")
      .def_readonly("input_limit", &PythonContext::input_limit, "the actuator's limit ū")
      .def_property_readonly("y_d", [](const PythonContext& c) { return c.reference.at(0); })
      .def_property_readonly("e", [](const PythonContext& c) { return c.x.at(0) - c.reference.at(0); });
  m.def(
      "register_controller",
      [](const std::string& name, py::object factory, std::vector<std::string> keys, const std::string& summary) {
        RegisterController(PythonControllerEntry(name, std::move(factory), std::move(keys), summary));
      },
      py::arg("name"), py::arg("factory"), py::arg("keys"), py::arg("summary"));
  m.def("unregister_controller", &UnregisterController, py::arg("name"));
  m.def("controller_names", [] {
    std::vector<std::string> names;
    for (const auto& entry : ControllerRegistry()) names.push_back(entry.name);
    return names;
  });
  m.def("check_controller", [](py::object impl) { return PythonController(std::move(impl)).name(); });
}

}  // namespace ppcbed::python
