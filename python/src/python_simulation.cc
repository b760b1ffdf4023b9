// ppcbed.Simulation: the sampled loop stepped from Python, one control period per step, with the
// scenario's controller, a Python controller, or commands from Python alone.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <chrono>
#include <memory>
#include <optional>

#include "base/input_error.h"
#include "bindings.h"
#include "loop/controller_failure.h"
#include "loop/sampled_loop.h"
#include "python_runs.h"
#include "run/summary_json.h"

namespace ppcbed::python {
namespace {

class Simulation {
 public:
  Simulation(const std::string& scenario, const std::vector<std::string>& overrides, const py::object& controller)
      : run_(PrepareFor(scenario, overrides, controller)), trace_(TraceRows(run_)) {
    if (run_.ode_plant != nullptr && run_.scenario.ode->continuous) {
      throw InputError(scenario + ": ode.continuous: true runs the continuous-time loop, which has no control "
                                  "periods to step; ppcbed.run runs it, or set ode.continuous=false to step it");
    }
    loop_ = std::make_unique<SampledLoop>(*run_.plant, *run_.controller, run_.options, &trace_);
    start_ = std::chrono::steady_clock::now();
  }

  py::array_t<double> Reset(std::optional<int> seed) {
    loop_->Reset(seed);
    summary_.reset();
    raised_ = false;
    last_v_ = NAN;
    start_ = std::chrono::steady_clock::now();
    return Observation();
  }

  // Throws ControllerError when the controller raised in this step.
  py::array_t<double> Step(std::optional<double> u) {
    if (summary_) throw InputError("Simulation.step: the episode was finished; reset() starts another");
    if (u) {
      loop_->Step(*u);
    } else {
      loop_->Step();
    }
    last_v_ = u ? *u : loop_->output().v;
    if (loop_->status() == RunStatus::kControllerError && !raised_) {
      raised_ = true;  // once: the episode has ended, finish() still gives its summary
      throw ControllerFailure(loop_->end_reason());
    }
    return Observation();
  }

  py::dict Finish() {
    if (!summary_) {
      const RunMetrics metrics = loop_->Finish();
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
      summary_ = SummaryJson(run_, metrics, wall);
    }
    return py::module_::import("json").attr("loads")(*summary_);
  }

  // The measured state the next update sees.
  py::array_t<double> Observation() const {
    const Eigen::VectorXd& x = loop_->measured_state();
    return py::array_t<double>(x.size(), x.data());
  }
  py::array_t<double> Reference() const {
    const SignalSample r = loop_->reference();
    return py::array_t<double>(static_cast<py::ssize_t>(run_.plant->order()), r.value.data());
  }
  // The last update's command v, applied input u (saturated) and whether |v| > ū.
  py::tuple LastInput() const {
    return py::make_tuple(last_v_, run_.plant->applied_input());
  }
  double Rho(double t) const { return run_.options.spec.Active() ? run_.options.spec.Rho(t) : NAN; }
  py::object Trace() {
    ArrayTraceSink copy = trace_;
    return copy.rows() > 0 ? py::object(TraceArrays(copy)) : py::object(py::none());
  }

  SampledLoop& loop() { return *loop_; }
  const PreparedRun& run() const { return run_; }

 private:
  PreparedRun run_;
  ArrayTraceSink trace_;
  std::unique_ptr<SampledLoop> loop_;
  std::chrono::steady_clock::time_point start_;
  std::optional<std::string> summary_;
  bool raised_ = false;
  double last_v_ = NAN;
};

}  // namespace

void BindSimulation(py::module_& m) {
  py::class_<Simulation>(m, "Simulation")
      .def(py::init<const std::string&, const std::vector<std::string>&, const py::object&>(), py::arg("scenario"),
           py::arg("overrides"), py::arg("controller"))
      .def("reset", &Simulation::Reset, py::arg("seed") = py::none())
      .def("step", &Simulation::Step, py::arg("u") = py::none())
      .def("finish", &Simulation::Finish)
      .def("observation", &Simulation::Observation)
      .def("reference", &Simulation::Reference)
      .def("last_input", &Simulation::LastInput)
      .def("rho", &Simulation::Rho, py::arg("t"))
      .def("trace", &Simulation::Trace)
      .def_property_readonly("state", [](Simulation& s) { return Eigen::VectorXd(s.loop().state()); })
      .def_property_readonly("controller_state", [](Simulation& s) { return Eigen::VectorXd(s.loop().controller_state()); })
      .def_property_readonly("time", [](Simulation& s) { return s.loop().time(); })
      .def_property_readonly("done", [](Simulation& s) { return s.loop().done(); })
      .def_property_readonly("update", [](Simulation& s) { return s.loop().update(); })
      .def_property_readonly("updates", [](Simulation& s) { return s.loop().updates(); })
      .def_property_readonly("period", [](Simulation& s) { return s.loop().period(); })
      .def_property_readonly("input_limit", [](Simulation& s) { return s.run().plant->input_limit(); })
      .def_property_readonly("order", [](Simulation& s) { return s.run().plant->order(); })
      .def_property_readonly("controller_name", [](Simulation& s) { return s.run().controller_name; })
      .def_property_readonly("resolved_yaml", [](Simulation& s) { return s.run().resolved_yaml; });
}

}  // namespace ppcbed::python
