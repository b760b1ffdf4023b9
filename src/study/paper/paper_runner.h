// The runs of `ppcbed paper`: one experiment × controller × engine from the shipped scenario
// files, into <out>/runs/<id>/, with the facts the report quotes read from the run's resolved
// scenario (never written into the report as literals); and the E2 scan of initial states.
#pragma once

#include <yaml-cpp/yaml.h>

#include <atomic>
#include <string>
#include <vector>

#include "loop/run_metrics.h"
#include "study/paper/paper_options.h"

namespace ppcbed {

struct PaperRun {
  std::string id, experiment, controller, engine;
  double x0 = 0;
  RunMetrics metrics;
  double input_limit = 0;  // ū the plant saturates at
  YAML::Node resolved;     // the run's scenario.resolved.yaml

  // A number of the resolved scenario, e.g. Number("controller.delta"); NaN when absent.
  double Number(const std::string& dotted_key) const;
  // A text of the resolved scenario, e.g. Text("physics.integrator"); "" when absent.
  std::string Text(const std::string& dotted_key) const;
};

// Thrown when the stop flag ends the paper between or inside runs.
struct PaperInterrupted {};

class PaperRunner {
 public:
  // `stop` (may be null) ends the paper between or inside runs.
  PaperRunner(const PaperOptions& options, const std::atomic<bool>* stop) : options_(options), stop_(stop) {}
  // engine: mujoco, ode (the sampled loop) or ode-continuous (CVODE). A `variant` (e.g. an
  // ablation) adds the overrides `sets` and names the run <id>_<variant>. Throws PaperInterrupted.
  PaperRun Run(const std::string& experiment, const std::string& controller, const std::string& engine, double x0,
               const std::vector<std::string>& sets = {}, const std::string& variant = "");
  // Status of one E2 run from x1(0) = x0 with overrides `sets` (no files written). Throws
  // PaperInterrupted.
  RunStatus Survives(const std::string& controller, double x0, const std::vector<std::string>& sets = {});

  // The folder a run with `id` is written to.
  std::string RunFolder(const std::string& id) const;

 private:
  std::string ScenarioFile(const std::string& experiment, const std::string& controller) const;
  const PaperOptions& options_;
  const std::atomic<bool>* stop_;
};

// <out>/runs/ holds what a paper wrote and, possibly, the user's own files: the run folders a
// paper made are listed in runs/.ppcbed-paper-runs as they are made, and only those are ever
// removed. Makes runs/ ready for a new paper: refuses (InputError) runs/ holding an earlier
// paper's runs without `force`, and one holding anything no paper listed whatever `force` says.
void ClaimPaperRunsFolder(const std::string& out_dir, bool force);

// The run id: e3_sappc_mujoco, e1_gppc_ode_x0.5, …
std::string PaperRunId(const std::string& experiment, const std::string& controller, const std::string& engine,
                       const std::string& x0_text, const std::string& variant = "");
const PaperRun& FindPaperRun(const std::vector<PaperRun>& runs, const std::string& id);

// E2: x1(0) on a grid 1, 2, …, kScanMax m (x2(0) as the scenario says), then bisection in
// kScanBisections steps inside the first failing step.
struct Scan {
  static constexpr int kScanMax = 20, kScanBisections = 8;
  std::vector<std::pair<double, RunStatus>> grid;
  double largest_survived = NAN;  // on the grid, below the first failure
  double limit = NAN;             // bisection between it and the first failure
  bool monotone = true;           // no survival above the first failure on the grid
};
Scan ScanE2(PaperRunner& runner, const std::string& controller, const std::vector<std::string>& sets = {});

}  // namespace ppcbed
