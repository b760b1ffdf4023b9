// Closed-loop stepping rate of ppcbed against bare mj_step of the same model and integrator,
// measured in one run, per shipped model, each with its sappc scenario (control every physics
// step). Bare stepping is MuJoCo's testspeed loop: mj_step with a constant control. Between
// the two, where the time goes: the plant adapter alone (Advance with a constant command), the
// closed loop without a trace, and with trace.csv written.
//   build/bench/stepping_bench [simulated_seconds [scenario …]]   (default 20 s per trial, all models)
// Each rate is the best of 5 trials; the ratio is the closed loop with trace.csv over bare.
// The controller's recursion program is compiled before timing (PPCBED_COMPILE=now unless
// the environment says otherwise: a long sweep reaches the same state by itself; see
// src/tiered_program.h); the last column says how it ran. trace.csv goes to the temp
// folder (TMPDIR): on a disk, the kernel's share of writing it is part of the figure.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "background_trace_sink.h"
#include "ppc/ppc_backstepping.h"
#include "mujoco_error.h"
#include "prepared_run.h"
#include "trace_writer.h"

namespace {

using Clock = std::chrono::steady_clock;

using Setup = std::function<ppcbed::PreparedRun()>;
using Timed = std::function<long(ppcbed::PreparedRun&)>;

// Steps per second of each of `variants` after `setup` (untimed: loading, compiling,
// binding), best of 5 trials; the trials interleave the variants, so that a noisy neighbour
// slows them alike.
std::vector<double> BestRates(const Setup& setup, const std::vector<Timed>& variants) {
  std::vector<double> best(variants.size(), 0.0);
  for (int trial = 0; trial < 5; ++trial) {
    for (size_t v = 0; v < variants.size(); ++v) {
      ppcbed::PreparedRun run = setup();
      const auto start = Clock::now();
      const long steps = variants[v](run);
      best[v] = std::max(best[v], steps / std::chrono::duration<double>(Clock::now() - start).count());
    }
  }
  return best;
}

struct Rates {
  double bare, adapter, loop, traced;
  std::string runner;
};

// How the sappc recursion of `run` ran (n ≥ 2: its program; n = 1: the duals).
std::string RunnerOf(const ppcbed::PreparedRun& run) {
  const auto* ppc = dynamic_cast<const ppcbed::ppc::PpcBackstepping*>(run.controller.get());
  if (ppc == nullptr || ppc->recursion().order() < 2) return "duals";
  const std::string runner = ppc->recursion().program().runner();
  return runner.substr(0, runner.find(' '));
}

Rates Measure(const std::string& scenario, double seconds, const std::string& trace_path) {
  const std::vector<std::string> sets = {"duration=" + std::to_string(seconds)};
  const Setup setup = [&] {
    // The last trial's trace is deleted here, untimed: a run writes into a fresh folder.
    std::filesystem::remove(trace_path);
    ppcbed::PreparedRun run = ppcbed::PrepareRun(scenario, sets);
    run.plant->Reset(run.options.x0);
    return run;
  };
  const Timed bare = [&](ppcbed::PreparedRun& run) {
    const long steps = std::lround(seconds / run.model->opt.timestep);
    mjData* data = const_cast<mjData*>(static_cast<ppcbed::MujocoPlant&>(*run.plant).data());
    for (long k = 0; k < steps; ++k) {
      data->ctrl[0] = 0.5;
      mj_step(run.model.get(), data);
    }
    return steps;
  };
  const Timed adapter = [&](ppcbed::PreparedRun& run) {
    const long updates = std::lround(seconds / run.options.control_period);
    for (long k = 0; k < updates; ++k) run.plant->Advance(static_cast<double>(k) * run.options.control_period, 0.5);
    return updates;
  };
  const Timed loop = [&](ppcbed::PreparedRun& run) { return ppcbed::SimulatePrepared(run, nullptr).control_updates; };
  const Timed traced = [&](ppcbed::PreparedRun& run) {
    ppcbed::CsvTraceWriter csv(trace_path);
    ppcbed::BackgroundTraceSink trace(&csv);  // as `ppcbed run` writes it (run_folder.h)
    const long updates = ppcbed::SimulatePrepared(run, &trace).control_updates;
    trace.Finish();
    csv.Close();
    return updates;
  };
  const std::vector<double> r = BestRates(setup, {bare, adapter, loop, traced});
  return {r[0], r[1], r[2], r[3], RunnerOf(setup())};
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 20.0;
  setenv("PPCBED_COMPILE", "now", 0);
  ppcbed::MujocoWarningRecorder recorder;
  const std::string trace_path = (std::filesystem::temp_directory_path() / "ppcbed_stepping_bench_trace.csv").string();
  std::vector<std::string> scenarios = {"paper/e3_sappc", "pendulum/swing_sappc", "msd_lag/e3_sappc",
                                        "msd_friction/e3_sappc", "flexible_joint/track_sappc"};
  if (argc > 2) scenarios.assign(argv + 2, argv + argc);
  std::printf("steps per second, best of 5 trials of %g simulated s; ratio = closed loop with trace / bare\n", seconds);
  std::printf("%-28s %12s %12s %12s %12s %7s  %s\n", "scenario", "bare", "adapter", "loop", "loop+trace", "ratio",
              "recursion");
  for (const std::string& name : scenarios) {
    const Rates r = Measure(std::string(PPCBED_SOURCE_DIR) + "/scenarios/" + name + ".yaml", seconds, trace_path);
    std::printf("%-28s %12.0f %12.0f %12.0f %12.0f %7.3f  %s\n", name.c_str(), r.bare, r.adapter, r.loop, r.traced,
                r.traced / r.bare, r.runner.c_str());
  }
  std::filesystem::remove(trace_path);
  return 0;
}
