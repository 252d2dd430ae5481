#include "apps/experiment_plan.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

#include "apps/packing_start.hpp"
#include "fluid/fluidization_correlations.hpp"
#include "fluid/sphericity.hpp"
#include "io/case_file.hpp"

namespace fluidize {

namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& file, const std::string& key, const std::string& reason) {
  experiment_file_error(file, key, reason);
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

std::string correlation_words() { return "wen_yu, baeyens_geldart, ergun or paper_eq11"; }

// U_mf of the gas case's first particle kind by the named correlation (ergun and paper_eq11 at
// eps, 0 when eps is 0); -1 for an unknown name.
double correlation_umf(const CaseConfig& c, const std::string& name, double eps) {
  namespace corr = correlations;
  const CorrelationInputs in = correlation_inputs(c);
  if (name == "wen_yu") return corr::wen_yu_umf(in.powder, in.fluid, in.gravity);
  if (name == "baeyens_geldart") return corr::baeyens_geldart_umf(in.powder, in.fluid, in.gravity);
  if (name == "ergun") return eps > 0 ? corr::ergun_umf(in.powder, in.fluid, in.gravity, eps, in.sphericity) : 0;
  if (name == "paper_eq11") return eps > 0 ? corr::power_law_umf(in.powder, in.fluid, in.gravity, eps, in.aspect_ratio) : 0;
  return -1;
}

// A case's text as a point's or the ramp's case.yaml, from the gas case's modified YAML.
std::string case_text(const ExperimentPlan& plan, YAML::Node c, const std::string& suffix) {
  c["name"] = (plan.gas_case.name.empty() ? std::string("point") : plan.gas_case.name) + "-" + suffix;
  return std::string("# written by fluidize experiment from ") + plan.gas_case_path + "\n" + case_yaml(c);
}

}  // namespace

void experiment_file_error(const std::string& file, const std::string& key, const std::string& reason) {
  throw ExperimentFileError(file + ": " + key + ": " + reason);
}

CorrelationInputs correlation_inputs(const CaseConfig& c) {
  const ParticleKindConfig& kind = c.particles.front();
  const Shape& s = c.derived.shapes.front();
  return {{kind.diameter, kind.density},
          {c.gas.density, c.gas.viscosity},
          norm(c.gravity),
          spheroid_sphericity(s.semi_axes.x, s.semi_axes.z),
          kind.aspect_ratio};
}

namespace {

// The velocities of a series: absolute, or multiples of its gas case's correlation U_mf.
void read_velocities(const std::string& path, const YAML::Node& top, ExperimentPlan& plan) {
  const bool relative = static_cast<bool>(top["velocities_over_umf"]);
  const std::string list = relative ? "velocities_over_umf" : "velocities";
  double scale = 1;
  if (relative) {
    const YAML::Node c = top["umf_correlation"];
    if (!c || !c.IsScalar()) fail(path, "umf_correlation", "required with velocities_over_umf: " + correlation_words());
    plan.umf_correlation = c.as<std::string>();
    const double eps = top["umf_porosity"] ? positive_number(path, top, "umf_porosity", 0, true) : 0;
    if (top["umf_porosity"] && !(eps < 1)) fail(path, "umf_porosity", "must be below 1");
    scale = correlation_umf(plan.gas_case, plan.umf_correlation, eps);
    if (scale < 0) fail(path, "umf_correlation", "'" + plan.umf_correlation + "' is not one of " + correlation_words());
    if (scale == 0) fail(path, "umf_porosity", "required with umf_correlation " + plan.umf_correlation);
    plan.umf_scale = scale;
  }
  const YAML::Node v = top[list];
  if (!v.IsSequence() || v.size() == 0) fail(path, list, "a list of numbers");
  for (std::size_t k = 0; k < v.size(); ++k) {
    double u = 0;
    try {
      u = v[k].as<double>() * scale;
    } catch (const YAML::Exception&) {
      fail(path, list + "[" + std::to_string(k) + "]", "must be a number");
    }
    if (!(u > 0) || !std::isfinite(u)) fail(path, list + "[" + std::to_string(k) + "]", "must be positive");
    if (std::find_if(plan.velocities.begin(), plan.velocities.end(),
                     [&](double w) { return point_name(w) == point_name(u); }) != plan.velocities.end())
      fail(path, list + "[" + std::to_string(k) + "]", "repeats an earlier velocity (to 10 um/s)");
    plan.velocities.push_back(u);
  }
  std::sort(plan.velocities.begin(), plan.velocities.end());
}

// The checks of a series' two cases against each other.
void check_cases(const std::string& path, const ExperimentPlan& plan) {
  const std::string in = plan.series.empty() ? "" : " (series " + plan.series + ")";
  if (plan.packing.gas.enabled) fail(path, "packing", plan.packing_path + " has a gas section; the pour is DEM only");
  if (!plan.gas_case.gas.enabled) fail(path, "gas_case", plan.gas_case_path + " has no gas section");
  if (!plan.gas_case.gas.sweep_velocities.empty())
    fail(path, "gas_case", plan.gas_case_path + " has a gas.sweep; each point holds one velocity");
  const std::string difference = packing_difference(plan.packing, plan.gas_case);
  if (!difference.empty())
    fail(path, "gas_case", plan.gas_case_path + in + " does not fit the packing: it differs in " + difference);
  if (plan.ramp && plan.velocities.size() < 2) fail(path, "velocities", "a ramp needs two velocities or more");
}

}  // namespace

Experiment read_experiment(const std::string& path) {
  YAML::Node top;
  try {
    top = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ExperimentFileError(path + ": cannot read the experiment file");
  } catch (const YAML::Exception& e) {
    throw ExperimentFileError(path + ": line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!top.IsMap()) throw ExperimentFileError(path + ": an experiment file is a map of keys");
  const std::set<std::string> known{"packing",       "gas_case",           "velocities",   "velocities_over_umf",
                                    "umf_correlation", "umf_porosity",     "steady_window", "bubbling_threshold",
                                    "bubble_fraction_threshold", "weight_level", "protocol", "ramp_hold", "grid",
                                    "snapshot_interval"};
  for (const auto& item : top) {
    const std::string key = item.first.as<std::string>();
    if (!known.count(key))
      fail(path, key, "unknown key (known: packing, gas_case, velocities or velocities_over_umf with umf_correlation "
                      "and umf_porosity, steady_window, bubbling_threshold, bubble_fraction_threshold, weight_level, "
                      "protocol, ramp_hold, grid, snapshot_interval)");
  }
  ExperimentPlan common;
  common.path = path;
  common.packing_path = case_path(path, top, "packing");
  common.gas_case_path = case_path(path, top, "gas_case");
  common.packing = load_case_file(common.packing_path);
  common.gas_case = load_case_file(common.gas_case_path);
  if (static_cast<bool>(top["velocities"]) == static_cast<bool>(top["velocities_over_umf"]))
    fail(path, "velocities", "give either velocities [m/s] or velocities_over_umf (multiples of umf_correlation's)");
  common.steady_window = positive_number(path, top, "steady_window", 0, true);
  common.bubbling_threshold = positive_number(path, top, "bubbling_threshold", common.bubbling_threshold, false);
  common.bubble_fraction_threshold =
      positive_number(path, top, "bubble_fraction_threshold", common.bubble_fraction_threshold, false);
  common.weight_level = positive_number(path, top, "weight_level", common.weight_level, false);
  common.snapshot_interval = positive_number(path, top, "snapshot_interval", 0, false);
  if (const YAML::Node p = top["protocol"]) {
    const std::string protocol = p.IsScalar() ? p.as<std::string>() : "";
    if (protocol != "points" && protocol != "ramp")
      fail(path, "protocol", "must be points (a run per velocity) or ramp (one run up and down), got '" + protocol + "'");
    common.ramp = protocol == "ramp";
  }
  if (common.ramp) {
    common.ramp_hold = positive_number(path, top, "ramp_hold", 0, true);
    if (common.ramp_hold < 2 * common.steady_window)
      fail(path, "ramp_hold", "must be at least two steady windows (2 x steady_window)");
  } else if (top["ramp_hold"]) {
    fail(path, "ramp_hold", "only with protocol: ramp");
  }

  Experiment experiment;
  experiment.path = path;
  std::vector<GridPoint> grid = read_grid(path, top["grid"]);
  experiment.grid = !grid.empty();
  if (grid.empty()) grid.emplace_back();
  for (const GridPoint& point : grid) {
    ExperimentPlan plan = common;
    if (experiment.grid) {
      plan.series = series_name(point);
      const std::string in = " (series " + plan.series + ")";
      plan.packing_text = apply_grid_point(path, "packing", common.packing.source_text, point);
      plan.packing = parse_case(plan.packing_text, plan.packing_path + in);
      plan.gas_case = parse_case(apply_grid_point(path, "gas_case", common.gas_case.source_text, point),
                                 plan.gas_case_path + in);
    }
    read_velocities(path, top, plan);
    check_cases(path, plan);
    experiment.series.push_back(std::move(plan));
  }
  return experiment;
}

std::string series_directory(const std::string& dir, const ExperimentPlan& plan) {
  return plan.series.empty() ? dir : (fs::path(dir) / "series" / plan.series).string();
}

std::string ramp_case_text(const ExperimentPlan& plan) {
  YAML::Node c = YAML::Load(plan.gas_case.source_text);
  c["gas"].remove("superficial_velocity");
  // Each level held until steady by the experiment's window (unless the gas case has a gas.hold),
  // at most ramp_hold.
  if (!c["gas"]["hold"]) c["gas"]["hold"]["steady_window"] = plan.steady_window;
  std::vector<double> levels(plan.velocities);
  levels.insert(levels.end(), plan.velocities.rbegin() + 1, plan.velocities.rend());
  YAML::Node sweep;
  for (double u : levels) sweep["velocities"].push_back(u);
  sweep["hold_time"] = plan.ramp_hold;
  c["gas"]["sweep"] = sweep;
  // The sweep ends the run; end_time only bounds it, with room for the rounding to gas steps.
  c["time"]["end_time"] = 2 * plan.ramp_hold * static_cast<double>(levels.size());
  if (plan.snapshot_interval > 0) c["output"]["snapshot_interval"] = plan.snapshot_interval;
  return case_text(plan, c, "ramp");
}

std::string point_name(double velocity) {
  char name[32];
  std::snprintf(name, sizeof name, "u_%.5f", velocity);
  return name;
}

std::string point_case_text(const ExperimentPlan& plan, double velocity) {
  YAML::Node c = YAML::Load(plan.gas_case.source_text);
  c["gas"]["superficial_velocity"] = velocity;
  // Held until steady by the experiment's own window, unless the gas case says otherwise.
  if (!c["gas"]["hold"]) c["gas"]["hold"]["steady_window"] = plan.steady_window;
  if (plan.snapshot_interval > 0) c["output"]["snapshot_interval"] = plan.snapshot_interval;
  return case_text(plan, c, point_name(velocity));
}

}  // namespace fluidize
