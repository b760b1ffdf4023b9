// A controller written in Python, run by the library's loops as a built-in one. The Python
// object follows the C++ contract (loop/controller.h):
//   name: str                                   the label of its runs (default: the class name)
//   states = [("xi", "m"), …]                   internal state entries: name and unit
//   signals = [("s", "-"), ("P", "[x1]", "funnel"), …]   trace signals; a third entry is the
//                                               role: plain | funnel | funnel_index | decay_rate
//   initial_state(ctx) -> sequence              the internal state at t = 0
//   evaluate(ctx, state) -> (v, state_dot, signals)
// with ctx a ControlContext (t, x, reference, input_limit, and e = x1 − y_d for convenience).
// Every call holds the GIL; the object is shared by the runs of a threaded sweep, so evaluate
// must not keep anything on `self` between calls (the state is the caller's, as in C++).
// A Python exception in evaluate becomes a ControllerFailure: the run ends there with status
// controller_error and a reason naming the controller, the time and the exception.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <string>

#include "controllers/registry.h"
#include "loop/controller.h"

namespace ppcbed::python {

namespace py = pybind11;

// A Python object that outlives the GIL's scopes: copied and destroyed from any thread (a
// sweep's workers), its reference released under the GIL.
std::shared_ptr<py::object> ShareObject(py::object object);

class PythonController : public Controller {
 public:
  // Reads the declarations of `impl`. Called with the GIL held. Throws InputError for a
  // declaration that is not as above.
  explicit PythonController(py::object impl);

  std::string name() const override { return name_; }
  Eigen::VectorXd InitialState(const ControlContext& context) const override;
  void Evaluate(const ControlContext& context, const Eigen::VectorXd& state, ControlOutput* output) const override;

 private:
  [[noreturn]] void Raised(py::error_already_set& error, const char* method, double t) const;

  std::shared_ptr<py::object> impl_;
  std::string name_;
  int funnel_ = -1;  // the declared funnel signal, or -1
};

// The context handed to Python; e and y_d are there for convenience.
struct PythonContext {
  double t;
  py::array_t<double> x, reference;
  double input_limit;
};

// A registry entry whose controllers are made by calling `factory` (a class or a function) with
// the scenario's `controller:` keys as keyword arguments (`keys`: the parameters it takes).
ControllerEntry PythonControllerEntry(const std::string& name, py::object factory, std::vector<std::string> keys,
                                      const std::string& summary);

// A controller that commands nothing (v = 0): what a Simulation or an environment runs when every
// command comes from Python (Step(v)), so that no controller's own funnel ends an episode.
class OutsideCommandController : public Controller {
 public:
  std::string name() const override { return "outside"; }
  Eigen::VectorXd InitialState(const ControlContext&) const override { return {}; }
  void Evaluate(const ControlContext&, const Eigen::VectorXd&, ControlOutput* output) const override {
    output->v = 0.0;
  }
};

}  // namespace ppcbed::python
