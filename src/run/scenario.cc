#include "scenario.h"

#include "matrix_rows.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace ppcbed {
namespace {

void RequirePositive(double x, const std::string& key) {
  if (!(x > 0) || !std::isfinite(x)) throw ParameterError(key, "must be a positive number (got " + FormatDouble(x) + ")");
}

void RequireFinite(double x, const std::string& key) {
  if (!std::isfinite(x)) throw ParameterError(key, "must be finite (got " + FormatDouble(x) + ")");
}

SignalSpec ParseSignal(YamlSection section, const std::string& default_type) {
  SignalSpec spec;
  spec.type = section.String("type", default_type, {"none", "constant", "sinusoid"});
  if (spec.type == "constant") {
    spec.value = section.Double("value", 0.0);
  } else if (spec.type == "sinusoid") {
    spec.a = section.Double("a");
    spec.omega = section.Double("omega");
    spec.phi = section.Double("phi", 0.0);
    spec.b = section.Double("b", 0.0);
  }
  section.RejectUnknownKeys();
  try {
    spec.Validate(section.path());
  } catch (const std::invalid_argument& error) {
    section.Fail("type", error.what());
  }
  return spec;
}

OdeScenario ParseOde(YamlSection section) {
  OdeScenario ode;
  ode.theta = section.Vector("theta");
  ode.phi1 = section.Rows("phi1");
  if (section.Has("phi2")) ode.phi2 = section.Rows("phi2");
  ode.input_limit = section.Double("input_limit", INFINITY);
  ode.abs_tol = section.Double("abs_tol", ode.abs_tol);
  ode.rel_tol = section.Double("rel_tol", ode.rel_tol);
  ode.continuous = section.Bool("continuous", false);
  ode.integrator = section.String("integrator", ode.integrator, {"dopri5", "cvode"});
  section.RejectUnknownKeys();
  const size_t r = ode.theta.size(), n = static_cast<size_t>(ode.order());
  auto check = [&](const std::vector<std::vector<double>>& phi, const char* key) {
    if (phi.size() != r || phi.front().size() != n) {
      section.Fail(key, "must have one row per parameter (" + std::to_string(r) + ") and one column per state (" +
                            std::to_string(n) + ")");
    }
  };
  check(ode.phi1, "phi1");
  if (!ode.phi2.empty()) check(ode.phi2, "phi2");
  for (const auto& row : ode.phi1) {
    if (n == 2 && row[1] != 0.0) section.Fail("phi1", "may depend on x1 only (strict-feedback form): its x2 column must be 0");
  }
  if (!(ode.input_limit > 0)) section.Fail("input_limit", "must be > 0 or .inf (got " + FormatDouble(ode.input_limit) + ")");
  if (!(ode.abs_tol > 0)) section.Fail("abs_tol", "must be > 0 (got " + FormatDouble(ode.abs_tol) + ")");
  if (!(ode.rel_tol > 0)) section.Fail("rel_tol", "must be > 0 (got " + FormatDouble(ode.rel_tol) + ")");
  return ode;
}

}  // namespace

OdePlantSpec OdeScenario::Spec(const SignalSpec& disturbance, double control_period) const {
  OdePlantSpec spec;
  spec.theta = Eigen::Map<const Eigen::VectorXd>(theta.data(), static_cast<Eigen::Index>(theta.size()));
  spec.phi.push_back(RowsToMatrix(phi1));
  if (!phi2.empty()) spec.phi.push_back(RowsToMatrix(phi2));
  spec.input_limit = input_limit;
  spec.disturbance = disturbance;
  spec.control_period = control_period;
  spec.abs_tol = abs_tol;
  spec.rel_tol = rel_tol;
  return spec;
}

void VideoScenario::Validate() const {
  auto check_size = [](int value, int largest, const char* key) {
    if (value < 64 || value > largest || value % 2 != 0) {
      throw ParameterError(key, "must be an even number of pixels from 64 to " + std::to_string(largest) + " (got " +
                                    std::to_string(value) + "); H.264 with 4:2:0 chroma needs even sizes");
    }
  };
  check_size(width, 7680, "video.width");
  check_size(height, 4320, "video.height");
  if (!(fps > 0 && fps <= 240)) throw ParameterError("video.fps", "must be in (0, 240] frames per second (got " + FormatDouble(fps) + ")");
}

void Scenario::Validate() const {
  if (engine != "mujoco" && engine != "ode") throw ParameterError("engine", "must be mujoco or ode (got '" + engine + "')");
  if (engine == "mujoco" && model.empty()) throw ParameterError("model", "is required for engine 'mujoco'");
  if (engine == "ode" && !ode) throw ParameterError("ode", "section is required for engine 'ode'");
  if (engine == "ode" && ode->order() == 1 && x2 != 0.0) {
    throw ParameterError("initial.x2", "the ode plant has order 1 (no phi2), so x2 does not exist");
  }
  RequireFinite(x1, "initial.x1");
  RequireFinite(x2, "initial.x2");
  RequirePositive(duration, "duration");
  if (timestep) RequirePositive(*timestep, "physics.timestep");
  if (!integrator.empty() && integrator != "Euler" && integrator != "RK4" && integrator != "implicit") {
    throw ParameterError("physics.integrator", "must be Euler, RK4 or implicit (got '" + integrator + "')");
  }
  if (control_period) RequirePositive(*control_period, "control_period");
  if (control_period && *control_period > duration) {
    throw ParameterError("control_period", "is longer than the duration (" + FormatDouble(*control_period) + " s > " +
                                               FormatDouble(duration) + " s)");
  }
  if (input_limit) RequirePositive(*input_limit, "plant.input_limit");
  RequirePositive(settling_band, "outputs.settling_band");
  RequirePositive(divergence_limit, "outputs.divergence_limit");
  video.Validate();
}

Eigen::VectorXd Scenario::InitialState(int order) const {
  return order == 1 ? Eigen::VectorXd::Constant(1, x1) : Eigen::VectorXd(Eigen::Vector2d(x1, x2));
}

ScenarioDocument LoadScenarioDocument(const std::string& path, const std::vector<std::string>& overrides) {
  if (!std::filesystem::is_regular_file(path)) {
    throw ConfigError(path + ": scenario file does not exist or is not a file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot read scenario file");
  std::stringstream text;
  text << in.rdbuf();
  return ScenarioDocumentFromText(text.str(), path, overrides);
}

ScenarioDocument ScenarioDocumentFromText(const std::string& text, const std::string& label,
                                          const std::vector<std::string>& overrides) {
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
  if (!doc.root.IsMap()) throw ConfigError(label + ": a scenario must be a mapping of keys, e.g. 'duration: 5'");
  for (const auto& assignment : overrides) ApplyOverride(&doc, assignment);
  return doc;
}

void ApplyOverride(ScenarioDocument* doc, const std::string& assignment) {
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError("--set " + assignment + ": expected key=value, e.g. --set initial.x1=0.3");
  }
  const std::string key = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::ParserException& error) {
    throw ConfigError("--set " + key + ": value '" + text + "' is not valid YAML: " + error.msg);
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
    if (parts[i].empty()) throw ConfigError("--set " + key + ": empty key component");
    prefix += (i ? "." : "") + parts[i];
    YAML::Node child = chain.back()[parts[i]];
    if (!child.IsDefined() || child.IsNull()) {
      chain.back()[parts[i]] = YAML::Node(YAML::NodeType::Map);
      child = chain.back()[parts[i]];
    } else if (!child.IsMap()) {
      throw ConfigError("--set " + key + ": '" + prefix + "' is a value, not a section");
    }
    chain.push_back(child);
  }
  if (parts.back().empty()) throw ConfigError("--set " + key + ": empty key component");
  chain.back()[parts.back()] = value;
  doc->origin->overridden.insert(key);
}

Scenario ParseScenario(YamlSection& root) {
  Scenario s;
  s.engine = root.String("engine", std::string("mujoco"), {"mujoco", "ode"});
  if (root.Has("model") || s.engine == "mujoco") {
    std::string model = root.String("model");
    if (model.empty()) root.Fail("model", "must name an MJCF file (got an empty path)");
    const std::filesystem::path model_path(model);
    if (model_path.is_relative() && root.origin().overridden.count("model") == 0) {
      model = (std::filesystem::path(root.origin().file).parent_path() / model_path).lexically_normal().string();
    }
    s.model = std::filesystem::absolute(model).lexically_normal().string();
    root.Resolved()["model"] = s.model;
  }
  if (root.Has("ode") || s.engine == "ode") s.ode = ParseOde(root.Section("ode", true));

  // The MuJoCo binding: read (defaults resolved) only where it can apply.
  if (s.engine == "mujoco" || root.Has("plant")) {
    YamlSection plant = root.Section("plant");
    s.plant.joint = plant.String("joint", s.plant.joint);
    s.plant.actuator = plant.String("actuator", s.plant.actuator);
    s.plant.reference_body = plant.String("reference_body", s.plant.reference_body);
    if (plant.Has("input_limit")) s.input_limit = plant.Double("input_limit");
    plant.RejectUnknownKeys();
  }

  YamlSection initial = root.Section("initial");
  s.x1 = initial.Double("x1", 0.0);
  s.x2 = initial.Double("x2", 0.0);
  initial.RejectUnknownKeys();

  s.duration = root.Double("duration");

  s.physics_given = root.Has("physics");
  if (s.engine == "mujoco" || s.physics_given) {
    YamlSection physics = root.Section("physics");
    if (physics.Has("timestep")) s.timestep = physics.Double("timestep");
    if (physics.Has("integrator")) s.integrator = physics.String("integrator", std::nullopt, {"Euler", "RK4", "implicit"});
    physics.RejectUnknownKeys();
  }

  if (root.Has("control_period")) s.control_period = root.Double("control_period");
  s.reference = ParseSignal(root.Section("reference"), "constant");
  s.disturbance = ParseSignal(root.Section("disturbance"), "none");

  YamlSection outputs = root.Section("outputs");
  s.settling_band = outputs.Double("settling_band", s.settling_band);
  s.divergence_limit = outputs.Double("divergence_limit", s.divergence_limit);
  outputs.RejectUnknownKeys();

  YamlSection video = root.Section("video");
  s.video.width = video.Int("width", s.video.width);
  s.video.height = video.Int("height", s.video.height);
  s.video.fps = video.Double("fps", s.video.fps);
  s.video.camera = video.String("camera", s.video.camera);
  s.video.shadows = video.Bool("shadows", s.video.shadows);
  video.RejectUnknownKeys();

  // `controller:` is read by the controller registry; the caller rejects unknown keys.
  try {
    s.Validate();
  } catch (const ParameterError& error) {
    root.Rethrow(error);
  }
  return s;
}

}  // namespace ppcbed
