#include "study/paper/paper_runner.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "base/input_error.h"
#include "base/io_error.h"
#include "run/prepared_run.h"
#include "run/run_folder.h"

namespace ppcbed {
namespace fs = std::filesystem;

namespace {

constexpr const char* kPaperRunList = ".ppcbed-paper-runs";

std::set<std::string> ListedPaperRuns(const fs::path& runs) {
  std::set<std::string> listed;
  std::ifstream in(runs / kPaperRunList);
  for (std::string id; std::getline(in, id);) {
    if (!id.empty() && id.find('/') == std::string::npos && id != "." && id != "..") listed.insert(id);
  }
  return listed;
}

void ListPaperRun(const fs::path& runs, const std::string& id) {
  std::ofstream out(runs / kPaperRunList, std::ios::app);
  out << id << "\n";
  if (!out.flush()) throw IoError("cannot write '" + (runs / kPaperRunList).string() + "'");
}

// Overrides that select an engine for a scenario written for either.
std::vector<std::string> EngineSets(const std::string& engine) {
  if (engine == "mujoco") return {"engine=mujoco"};
  if (engine == "ode") return {"engine=ode", "ode.continuous=false"};
  // CVODE (BDF): near the funnel's edge the continuous loop turns stiff (E2 baseline from 5.42 m).
  return {"engine=ode", "ode.continuous=true", "ode.integrator=cvode"};
}

// The node at a dotted key, without inserting anything (const operator[]).
YAML::Node Lookup(const YAML::Node& node, const std::string& dotted_key) {
  if (!node.IsMap()) return YAML::Node();
  const size_t dot = dotted_key.find('.');
  const YAML::Node child = node[dotted_key.substr(0, dot)];
  if (!child) return YAML::Node();
  return dot == std::string::npos ? child : Lookup(child, dotted_key.substr(dot + 1));
}

}  // namespace

double PaperRun::Number(const std::string& dotted_key) const {
  const YAML::Node node = Lookup(resolved, dotted_key);
  if (!node.IsScalar()) return NAN;
  try {
    return node.as<double>();
  } catch (const YAML::Exception&) {
    return NAN;
  }
}

std::string PaperRun::Text(const std::string& dotted_key) const {
  const YAML::Node node = Lookup(resolved, dotted_key);
  return node.IsScalar() ? node.Scalar() : "";
}

std::string PaperRunner::ScenarioFile(const std::string& experiment, const std::string& controller) const {
  return (fs::path(options_.scenario_dir) / (experiment + "_" + controller + ".yaml")).string();
}

PaperRun PaperRunner::Run(const std::string& experiment, const std::string& controller, const std::string& engine,
                          double x0, const std::vector<std::string>& variant_sets, const std::string& variant) {
  std::vector<std::string> sets = EngineSets(engine);
  sets.push_back("initial.x1=" + FormatDouble(x0));
  sets.insert(sets.end(), variant_sets.begin(), variant_sets.end());
  PreparedRun run = PrepareRun(ScenarioFile(experiment, controller), sets);
  const std::string x0_text = experiment == "e1" || experiment == "e2" ? FormatDouble(x0) : "";
  PaperRun r{PaperRunId(experiment, controller, engine, x0_text, variant), experiment, controller, engine, x0, {}, 0, {}};
  const std::string dir = RunFolder(r.id);
  ListPaperRun(fs::path(options_.out_dir) / "runs", r.id);
  PrepareOutputFolder(dir, true);
  if (stop_ != nullptr && stop_->load()) throw PaperInterrupted{};
  r.metrics = ExecuteRun(run, dir, stop_).metrics;
  if (r.metrics.status == RunStatus::kInterrupted) throw PaperInterrupted{};
  r.input_limit = run.plant->input_limit();
  r.resolved = YAML::Load(run.resolved_yaml);
  return r;
}

std::string PaperRunner::RunFolder(const std::string& id) const {
  return (fs::path(options_.out_dir) / "runs" / id).string();
}

RunStatus PaperRunner::Survives(const std::string& controller, double x0, const std::vector<std::string>& sets) {
  std::vector<std::string> all = sets;
  all.push_back("initial.x1=" + FormatDouble(x0));
  PreparedRun run = PrepareRun(ScenarioFile("e2", controller), all);
  const RunStatus status = SimulatePrepared(run, nullptr, stop_).status;
  if (status == RunStatus::kInterrupted) throw PaperInterrupted{};
  return status;
}

void ClaimPaperRunsFolder(const std::string& out_dir, bool force) {
  const fs::path runs = fs::path(out_dir) / "runs";
  std::error_code error;
  if (fs::exists(runs, error)) {
    const std::set<std::string> listed = ListedPaperRuns(runs);
    for (const auto& entry : fs::directory_iterator(runs, error)) {
      const std::string name = entry.path().filename().string();
      if (name != kPaperRunList && listed.count(name) == 0) {
        throw InputError("output folder '" + out_dir + "': runs/ holds '" + name +
                         "', which no paper run wrote; ppcbed never removes it: choose another --out or move it away");
      }
    }
    if (!listed.empty() && !force) {
      throw InputError("output folder '" + out_dir + "' holds the runs of an earlier paper (runs/); choose another --out "
                       "or pass --force to replace them (only the runs that paper listed are removed)");
    }
    for (const std::string& id : listed) fs::remove_all(runs / id, error);
    fs::remove(runs / kPaperRunList, error);
  }
  fs::create_directories(runs, error);
  if (error) throw IoError("cannot create '" + runs.string() + "': " + error.message());
}

std::string PaperRunId(const std::string& experiment, const std::string& controller, const std::string& engine,
                       const std::string& x0_text, const std::string& variant) {
  return experiment + "_" + controller + "_" + engine + (x0_text.empty() ? "" : "_x" + x0_text) +
         (variant.empty() ? "" : "_" + variant);
}

const PaperRun& FindPaperRun(const std::vector<PaperRun>& runs, const std::string& id) {
  for (const auto& r : runs) {
    if (r.id == id) return r;
  }
  throw std::logic_error("no paper run " + id);
}

Scan ScanE2(PaperRunner& runner, const std::string& controller, const std::vector<std::string>& sets) {
  Scan scan;
  double first_failure = NAN;
  for (int x = 1; x <= Scan::kScanMax; ++x) {
    const RunStatus status = runner.Survives(controller, x, sets);
    scan.grid.emplace_back(x, status);
    if (status != RunStatus::kOk && std::isnan(first_failure)) first_failure = x;
    if (status == RunStatus::kOk && !std::isnan(first_failure)) scan.monotone = false;
    if (status == RunStatus::kOk && std::isnan(first_failure)) scan.largest_survived = x;
  }
  if (std::isnan(first_failure)) return scan;
  double lo = std::isnan(scan.largest_survived) ? 0.0 : scan.largest_survived, hi = first_failure;
  for (int i = 0; i < Scan::kScanBisections; ++i) {
    const double mid = 0.5 * (lo + hi);
    (runner.Survives(controller, mid, sets) == RunStatus::kOk ? lo : hi) = mid;
  }
  scan.limit = lo;
  return scan;
}

}  // namespace ppcbed
