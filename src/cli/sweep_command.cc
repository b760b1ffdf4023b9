#include "sweep_command.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <condition_variable>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "config_error.h"
#include "csv_trace.h"
#include "heat_map.h"
#include "mujoco_error.h"
#include "prepared_run.h"
#include "registry.h"
#include "progress_bar.h"
#include "sweep_grid.h"

namespace ppcbed {
namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

const std::vector<std::string> kMetricColumns = {"status", "failure_time", "max_e_over_P", "settling_time",
                                                 "peak_abs_u", "peak_abs_v", "saturated_fraction", "iae",
                                                 "final_abs_e", "final_delta", "end_time", "message"};
const std::vector<std::string> kStatuses = {"ok", "violated", "diverged", "interrupted", "invalid"};

struct ControllerChoice {
  std::string label;     // the controller's registry name
  std::string scenario;  // the scenario file its runs use
  std::vector<std::string> sets;
};

std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '\n') {
      quoted += ' ';
      continue;
    }
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

std::vector<std::string> SplitCsvLine(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.push_back(field);
      field.clear();
    } else {
      field += c;
    }
  }
  fields.push_back(field);
  return fields;
}

std::string Num(double x) { return std::isfinite(x) ? FormatDouble(x) : ""; }

std::string Header(const SweepGrid& grid) {
  std::string header = "index,controller";
  for (const auto& axis : grid.axes()) header.append(",").append(CsvField(axis.key));
  for (const auto& c : kMetricColumns) header.append(",").append(c);
  return header;
}

std::string RowPrefix(const SweepGrid& grid, const GridPoint& point, const std::string& controller) {
  std::string row = std::to_string(point.index) + "," + CsvField(controller);
  for (size_t a = 0; a < grid.axes().size(); ++a) row.append(",").append(CsvField(grid.axes()[a].values[point.coordinates[a]]));
  return row;
}

std::string MetricsRow(const RunMetrics& m) {
  double delta = NAN;
  for (const auto& [name, value] : m.final_signals) {
    if (name == "delta") delta = value;
  }
  return std::string(ToString(m.status)) + "," + (m.failure_time ? Num(*m.failure_time) : "") + "," +
         (m.has_funnel ? Num(m.max_e_over_P) : "") + "," + (m.settling_time ? Num(*m.settling_time) : "") + "," +
         Num(m.peak_abs_u) + "," + Num(m.peak_abs_v) + "," + Num(m.saturated_fraction) + "," + Num(m.iae) + "," +
         Num(m.final_abs_e) + "," + Num(delta) + "," + Num(m.end_time) + "," + CsvField(m.reason);
}

// --controllers: a scenario file, or a name. A name picks the sibling file that differs only in
// the controller suffix (e2_gppc.yaml → e2_sappc.yaml) when it exists, else the base scenario
// with controller.name set.
std::vector<ControllerChoice> ResolveControllers(const SweepOptions& options) {
  std::vector<ControllerChoice> choices;
  if (options.controllers.empty()) return {ControllerChoice{"", options.scenario, {}}};
  const fs::path base(options.scenario);
  const std::string stem = base.stem().string();
  std::string prefix;
  for (const auto& entry : ControllerRegistry()) {
    const std::string suffix = "_" + entry.name;
    if (stem.size() > suffix.size() && stem.compare(stem.size() - suffix.size(), suffix.size(), suffix) == 0) {
      prefix = stem.substr(0, stem.size() - suffix.size());
    }
  }
  for (const auto& c : options.controllers) {
    if (fs::path(c).extension() == ".yaml") {
      choices.push_back({"", c, {}});
      continue;
    }
    const fs::path sibling = base.parent_path() / (prefix + "_" + c + ".yaml");
    if (!prefix.empty() && fs::exists(sibling)) {
      choices.push_back({c, sibling.string(), {}});
    } else {
      choices.push_back({c, options.scenario, {"controller.name=" + c}});
    }
  }
  return choices;
}

// Rows stream to disk in the order of `order` (a list of grid indices), whatever order the
// threads finish them in; only the out-of-order window is held in memory.
class OrderedRowWriter {
 public:
  OrderedRowWriter(std::FILE* file, size_t count) : file_(file), count_(count) {}
  void Put(size_t position, std::string row) {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_.emplace(position, std::move(row));
    while (!pending_.empty() && pending_.begin()->first == next_) {
      Write(pending_.begin()->second);
      pending_.erase(pending_.begin());
      ++next_;
    }
  }
  // After an interrupt: the finished rows still waiting for an earlier one, out of order.
  void FlushOutOfOrder() {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [position, row] : pending_) Write(row);
    if (!pending_.empty()) in_order_ = false;
    pending_.clear();
  }
  long written() const { return written_; }
  bool in_order() const { return in_order_; }
  size_t count() const { return count_; }

 private:
  void Write(const std::string& row) {
    if (std::fputs(row.c_str(), file_) < 0 || std::fputc('\n', file_) < 0 || std::fflush(file_) != 0) {
      throw std::runtime_error("writing sweep.csv failed (disk full?)");
    }
    ++written_;
  }
  std::FILE* file_;
  size_t count_;
  std::mutex mutex_;
  std::map<size_t, std::string> pending_;
  size_t next_ = 0;
  long written_ = 0;
  bool in_order_ = true;
};

struct SweepCsv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

SweepCsv ReadSweepCsv(const fs::path& path) {
  SweepCsv csv;
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read '" + path.string() + "'");
  std::string line;
  if (std::getline(in, line)) csv.header = SplitCsvLine(line);
  while (std::getline(in, line)) {
    if (!line.empty()) csv.rows.push_back(SplitCsvLine(line));
  }
  return csv;
}

void WriteSortedCsv(const fs::path& path, SweepCsv csv) {
  std::sort(csv.rows.begin(), csv.rows.end(),
            [](const auto& a, const auto& b) { return std::stol(a[0]) < std::stol(b[0]); });
  std::string text;
  for (size_t i = 0; i < csv.header.size(); ++i) text.append(i ? "," : "").append(CsvField(csv.header[i]));
  text += "\n";
  for (const auto& row : csv.rows) {
    for (size_t i = 0; i < row.size(); ++i) text.append(i ? "," : "").append(CsvField(row[i]));
    text += "\n";
  }
  WriteFileAtomically(path.string(), text);
}

Json GridJson(const SweepGrid& grid, const std::vector<ControllerChoice>& controllers) {
  Json axes = Json::array();
  for (const auto& axis : grid.axes()) axes.push_back({{"key", axis.key}, {"values", axis.values}});
  Json names = Json::array();
  for (const auto& c : controllers) names.push_back({{"name", c.label}, {"scenario", c.scenario}, {"sets", c.sets}});
  return {{"axes", axes}, {"controllers", names}, {"size", grid.size()}};
}

// Heat maps of a complete sweep: status, settling time and max |e|/P per controller.
std::vector<std::string> WriteHeatMaps(const fs::path& dir, const Json& grid_json) {
  const Json& axes = grid_json["axes"];
  if (axes.empty() || axes.size() > 2) return {};
  const SweepCsv csv = ReadSweepCsv(dir / "sweep.csv");
  auto column = [&](const std::string& name) {
    return static_cast<size_t>(std::find(csv.header.begin(), csv.header.end(), name) - csv.header.begin());
  };
  auto axis = [&](size_t a) {
    HeatMapAxis h;
    h.label = axes[a]["key"];
    for (const auto& v : axes[a]["values"]) {
      const std::string text = v;
      char* end = nullptr;
      const double x = std::strtod(text.c_str(), &end);
      h.values.push_back(end != text.c_str() && *end == '\0' ? x : static_cast<double>(h.values.size()));
    }
    return h;
  };
  // Axis 0 runs slowest: with two axes it is y, the second is x.
  HeatMapAxis x = axes.size() == 2 ? axis(1) : axis(0);
  HeatMapAxis y = axes.size() == 2 ? axis(0) : HeatMapAxis{};
  const size_t cells = x.values.size() * std::max<size_t>(1, y.values.size());
  std::vector<std::string> written;
  struct Metric {
    std::string column, title, file, missing;
  };
  for (const Metric& metric : {Metric{"status", "run status", "heatmap_status.png", ""},
                               Metric{"settling_time", "settling time into the band [s]", "heatmap_settling_time.png",
                                      "never settled"},
                               Metric{"max_e_over_P", "max |e|/P", "heatmap_max_e_over_P.png", "no funnel"}}) {
    HeatMapSpec spec;
    spec.title = metric.title;
    spec.x = x;
    spec.y = y;
    spec.missing_label = metric.missing;
    if (metric.column == "status") spec.categories = kStatuses;
    const size_t c = column(metric.column);
    for (const auto& controller : grid_json["controllers"]) {
      HeatMapPanel panel;
      panel.title = controller["name"];
      panel.cells.assign(cells, NAN);
      spec.panels.push_back(panel);
    }
    for (const auto& row : csv.rows) {
      const long index = std::stol(row[0]);
      const size_t panel = static_cast<size_t>(index) / cells, cell = static_cast<size_t>(index) % cells;
      double value = NAN;
      if (metric.column == "status") {
        value = static_cast<double>(std::find(kStatuses.begin(), kStatuses.end(), row[c]) - kStatuses.begin());
      } else if (!row[c].empty()) {
        value = std::strtod(row[c].c_str(), nullptr);
      }
      spec.panels[panel].cells[cell] = value;
    }
    WriteHeatMap((dir / metric.file).string(), spec);
    written.push_back((dir / metric.file).string());
  }
  return written;
}

}  // namespace

int RunSweep(const SweepOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<GridAxis> axes;
  for (const auto& g : options.grids) axes.push_back(ParseGridAxis(g));
  std::vector<ControllerChoice> controllers = ResolveControllers(options);
  const SweepGrid grid(axes, static_cast<int>(controllers.size()));
  const Shard shard = ParseShard(options.shard);
  ModelCache cache;

  auto sets_for = [&](const GridPoint& p) {
    std::vector<std::string> sets = options.sets;
    const ControllerChoice& c = controllers[static_cast<size_t>(p.controller)];
    sets.insert(sets.end(), c.sets.begin(), c.sets.end());
    const std::vector<std::string> grid_sets = grid.Assignments(p);
    sets.insert(sets.end(), grid_sets.begin(), grid_sets.end());
    return sets;
  };
  // The first point of each controller must prepare: a bad base scenario or grid key fails here.
  for (size_t c = 0; c < controllers.size(); ++c) {
    const long cells = grid.size() / static_cast<long>(controllers.size());
    const PreparedRun first = PrepareRun(controllers[c].scenario, sets_for(grid.Point(static_cast<long>(c) * cells)), &cache);
    if (controllers[c].label.empty()) controllers[c].label = first.controller_name;
  }

  const fs::path out(options.out_dir);
  fs::create_directories(out);
  const fs::path csv_path = out / "sweep.csv";
  const std::string header = Header(grid);
  const Json grid_json = GridJson(grid, controllers);
  std::set<long> done;
  bool existing_in_order = true;
  if (fs::exists(csv_path)) {
    if (options.resume) {
      const SweepCsv previous = ReadSweepCsv(csv_path);
      std::string previous_header;
      for (size_t i = 0; i < previous.header.size(); ++i) previous_header.append(i ? "," : "").append(CsvField(previous.header[i]));
      if (previous_header != header) {
        throw std::runtime_error("--resume: '" + csv_path.string() + "' was written by a different sweep (columns differ)");
      }
      std::ifstream manifest_in(out / "sweep.json");
      if (manifest_in) {
        const Json manifest = Json::parse(manifest_in);
        if (manifest["grid"] != grid_json || manifest["shard"] != options.shard) {
          throw std::runtime_error("--resume: '" + options.out_dir + "' holds a different grid, controllers or shard");
        }
      }
      long last = -1;
      for (const auto& row : previous.rows) {
        const long index = std::stol(row[0]);
        if (index < last) existing_in_order = false;
        last = index;
        done.insert(index);
      }
    } else if (!options.force) {
      throw std::runtime_error("output folder '" + options.out_dir +
                               "' already holds a sweep; pass --resume to continue it or --force to replace it");
    } else {
      fs::remove(csv_path);
    }
  }

  std::vector<long> todo;
  for (long index : grid.ShardIndices(shard)) {
    if (done.count(index) == 0) todo.push_back(index);
  }
  const bool appending = !done.empty();
  std::FILE* file = std::fopen(csv_path.string().c_str(), appending ? "ab" : "wb");
  if (file == nullptr) throw std::runtime_error("cannot write '" + csv_path.string() + "'");
  if (!appending) {
    std::fputs((header + "\n").c_str(), file);
  }
  OrderedRowWriter writer(file, todo.size());
  if (appending && !todo.empty() && todo.front() < *done.rbegin()) existing_in_order = false;

  std::atomic<size_t> next{0};
  std::atomic<long> finished{0};
  std::atomic<bool> interrupted{false};
  std::map<std::string, long> counts;
  std::mutex counts_mutex;
  std::exception_ptr failure;
  std::condition_variable progress_changed;
  int workers_done = 0;
  auto worker = [&] {
    try {
      for (size_t position = next++; position < todo.size(); position = next++) {
        if (options.stop != nullptr && options.stop->load()) {
          interrupted = true;
          break;
        }
        const GridPoint point = grid.Point(todo[position]);
        const std::string prefix = RowPrefix(grid, point, controllers[static_cast<size_t>(point.controller)].label);
        std::string status;
        std::string row;
        try {
          PreparedRun run = PrepareRun(controllers[static_cast<size_t>(point.controller)].scenario, sets_for(point), &cache);
          const RunMetrics m = SimulatePrepared(run, nullptr, options.stop);
          if (m.status == RunStatus::kInterrupted) {
            interrupted = true;
            break;  // an unfinished run is not a data point
          }
          status = ToString(m.status);
          row = prefix + "," + MetricsRow(m);
        } catch (const ConfigError& error) {
          status = "invalid";
          row = prefix + ",invalid,,,,,,,,,,," + CsvField(error.what());
        } catch (const MujocoError& error) {
          status = "invalid";
          row = prefix + ",invalid,,,,,,,,,,," + CsvField(error.what());
        }
        writer.Put(position, row);
        {
          std::lock_guard<std::mutex> lock(counts_mutex);
          ++counts[status];
          ++finished;
        }
        progress_changed.notify_one();
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(counts_mutex);
      if (!failure) failure = std::current_exception();
      interrupted = true;
    }
    {
      std::lock_guard<std::mutex> lock(counts_mutex);
      ++workers_done;
    }
    progress_changed.notify_one();
  };
  int threads = options.threads > 0 ? options.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = static_cast<int>(std::min<size_t>(static_cast<size_t>(threads), std::max<size_t>(1, todo.size())));
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  {
    ProgressBar progress("runs", options.progress);
    std::unique_lock<std::mutex> lock(counts_mutex);
    while (workers_done < threads) {
      progress_changed.wait_for(lock, std::chrono::milliseconds(200));
      progress.Update(finished.load(), static_cast<long>(todo.size()));
    }
  }
  for (auto& t : pool) t.join();
  writer.FlushOutOfOrder();
  std::fclose(file);
  if (failure) std::rethrow_exception(failure);

  const bool complete = !interrupted.load() && writer.written() == static_cast<long>(todo.size());
  if (complete && (!existing_in_order || !writer.in_order())) WriteSortedCsv(csv_path, ReadSweepCsv(csv_path));
  std::vector<std::string> maps;
  if (complete && shard.count == 1) maps = WriteHeatMaps(out, grid_json);

  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Json manifest;
  manifest["status"] = complete ? "complete" : "interrupted";
  manifest["scenario"] = options.scenario;
  manifest["sets"] = options.sets;
  manifest["grid"] = grid_json;
  manifest["shard"] = options.shard;
  manifest["rows"] = static_cast<long>(done.size()) + writer.written();
  manifest["shard_size"] = static_cast<long>(grid.ShardIndices(shard).size());
  manifest["runs_this_call"] = writer.written();
  manifest["counts_this_call"] = counts;
  manifest["threads"] = threads;
  manifest["wall_time_s"] = wall;
  manifest["runs_per_second"] = wall > 0 ? writer.written() / wall : 0.0;
  manifest["heat_maps"] = maps;
  WriteFileAtomically((out / "sweep.json").string(), manifest.dump(2) + "\n");

  std::cout << "ppcbed sweep: " << (complete ? "complete" : "interrupted") << ", " << writer.written() << " runs ("
            << threads << " threads, " << wall << " s";
  for (const auto& [status, n] : counts) std::cout << ", " << n << " " << status;
  std::cout << ")\n  " << csv_path.string() << "\n  " << (out / "sweep.json").string() << "\n";
  for (const auto& m : maps) std::cout << "  " << m << "\n";
  if (!complete) std::cout << "  continue with the same command and --resume\n";
  return complete ? 0 : 130;
}

int MergeSweeps(const std::vector<std::string>& shard_dirs, const std::string& out_dir, bool force) {
  Json grid_json;
  SweepCsv merged;
  std::set<long> seen;
  for (const auto& dir : shard_dirs) {
    std::ifstream in(fs::path(dir) / "sweep.json");
    if (!in) throw std::runtime_error("no sweep.json in '" + dir + "'");
    const Json manifest = Json::parse(in);
    if (manifest["status"] != "complete") throw std::runtime_error("'" + dir + "' holds an interrupted shard: finish it with --resume");
    if (grid_json.is_null()) {
      grid_json = manifest["grid"];
    } else if (manifest["grid"] != grid_json) {
      throw std::runtime_error("'" + dir + "' is a shard of a different sweep (grid or controllers differ)");
    }
    SweepCsv csv = ReadSweepCsv(fs::path(dir) / "sweep.csv");
    if (merged.header.empty()) merged.header = csv.header;
    for (auto& row : csv.rows) {
      const long index = std::stol(row[0]);
      if (!seen.insert(index).second) {
        throw std::runtime_error("index " + std::to_string(index) + " appears twice (again in '" + dir + "')");
      }
      merged.rows.push_back(std::move(row));
    }
  }
  const long size = grid_json["size"];
  if (static_cast<long>(seen.size()) != size) {
    long first_missing = 0;
    while (seen.count(first_missing) > 0) ++first_missing;
    throw std::runtime_error(std::to_string(size - static_cast<long>(seen.size())) + " of " + std::to_string(size) +
                             " grid points are missing (first: index " + std::to_string(first_missing) + ")");
  }
  const fs::path out(out_dir);
  fs::create_directories(out);
  if (fs::exists(out / "sweep.csv") && !force) {
    throw std::runtime_error("output folder '" + out_dir + "' already holds a sweep; pass --force to replace it");
  }
  WriteSortedCsv(out / "sweep.csv", std::move(merged));
  const std::vector<std::string> maps = WriteHeatMaps(out, grid_json);
  Json manifest;
  manifest["status"] = "complete";
  manifest["grid"] = grid_json;
  manifest["shard"] = "1/1";
  manifest["merged_from"] = shard_dirs;
  manifest["rows"] = size;
  manifest["heat_maps"] = maps;
  WriteFileAtomically((out / "sweep.json").string(), manifest.dump(2) + "\n");
  std::cout << "ppcbed sweep-merge: " << size << " rows from " << shard_dirs.size() << " shards\n  "
            << (out / "sweep.csv").string() << "\n";
  for (const auto& m : maps) std::cout << "  " << m << "\n";
  return 0;
}

}  // namespace ppcbed
