#include "apps/experiment_plan.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

#include "apps/packing_start.hpp"
#include "io/case_file.hpp"

namespace fluidize {

namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& file, const std::string& key, const std::string& reason) {
  throw ExperimentFileError(file + ": " + key + ": " + reason);
}

double positive_number(const std::string& file, const YAML::Node& top, const std::string& key, double fallback,
                       bool required) {
  const YAML::Node n = top[key];
  if (!n) {
    if (required) fail(file, key, "required");
    return fallback;
  }
  double v = 0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail(file, key, "must be a number");
  }
  if (!(v > 0) || !std::isfinite(v)) fail(file, key, "must be positive");
  return v;
}

std::string case_path(const std::string& file, const YAML::Node& top, const std::string& key) {
  const YAML::Node n = top[key];
  if (!n || !n.IsScalar()) fail(file, key, "required: the path of a case file");
  const fs::path p(n.as<std::string>());
  return (p.is_absolute() ? p : fs::path(file).parent_path() / p).lexically_normal().string();
}

}  // namespace

ExperimentPlan read_experiment(const std::string& path) {
  YAML::Node top;
  try {
    top = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ExperimentFileError(path + ": cannot read the experiment file");
  } catch (const YAML::Exception& e) {
    throw ExperimentFileError(path + ": line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!top.IsMap()) throw ExperimentFileError(path + ": an experiment file is a map of keys");
  const std::set<std::string> known{"packing", "gas_case", "velocities", "steady_window", "bubbling_threshold",
                                    "weight_level"};
  for (const auto& item : top) {
    const std::string key = item.first.as<std::string>();
    if (!known.count(key)) fail(path, key, "unknown key (known: packing, gas_case, velocities, steady_window, "
                                           "bubbling_threshold, weight_level)");
  }
  ExperimentPlan plan;
  plan.path = path;
  plan.packing_path = case_path(path, top, "packing");
  plan.gas_case_path = case_path(path, top, "gas_case");
  const YAML::Node v = top["velocities"];
  if (!v || !v.IsSequence() || v.size() == 0) fail(path, "velocities", "required: a list of velocities [m/s]");
  for (std::size_t k = 0; k < v.size(); ++k) {
    double u = 0;
    try {
      u = v[k].as<double>();
    } catch (const YAML::Exception&) {
      fail(path, "velocities[" + std::to_string(k) + "]", "must be a number");
    }
    if (!(u > 0) || !std::isfinite(u)) fail(path, "velocities[" + std::to_string(k) + "]", "must be positive");
    if (std::find(plan.velocities.begin(), plan.velocities.end(), u) != plan.velocities.end() ||
        std::find_if(plan.velocities.begin(), plan.velocities.end(),
                     [&](double w) { return point_name(w) == point_name(u); }) != plan.velocities.end())
      fail(path, "velocities[" + std::to_string(k) + "]", "repeats an earlier velocity (to 10 um/s)");
    plan.velocities.push_back(u);
  }
  std::sort(plan.velocities.begin(), plan.velocities.end());
  plan.steady_window = positive_number(path, top, "steady_window", 0, true);
  plan.bubbling_threshold = positive_number(path, top, "bubbling_threshold", plan.bubbling_threshold, false);
  plan.weight_level = positive_number(path, top, "weight_level", plan.weight_level, false);

  plan.packing = load_case_file(plan.packing_path);
  plan.gas_case = load_case_file(plan.gas_case_path);
  if (plan.packing.gas.enabled) fail(path, "packing", plan.packing_path + " has a gas section; the pour is DEM only");
  if (!plan.gas_case.gas.enabled) fail(path, "gas_case", plan.gas_case_path + " has no gas section");
  if (!plan.gas_case.gas.sweep_velocities.empty())
    fail(path, "gas_case", plan.gas_case_path + " has a gas.sweep; each point holds one velocity");
  const std::string difference = packing_difference(plan.packing, plan.gas_case);
  if (!difference.empty())
    fail(path, "gas_case", plan.gas_case_path + " does not fit the packing: it differs in " + difference);
  return plan;
}

std::string point_name(double velocity) {
  char name[32];
  std::snprintf(name, sizeof name, "u_%.5f", velocity);
  return name;
}

std::string point_case_text(const ExperimentPlan& plan, double velocity) {
  YAML::Node c = YAML::Load(plan.gas_case.source_text);
  c["gas"]["superficial_velocity"] = velocity;
  c["name"] = (plan.gas_case.name.empty() ? std::string("point") : plan.gas_case.name) + "-" + point_name(velocity);
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << c;
  return std::string("# written by fluidize experiment from ") + plan.gas_case_path + "\n" + out.c_str() + "\n";
}

}  // namespace fluidize
