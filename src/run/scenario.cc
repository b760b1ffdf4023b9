#include "run/scenario.h"

#include "run/scenario_checker.h"
#include "run/scenario_fields.h"
#include "run/scenario_reader.h"
#include "run/scenario_writer.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace ppcbed {

OdePlantSpec OdeScenario::Spec(const SignalSpec& disturbance, double control_period) const {
  OdePlantSpec spec;
  spec.theta = Eigen::Map<const Eigen::VectorXd>(theta.data(), static_cast<Eigen::Index>(theta.size()));
  spec.phi.assign(phi.begin(), phi.begin() + order());
  spec.input_gain = input_gain;
  spec.input_limit = input_limit;
  spec.disturbance = disturbance;
  spec.control_period = control_period;
  spec.abs_tol = abs_tol;
  spec.rel_tol = rel_tol;
  return spec;
}

void VideoScenario::Validate() const {
  ScenarioChecker checker("video");
  VisitVideoFields(checker, *this);
}

void Scenario::Validate() const {
  ScenarioChecker checker;
  VisitScenarioFields(checker, *this);
}

Eigen::VectorXd Scenario::InitialState(int order) const {
  const std::array<double, kMaxPlantOrder> all = {x1, x2, x3.value_or(0.0), x4.value_or(0.0)};
  return Eigen::Map<const Eigen::VectorXd>(all.data(), order);
}

ScenarioDocument LoadScenarioDocument(const std::string& path, const std::vector<std::string>& overrides,
                                      const std::string& kind) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (std::filesystem::is_directory(status)) throw ConfigError(path + ": is a folder, not a " + kind + " file");
  if (!std::filesystem::is_regular_file(status)) {
    throw ConfigError(path + ": " + kind + " file does not exist or is not a file" +
                      (error && error != std::errc::no_such_file_or_directory ? " (" + error.message() + ")" : ""));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot read " + kind + " file");
  std::stringstream text;
  text << in.rdbuf();
  return ScenarioDocumentFromText(text.str(), path, overrides, kind);
}

ScenarioDocument ScenarioDocumentFromText(const std::string& text, const std::string& label,
                                          const std::vector<std::string>& overrides, const std::string& kind) {
  ScenarioDocument doc;
  doc.origin = std::make_shared<YamlOrigin>();
  doc.origin->file = label;
  try {
    doc.root = YAML::Load(text);
  } catch (const YAML::ParserException& error) {
    throw ConfigError(label + ":" + std::to_string(error.mark.line + 1) + ":" + std::to_string(error.mark.column + 1) +
                      ": YAML syntax error: " + error.msg);
  }
  if (!doc.root.IsDefined() || doc.root.IsNull()) doc.root = YAML::Node(YAML::NodeType::Map);
  if (!doc.root.IsMap()) {
    throw ConfigError(label + ": a " + kind + " must be a mapping of keys, e.g. " +
                      (kind == "scenario" ? "'duration: 5'" : "'rule: …' and 'tasks: …'"));
  }
  for (const auto& assignment : overrides) ApplyOverride(&doc, assignment);
  return doc;
}

void ApplyOverride(ScenarioDocument* doc, const std::string& given) {
  // "--grid key=value" comes from a sweep axis; errors then name --grid, not --set.
  const std::string grid_flag = "--grid ";
  const bool from_grid = given.rfind(grid_flag, 0) == 0;
  const std::string flag = from_grid ? "--grid" : "--set";
  const std::string assignment = from_grid ? given.substr(grid_flag.size()) : given;
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError(flag + " " + assignment + ": expected key=value, e.g. --set initial.x1=0.3");
  }
  const std::string key = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  if (text.find_first_of("\r\n") != std::string::npos) {
    throw ConfigError(flag + " " + key + ": the value holds a line break, which YAML would fold into a space; "
                      "give it in a scenario file instead");
  }
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::ParserException& error) {
    throw ConfigError(flag + " " + key + ": value '" + text + "' is not valid YAML: " + error.msg);
  }
  if (!doc->root.IsMap()) throw ConfigError(doc->origin->file + ": the document must be a mapping of keys");
  std::vector<std::string> parts;
  for (size_t start = 0;;) {
    const size_t dot = key.find('.', start);
    parts.push_back(key.substr(start, dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  // Walk with explicit node handles: yaml-cpp's operator[] on a temporary does not attach.
  std::vector<YAML::Node> chain = {doc->root};
  std::string prefix;
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    if (parts[i].empty()) throw ConfigError(flag + " " + key + ": empty key component");
    prefix += (i ? "." : "") + parts[i];
    YAML::Node child = chain.back()[parts[i]];
    if (!child.IsDefined() || child.IsNull()) {
      chain.back()[parts[i]] = YAML::Node(YAML::NodeType::Map);
      child = chain.back()[parts[i]];
    } else if (!child.IsMap()) {
      throw ConfigError(flag + " " + key + ": '" + prefix + "' is a value, not a section");
    }
    chain.push_back(child);
  }
  if (parts.back().empty()) throw ConfigError(flag + " " + key + ": empty key component");
  chain.back()[parts.back()] = value;
  doc->origin->overridden[key] = flag;
}

Scenario ParseScenario(YamlSection& root) {
  Scenario s;
  s.physics_given = root.Has("physics");
  ScenarioReader reader(root);
  VisitScenarioFields(reader, s);
  // `controller:` is read by the controller registry; the caller rejects unknown keys.
  return s;
}

YAML::Node ScenarioYaml(const Scenario& scenario) {
  YAML::Node root(YAML::NodeType::Map);
  ScenarioWriter writer(root);
  VisitScenarioFields(writer, scenario);
  return root;
}

}  // namespace ppcbed
