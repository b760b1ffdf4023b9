#include "paper_command.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "csv_trace.h"
#include "prepared_run.h"
#include "run_outputs.h"

namespace ppcbed {
namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

struct PaperRun {
  std::string id, experiment, controller, engine;
  double x0 = 0;
  RunMetrics metrics;
  double psi_inf = 0;
};

// Overrides that select an engine for a scenario written for either.
std::vector<std::string> EngineSets(const std::string& engine) {
  if (engine == "mujoco") return {"engine=mujoco"};
  if (engine == "ode") return {"engine=ode", "ode.continuous=false"};
  // CVODE (BDF): near the funnel's edge the continuous loop turns stiff (E2 baseline from 5.42 m).
  return {"engine=ode", "ode.continuous=true", "ode.integrator=cvode"};
}

Json Number(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

double FinalSignal(const RunMetrics& m, const std::string& name) {
  for (const auto& [n, v] : m.final_signals) {
    if (n == name) return v;
  }
  return NAN;
}

std::string Fixed(double x, int digits) {
  if (!std::isfinite(x)) return "–";
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", digits, x);
  return buffer;
}

std::string General(double x) {
  if (!std::isfinite(x)) return "–";
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.3g", x);
  return buffer;
}

// The x1 and u columns of a trace.csv.
std::vector<std::vector<double>> ReadColumns(const fs::path& trace, const std::vector<std::string>& names) {
  std::ifstream in(trace);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream hs(line);
  for (std::string cell; std::getline(hs, cell, ',');) header.push_back(cell);
  std::vector<int> index;
  for (const auto& n : names) index.push_back(static_cast<int>(std::find(header.begin(), header.end(), n) - header.begin()));
  std::vector<std::vector<double>> columns(names.size());
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream rs(line);
    for (std::string cell; std::getline(rs, cell, ',');) row.push_back(std::strtod(cell.c_str(), nullptr));
    for (size_t i = 0; i < index.size(); ++i) columns[i].push_back(row[index[i]]);
  }
  return columns;
}

// Thrown when the stop flag ends the paper between or inside runs.
struct PaperInterrupted {};

class PaperRunner {
 public:
  explicit PaperRunner(const PaperOptions& options) : options_(options) {}

  PaperRun Run(const std::string& experiment, const std::string& controller, const std::string& engine,
               std::vector<std::string> sets, double x0, const std::string& id) {
    std::vector<std::string> all = EngineSets(engine);
    all.insert(all.end(), sets.begin(), sets.end());
    all.push_back("initial.x1=" + FormatDouble(x0));
    PreparedRun run = PrepareRun(Scenario(experiment, controller), all);
    const std::string dir = (fs::path(options_.out_dir) / "runs" / id).string();
    PrepareOutputFolder(dir, true);
    if (Stopped()) throw PaperInterrupted{};
    PaperRun r{id, experiment, controller, engine, x0, ExecuteRun(run, dir, options_.stop).metrics, 0};
    if (r.metrics.status == RunStatus::kInterrupted) throw PaperInterrupted{};
    r.psi_inf = run.options.settling_band;
    return r;
  }

  // Status of one E2 run from x1(0) = x0 (no files written).
  RunStatus Survives(const std::string& controller, double x0) {
    PreparedRun run = PrepareRun(Scenario("e2", controller), {"initial.x1=" + FormatDouble(x0)});
    const RunStatus status = SimulatePrepared(run, nullptr, options_.stop).status;
    if (status == RunStatus::kInterrupted) throw PaperInterrupted{};
    return status;
  }

  bool Stopped() const { return options_.stop != nullptr && options_.stop->load(); }

  std::string Scenario(const std::string& experiment, const std::string& controller) const {
    return (fs::path(options_.scenario_dir) / (experiment + "_" + controller + ".yaml")).string();
  }

 private:
  const PaperOptions& options_;
};

struct Scan {
  std::vector<std::pair<double, RunStatus>> grid;
  double largest_survived = NAN;   // on the grid, below the first failure
  double limit = NAN;              // bisection between it and the first failure
  bool monotone = true;            // no survival above the first failure on the grid
};

// E2: x1(0) = 1, 2, …, 20 m (x2(0) = 0), then bisection to 1/256 m inside the first failing step.
Scan ScanE2(PaperRunner& runner, const std::string& controller) {
  Scan scan;
  double first_failure = NAN;
  for (int x = 1; x <= 20; ++x) {
    const RunStatus status = runner.Survives(controller, x);
    scan.grid.emplace_back(x, status);
    if (status != RunStatus::kOk && std::isnan(first_failure)) first_failure = x;
    if (status == RunStatus::kOk && !std::isnan(first_failure)) scan.monotone = false;
    if (status == RunStatus::kOk && std::isnan(first_failure)) scan.largest_survived = x;
  }
  if (std::isnan(first_failure)) return scan;
  double lo = std::isnan(scan.largest_survived) ? 0.0 : scan.largest_survived, hi = first_failure;
  for (int i = 0; i < 8; ++i) {
    const double mid = 0.5 * (lo + hi);
    (runner.Survives(controller, mid) == RunStatus::kOk ? lo : hi) = mid;
  }
  scan.limit = lo;
  return scan;
}

Json RunJson(const PaperRun& r) {
  const RunMetrics& m = r.metrics;
  Json j;
  j["id"] = r.id;
  j["experiment"] = r.experiment;
  j["controller"] = r.controller;
  j["engine"] = r.engine;
  j["x1_0"] = r.x0;
  j["status"] = ToString(m.status);
  j["failure_time"] = m.failure_time ? Json(*m.failure_time) : Json(nullptr);
  j["max_e_over_P"] = Number(m.max_e_over_P);
  j["settling_band"] = m.settling_band;
  j["settling_time"] = m.settling_time ? Json(*m.settling_time) : Json(nullptr);
  j["peak_abs_u"] = m.peak_abs_u;
  j["peak_abs_v"] = Number(m.peak_abs_v);
  j["time_saturated_s"] = m.saturated_fraction * m.end_time;
  j["iae"] = Number(m.iae);
  j["final_delta"] = Number(FinalSignal(m, "delta"));
  return j;
}

std::string RunRow(const PaperRun& r) {
  const RunMetrics& m = r.metrics;
  std::string status = ToString(m.status);
  if (m.failure_time) status += " at " + Fixed(*m.failure_time, 3) + " s";
  return "| " + r.experiment + " | " + r.controller + " | " + r.engine + " | " + General(r.x0) + " | " + status + " | " +
         Fixed(m.max_e_over_P, 3) + " | " + (m.settling_time ? Fixed(*m.settling_time, 3) : "–") + " | " +
         General(m.peak_abs_u) + " | " + Fixed(m.saturated_fraction * m.end_time, 3) + " | " + General(m.iae) + " | " +
         General(FinalSignal(m, "delta")) + " |\n";
}

const PaperRun& Find(const std::vector<PaperRun>& runs, const std::string& id) {
  for (const auto& r : runs) {
    if (r.id == id) return r;
  }
  throw std::logic_error("no paper run " + id);
}

}  // namespace

namespace {

int RunExperiments(const PaperOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path out(options.out_dir);
  for (const char* name : {"paper.md", "paper.json"}) {
    if (fs::exists(out / name) && !options.force) {
      throw std::runtime_error("output folder '" + options.out_dir + "' already holds a paper run (" + name +
                               "); choose another --out or pass --force");
    }
    fs::remove(out / name);  // --force: an interrupted paper must not leave the old one beside new runs
  }
  fs::create_directories(out / "runs");
  PaperRunner runner(options);
  std::vector<PaperRun> runs;
  auto id = [](const std::string& e, const std::string& c, const std::string& engine, const std::string& x) {
    return e + "_" + c + "_" + engine + (x.empty() ? "" : "_x" + x);
  };

  // E1: the paper gives no initial errors; these span 10 to 200 Ψ∞ (odd-symmetric plant).
  const std::vector<double> e1_errors = {0.5, 1, 2, 5, 10};
  for (double e0 : e1_errors) {
    for (const char* c : {"sappc", "gppc"}) {
      for (const char* engine : {"ode", "ode-continuous"}) {
        runs.push_back(runner.Run("e1", c, engine, {}, e0, id("e1", c, engine, FormatDouble(e0))));
      }
    }
  }
  // E2: scan, then the default state and the proposed controller's limit for both.
  const Scan scan_sappc = ScanE2(runner, "sappc"), scan_gppc = ScanE2(runner, "gppc");
  std::vector<double> e2_states = {1.0};
  if (std::isfinite(scan_sappc.limit)) e2_states.push_back(std::floor(scan_sappc.limit * 100) / 100);
  for (double x0 : e2_states) {
    for (const char* c : {"sappc", "gppc"}) {
      for (const char* engine : {"ode", "ode-continuous"}) {
        runs.push_back(runner.Run("e2", c, engine, {}, x0, id("e2", c, engine, FormatDouble(x0))));
      }
    }
  }
  // E3/E4: the MSD on MuJoCo and on the reference engine.
  for (const char* e : {"e3", "e4"}) {
    const double x0 = std::string(e) == "e3" ? 0.6 : -0.6;
    for (const char* c : {"sappc", "gppc"}) {
      for (const char* engine : {"mujoco", "ode", "ode-continuous"}) {
        runs.push_back(runner.Run(e, c, engine, {}, x0, id(e, c, engine, "")));
      }
    }
  }

  // Engines compared on the same sampled loop.
  Json cross = Json::array();
  std::string cross_md = "| experiment | controller | max \\|Δx1\\| [m] | max \\|Δu\\| [N] |\n|---|---|---|---|\n";
  for (const char* e : {"e3", "e4"}) {
    for (const char* c : {"sappc", "gppc"}) {
      const auto a = ReadColumns(out / "runs" / id(e, c, "mujoco", "") / "trace.csv", {"x1", "u"});
      const auto b = ReadColumns(out / "runs" / id(e, c, "ode", "") / "trace.csv", {"x1", "u"});
      double dx = 0, du = 0;
      for (size_t i = 0; i < std::min(a[0].size(), b[0].size()); ++i) {
        dx = std::max(dx, std::abs(a[0][i] - b[0][i]));
        du = std::max(du, std::abs(a[1][i] - b[1][i]));
      }
      cross.push_back({{"experiment", e}, {"controller", c}, {"max_abs_dx1", dx}, {"max_abs_du", du}});
      cross_md += std::string("| ") + e + " | " + c + " | " + General(dx) + " | " + General(du) + " |\n";
    }
  }

  // The claims, as measured here.
  Json claims = Json::array();
  std::string claims_md;
  auto claim = [&](const std::string& name, bool holds, const std::string& evidence) {
    claims.push_back({{"claim", name}, {"holds", holds}, {"evidence", evidence}});
    claims_md += "- **" + name + "** — " + (holds ? "holds" : "does not hold") + ": " + evidence + "\n";
  };
  {
    bool holds = true;
    std::string evidence;
    for (const auto& r : runs) {
      if ((r.experiment == "e3" || r.experiment == "e4") && r.controller == "sappc") {
        const bool ok = r.metrics.status == RunStatus::kOk && r.metrics.max_e_over_P < 1 && r.metrics.peak_abs_u <= 20;
        holds = holds && ok;
        evidence += r.id + " max|e|/P " + Fixed(r.metrics.max_e_over_P, 3) + "; ";
      }
    }
    claim("Theorem 3 (E3/E4): |e| < P, bounded signals, |u| ≤ ū", holds, evidence);
  }
  {
    bool holds = true;
    std::string evidence;
    for (const auto& r : runs) {
      if (r.controller != "sappc" || r.metrics.status != RunStatus::kOk) continue;
      const double d = FinalSignal(r.metrics, "delta");
      holds = holds && d > 0 && std::isfinite(d);
    }
    evidence = "final δ > 0 and finite in every completed sappc run (per-update check: ctest PaperMsdTest)";
    claim("Theorem 2: δ(t) > 0 for t > 0 and bounded", holds, evidence);
  }
  {
    bool holds = true;
    std::string evidence;
    for (double e0 : e1_errors) {
      const PaperRun& p = Find(runs, id("e1", "sappc", "ode-continuous", FormatDouble(e0)));
      const PaperRun& g = Find(runs, id("e1", "gppc", "ode-continuous", FormatDouble(e0)));
      holds = holds && p.metrics.peak_abs_u < g.metrics.peak_abs_u;
      evidence += "e0 = " + General(e0) + ": " + General(p.metrics.peak_abs_u) + " vs " + General(g.metrics.peak_abs_u) + " N; ";
    }
    claim("E1: lower input peak than the fixed δ = 0.01 for the same initial error", holds, evidence);
  }
  {
    const bool holds = std::isfinite(scan_sappc.limit) && (!std::isfinite(scan_gppc.limit) || scan_sappc.limit > scan_gppc.limit);
    claim("E2: an initial state the fixed δ = 0.05 cannot handle that the proposed controller handles", holds,
          "largest x1(0) survived: sappc " + Fixed(scan_sappc.limit, 3) + " m, gppc " + Fixed(scan_gppc.limit, 3) +
              " m (x2(0) = 0, bisection to 1/256 m)");
  }
  {
    const PaperRun& p = Find(runs, id("e3", "sappc", "mujoco", ""));
    const PaperRun& g = Find(runs, id("e3", "gppc", "mujoco", ""));
    const bool holds = p.metrics.settling_time && g.metrics.settling_time && *p.metrics.settling_time < *g.metrics.settling_time;
    claim("E3: the proposed converges faster than the fixed δ = 3", holds,
          "settling into Ψ∞ = 0.01 m: " + (p.metrics.settling_time ? Fixed(*p.metrics.settling_time, 3) : "never") + " s vs " +
              (g.metrics.settling_time ? Fixed(*g.metrics.settling_time, 3) : "never") + " s (MuJoCo)");
  }
  {
    const PaperRun& p = Find(runs, id("e4", "sappc", "mujoco", ""));
    const PaperRun& g = Find(runs, id("e4", "gppc", "mujoco", ""));
    const bool holds = p.metrics.iae < g.metrics.iae;
    claim("E4 (e(0) = 0): the proposed tracks tighter than the fixed δ = 3", holds,
          "both stay inside the 0.01 m band from t = 0 (settling 0); IAE " + General(p.metrics.iae) + " vs " +
              General(g.metrics.iae) + " m·s, final δ " + General(FinalSignal(p.metrics, "delta")) + " vs 3");
  }

  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Json paper;
  paper["wall_time_s"] = wall;
  Json run_list = Json::array();
  for (const auto& r : runs) run_list.push_back(RunJson(r));
  paper["runs"] = run_list;
  auto scan_json = [](const Scan& s) {
    Json grid = Json::array();
    for (const auto& [x, status] : s.grid) grid.push_back({{"x1_0", x}, {"status", ToString(status)}});
    return Json{{"grid", grid}, {"largest_survived_on_grid", Number(s.largest_survived)}, {"limit", Number(s.limit)},
                {"monotone", s.monotone}};
  };
  paper["e2_scan"] = {{"sappc", scan_json(scan_sappc)}, {"gppc", scan_json(scan_gppc)}};
  paper["cross_engine"] = cross;
  paper["claims"] = claims;

  std::string md = "# The paper's experiments, reproduced by `ppcbed paper`\n\n";
  md += "Every run's trace, summary and resolved scenario are under `runs/<id>/`. Engines: `mujoco` (MJCF model, RK4 "
        "1 ms), `ode` (reference Dormand–Prince, the same sampled loop, 1 ms zero-order hold), `ode-continuous` "
        "(control inside the integrator, no hold; CVODE BDF, tolerance 1e-10). Settling is into the Ψ∞ band; time saturated is |v| > ū.\n\n";
  md += "| exp. | controller | engine | x1(0) | status | max \\|e\\|/P | settling [s] | peak \\|u\\| | time saturated [s] | IAE | final δ |\n";
  md += "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : runs) md += RunRow(r);
  md += "\n## E2: largest x1(0) each controller survives (x2(0) = 0)\n\n";
  auto scan_md = [](const char* name, const Scan& s) {
    std::string line = std::string("- ") + name + ": " + Fixed(s.limit, 3) + " m (grid 1…20 m: survives up to " +
                       Fixed(s.largest_survived, 0) + " m";
    return line + (s.monotone ? ")\n" : "; not monotone on the grid)\n");
  };
  md += scan_md("sappc", scan_sappc) + scan_md("gppc", scan_gppc);
  md += "\n## Engines compared (same controller, same 1 ms sampled loop)\n\n" + cross_md;
  md += "\n## The paper's claims, as measured\n\n" + claims_md;
  char wall_text[64];
  std::snprintf(wall_text, sizeof(wall_text), "%.2f", wall);
  md += std::string("\nWall time of the whole command: ") + wall_text + " s.\n";
  WriteFileAtomically((out / "paper.json").string(), paper.dump(2) + "\n");
  WriteFileAtomically((out / "paper.md").string(), md);
  std::cout << md << "\n" << (out / "paper.md").string() << "\n" << (out / "paper.json").string() << "\n";
  return 0;
}

}  // namespace

int RunPaper(const PaperOptions& options) {
  try {
    return RunExperiments(options);
  } catch (const PaperInterrupted&) {
    std::cerr << "ppcbed paper: interrupted; the runs so far are under " << (fs::path(options.out_dir) / "runs").string()
              << ", paper.md and paper.json were not written\n";
    return 130;
  }
}

}  // namespace ppcbed
