// Closed-loop stepping rate of ppcbed against bare mj_step of the same model and integrator,
// measured in one run, per shipped model, each with its sappc scenario (control every physics
// step). Bare stepping is MuJoCo's testspeed loop, replaying the closed loop's own motion: an
// untimed run records the command of every update, and the bare loop sets ctrl and
// qfrc_applied (the disturbance) from arrays before each mj_step. The cost of mj_step depends
// on the motion (friction sticks or slips, a limit is hit or not, the solver iterates more or
// less), so a constant ctrl would time other physics than the loop's. The replay is checked to
// end in the closed loop's state bit for bit ("replayed" in the last column). Between bare and
// closed loop, where the time goes: the plant adapter alone (Advance with the same commands),
// the closed loop without a trace, and with trace.csv written.
//   build/bench/stepping_bench [simulated_seconds [scenario …]]   (default 20 s per trial, all models)
// Each rate is the median of 15 trials; the ratio is the median of each trial's closed loop
// with trace.csv over its bare replay.
// The controller's recursion program is compiled before timing (PPCBED_COMPILE=now unless
// the environment says otherwise: a long sweep reaches the same state by itself; see
// src/tiered_program.h); the last column says how it ran. trace.csv goes to the temp
// folder (TMPDIR): on a disk, the kernel's share of writing it is part of the figure.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "controllers/ppc/ppc_backstepping.h"
#include "math/compile_settings.h"
#include "plant/mujoco_error.h"
#include "run/prepared_run.h"
#include "trace/background_trace_sink.h"
#include "trace/output_layout.h"
#include "trace/trace_writer.h"

namespace {

using Clock = std::chrono::steady_clock;

// A shared machine here runs fast and slow phases of seconds (one rate moves by up to a half
// between them), longer than one variant's trials. So each trial times every variant back to
// back, the ratio is taken within a trial, and the figures are medians over kTrials trials:
// the best of each variant on its own paired a fast bare with a slow loop. The ratio still
// depends on the phase: slow phases slow mj_step more than the loop's own code and flatter
// it by up to 0.05, so compare runs whose bare rate is the machine's fast one.
constexpr int kTrials = 15;

using Setup = std::function<ppcbed::PreparedRun()>;
using Timed = std::function<long(ppcbed::PreparedRun&)>;

// rates[trial][variant], control updates per second, each after `setup` (untimed: loading,
// compiling, binding).
std::vector<std::vector<double>> TrialRates(const Setup& setup, const std::vector<Timed>& variants) {
  std::vector<std::vector<double>> rates(kTrials, std::vector<double>(variants.size()));
  for (auto& trial : rates) {
    for (size_t v = 0; v < variants.size(); ++v) {
      ppcbed::PreparedRun run = setup();
      const auto start = Clock::now();
      const long updates = variants[v](run);
      trial[v] = updates / std::chrono::duration<double>(Clock::now() - start).count();
    }
  }
  return rates;
}

double Median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const size_t mid = values.size() / 2;
  return values.size() % 2 ? values[mid] : 0.5 * (values[mid - 1] + values[mid]);
}

// The median over trials of f(trial's rates).
template <typename F>
double MedianOver(const std::vector<std::vector<double>>& rates, F f) {
  std::vector<double> values;
  for (const auto& trial : rates) values.push_back(f(trial));
  return Median(values);
}

struct Rates {
  double bare, adapter, loop, traced;  // medians
  double ratio;                        // median of each trial's traced / bare
  std::string runner;
  bool replayed;  // the bare replay ended in the closed loop's state
};

// The closed loop's motion as the bare loop replays it: the command of every control update,
// and the disturbance of every physics step.
struct Motion {
  std::vector<double> command, disturbance;
  int steps_per_update = 1, actuator = 0, dof = 0;
  std::vector<double> final_qpos, final_qvel, final_act;  // where the closed loop ended
};

// Keeps the command column of the trace.
class CommandLog final : public ppcbed::TraceSink {
 public:
  explicit CommandLog(std::vector<double>* commands) : commands_(commands) {}
  void Begin(const ppcbed::OutputLayout& columns) override { column_ = columns.Find(ppcbed::OutputRole::kCommand); }
  void Row(const std::vector<double>& values) override { commands_->push_back(values[static_cast<size_t>(column_)]); }

 private:
  std::vector<double>* commands_;
  int column_ = -1;
};

const mjData* DataOf(const ppcbed::PreparedRun& run) {
  return static_cast<const ppcbed::MujocoPlant&>(*run.plant).data();
}

std::vector<double> Copy(const double* values, int count) { return std::vector<double>(values, values + count); }

// One untimed closed-loop run of `run`, as the timed ones run it.
Motion RecordMotion(ppcbed::PreparedRun run) {
  Motion motion;
  CommandLog log(&motion.command);
  run.options.trace_every = 1;  // every update's command
  ppcbed::SimulatePrepared(run, &log);
  const mjModel* m = run.model.get();
  motion.steps_per_update = static_cast<int>(std::lround(run.options.control_period / m->opt.timestep));
  motion.actuator = mj_name2id(m, mjOBJ_ACTUATOR, run.scenario.plant.actuator.c_str());
  motion.dof = m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, run.scenario.plant.joint.c_str())];
  const ppcbed::Signal disturbance(run.scenario.disturbance);
  for (size_t k = 0; k < motion.command.size(); ++k) {
    const double t0 = static_cast<double>(k) * run.options.control_period;
    for (int j = 0; j < motion.steps_per_update; ++j) {  // the times MujocoPlant::Advance uses
      motion.disturbance.push_back(disturbance.Value(t0 + j * m->opt.timestep));
    }
  }
  const mjData* d = DataOf(run);
  motion.final_qpos = Copy(d->qpos, m->nq);
  motion.final_qvel = Copy(d->qvel, m->nv);
  motion.final_act = Copy(d->act, m->na);
  return motion;
}

bool EndsAt(const mjModel* m, const mjData* d, const Motion& motion) {
  return Copy(d->qpos, m->nq) == motion.final_qpos && Copy(d->qvel, m->nv) == motion.final_qvel &&
         Copy(d->act, m->na) == motion.final_act;
}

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
  const Motion motion = RecordMotion(setup());
  bool replayed = true;
  const Timed bare = [&](ppcbed::PreparedRun& run) {
    mjData* data = const_cast<mjData*>(DataOf(run));
    const long steps = static_cast<long>(motion.disturbance.size());
    for (long i = 0; i < steps; ++i) {
      data->ctrl[motion.actuator] = motion.command[static_cast<size_t>(i / motion.steps_per_update)];
      data->qfrc_applied[motion.dof] = motion.disturbance[static_cast<size_t>(i)];
      mj_step(run.model.get(), data);
    }
    replayed = replayed && EndsAt(run.model.get(), data, motion);
    return steps / motion.steps_per_update;  // in control updates, as the other variants count
  };
  const Timed adapter = [&](ppcbed::PreparedRun& run) {
    const long updates = static_cast<long>(motion.command.size());
    for (long k = 0; k < updates; ++k) {
      run.plant->Advance(static_cast<double>(k) * run.options.control_period, motion.command[static_cast<size_t>(k)]);
    }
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
  const auto r = TrialRates(setup, {bare, adapter, loop, traced});
  const auto column = [&](size_t v) { return MedianOver(r, [v](const std::vector<double>& t) { return t[v]; }); };
  const double ratio = MedianOver(r, [](const std::vector<double>& t) { return t[3] / t[0]; });
  return {column(0), column(1), column(2), column(3), ratio, RunnerOf(setup()), replayed};
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 20.0;
  ppcbed::CompileSettings compile = ppcbed::CompileSettingsFromEnvironment();
  if (std::getenv("PPCBED_COMPILE") == nullptr) compile.mode = ppcbed::CompileSettings::Mode::kNow;
  ppcbed::SetCompileSettings(compile);
  ppcbed::MujocoWarningRecorder recorder;
  const std::string trace_path = (std::filesystem::temp_directory_path() / "ppcbed_stepping_bench_trace.csv").string();
  std::vector<std::string> scenarios = {"paper/e3_sappc", "pendulum/swing_sappc", "msd_lag/e3_sappc",
                                        "msd_friction/e3_sappc", "flexible_joint/track_sappc"};
  if (argc > 2) scenarios.assign(argv + 2, argv + argc);
  std::printf("control updates per second (one physics step each in the shipped scenarios), medians of %d trials of %g "
              "simulated s; ratio = median of each trial's closed loop with trace / bare\n", kTrials, seconds);
  std::printf("%-28s %12s %12s %12s %12s %7s  %-9s %s\n", "scenario", "bare", "adapter", "loop", "loop+trace", "ratio",
              "recursion", "bare motion");
  for (const std::string& name : scenarios) {
    const Rates r = Measure(std::string(PPCBED_SOURCE_DIR) + "/scenarios/" + name + ".yaml", seconds, trace_path);
    std::printf("%-28s %12.0f %12.0f %12.0f %12.0f %7.3f  %-9s %s\n", name.c_str(), r.bare, r.adapter, r.loop, r.traced,
                r.ratio, r.runner.c_str(), r.replayed ? "replayed" : "DIFFERENT (ratio not comparable)");
  }
  std::filesystem::remove(trace_path);
  return 0;
}
