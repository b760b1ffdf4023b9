// What bench/python_bench.py compares the Python stepper with, in the same process: bare mj_step
// of the scenario's own compiled model over the same physics steps (the command held at 0).
#include <mujoco/mujoco.h>

#include <chrono>
#include <cmath>

#include "base/input_error.h"
#include "bindings.h"
#include "plant/mujoco_handles.h"
#include "python_runs.h"

namespace ppcbed::python {

void BindBench(py::module_& m) {
  m.def(
      "bench_bare_mj_step",
      [](const std::string& scenario, const std::vector<std::string>& overrides, long updates) {
        const PreparedRun run = PrepareFor(scenario, overrides, py::none());
        if (!run.model) throw InputError(scenario + ": bare mj_step needs engine mujoco");
        const mjModel* model = run.model.get();
        const long steps = updates * std::lround(run.options.control_period / model->opt.timestep);
        DataPtr data = MakeData(model);
        double seconds = 0;
        {
          py::gil_scoped_release release;
          const auto start = std::chrono::steady_clock::now();
          for (long i = 0; i < steps; ++i) mj_step(model, data.get());
          seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        }
        return py::make_tuple(steps, seconds);
      },
      py::arg("scenario"), py::arg("overrides"), py::arg("updates"));
}

}  // namespace ppcbed::python
