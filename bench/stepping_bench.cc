// Closed-loop stepping rate of ppcbed against bare mj_step of the same model and integrator,
// measured in one run: MSD (models/msd.xml, RK4, 1 ms), sappc, control every step, trace.csv
// written. Bare stepping is MuJoCo's testspeed loop: mj_step with a constant control.
//   build/bench/stepping_bench [simulated_seconds]   (default 20 s = 20000 steps per trial)
// Each rate is the best of 5 trials.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "trace_writer.h"
#include "mujoco_error.h"
#include "prepared_run.h"

namespace {

using Clock = std::chrono::steady_clock;

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 20.0;
  ppcbed::MujocoWarningRecorder recorder;
  const std::string scenario = std::string(PPCBED_SOURCE_DIR) + "/scenarios/paper/e3_sappc.yaml";
  const std::string duration = "duration=" + std::to_string(seconds);
  const std::string trace_path = (std::filesystem::temp_directory_path() / "ppcbed_stepping_bench_trace.csv").string();

  double bare_best = 0, loop_best = 0;
  long steps = 0;
  for (int trial = 0; trial < 5; ++trial) {
    ppcbed::PreparedRun run = ppcbed::PrepareRun(scenario, {duration});
    steps = std::lround(seconds / run.model->opt.timestep);
    ppcbed::DataPtr data = ppcbed::MakeData(run.model.get());
    data->qpos[0] = 0.6;
    auto start = Clock::now();
    for (long k = 0; k < steps; ++k) {
      data->ctrl[0] = 5.0;
      mj_step(run.model.get(), data.get());
    }
    bare_best = std::max(bare_best, steps / std::chrono::duration<double>(Clock::now() - start).count());

    ppcbed::CsvTraceWriter trace(trace_path);
    start = Clock::now();
    const ppcbed::RunMetrics m = ppcbed::SimulatePrepared(run, &trace);
    trace.Close();
    loop_best = std::max(loop_best, m.control_updates / std::chrono::duration<double>(Clock::now() - start).count());
  }
  std::filesystem::remove(trace_path);
  std::printf("%-52s %14s\n", "loop", "steps/s");
  std::printf("%-52s %14.0f\n", "bare mj_step (msd.xml, RK4 1 ms)", bare_best);
  std::printf("%-52s %14.0f\n", "ppcbed: sappc every step, trace.csv written", loop_best);
  std::printf("ratio ppcbed / bare: %.3f (%ld steps per trial)\n", loop_best / bare_best, steps);
  return 0;
}
