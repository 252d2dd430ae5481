#include "apps/experiment_grid.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>

#include "apps/experiment_plan.hpp"

namespace fluidize {

namespace {

[[noreturn]] void fail(const std::string& file, const std::string& key, const std::string& reason) {
  experiment_file_error(file, key, reason);
}

std::vector<double> grid_values(const std::string& file, const YAML::Node& grid, const std::string& key,
                                bool zero_allowed) {
  std::vector<double> out;
  const YAML::Node n = grid[key];
  if (!n) return out;
  if (!n.IsSequence() || n.size() == 0) fail(file, "grid." + key, "a list of numbers");
  for (std::size_t k = 0; k < n.size(); ++k) {
    const std::string where = "grid." + key + "[" + std::to_string(k) + "]";
    double v = 0;
    try {
      v = n[k].as<double>();
    } catch (const YAML::Exception&) {
      fail(file, where, "must be a number");
    }
    if (!std::isfinite(v) || v < 0 || (v == 0 && !zero_allowed))
      fail(file, where, zero_allowed ? "must be 0 or positive" : "must be positive");
    for (double w : out)
      if (w == v) fail(file, where, "repeats an earlier value");
    out.push_back(v);
  }
  return out;
}

// A length key of the case scaled by s, where the case gives it.
void scale_length(YAML::Node section, const char* key, double s) {
  if (section && section.IsMap() && section[key]) section[key] = section[key].as<double>() * s;
}

std::string compact(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", v);
  return text;
}

}  // namespace

std::vector<GridPoint> read_grid(const std::string& file, const YAML::Node& grid) {
  if (!grid) return {};
  if (!grid.IsMap()) fail(file, "grid", "a map of aspect_ratios, diameters and hamaker_constants");
  for (const auto& item : grid) {
    const std::string key = item.first.as<std::string>();
    if (key != "aspect_ratios" && key != "diameters" && key != "hamaker_constants")
      fail(file, "grid." + key, "unknown key (known: aspect_ratios, diameters, hamaker_constants)");
  }
  const std::vector<double> alphas = grid_values(file, grid, "aspect_ratios", false);
  const std::vector<double> sizes = grid_values(file, grid, "diameters", false);
  const std::vector<double> hamakers = grid_values(file, grid, "hamaker_constants", true);
  if (alphas.empty() && sizes.empty() && hamakers.empty()) fail(file, "grid", "give at least one list");
  std::vector<GridPoint> points;
  const std::vector<double> one{0};
  for (double d : sizes.empty() ? one : sizes)
    for (double a_h : hamakers.empty() ? one : hamakers)
      for (double alpha : alphas.empty() ? one : alphas) {
        GridPoint p;
        p.has_aspect_ratio = !alphas.empty(), p.aspect_ratio = alpha;
        p.has_diameter = !sizes.empty(), p.diameter = d;
        p.has_hamaker = !hamakers.empty(), p.hamaker = a_h;
        points.push_back(p);
      }
  return points;
}

std::string series_name(const GridPoint& p) {
  std::string name;
  auto add = [&](const std::string& part) { name += (name.empty() ? "" : "-") + part; };
  if (p.has_aspect_ratio) add("alpha_" + compact(p.aspect_ratio));
  if (p.has_diameter) add("d_" + compact(p.diameter * 1e6) + "um");
  if (p.has_hamaker) add("A_" + compact(p.hamaker));
  return name;
}

std::string apply_grid_point(const std::string& file, const std::string& role, const std::string& case_text,
                             const GridPoint& p) {
  YAML::Node c = YAML::Load(case_text);
  YAML::Node kinds = c["particles"];
  if (!kinds || !kinds.IsSequence() || kinds.size() != 1 || !kinds[0]["diameter"] || kinds[0]["semi_axes"])
    fail(file, "grid", "the " + role + " case must have one particle kind, given by diameter");
  YAML::Node kind = kinds[0];
  if (p.has_aspect_ratio) kind["aspect_ratio"] = p.aspect_ratio;
  if (p.has_hamaker) c["material"]["hamaker_constant"] = p.hamaker;
  if (p.has_diameter) {
    if (c["time"] && c["time"]["dt"])
      fail(file, "grid.diameters", "the " + role + " case gives time.dt; leave it out, so that each size gets its own step");
    const double s = p.diameter / kind["diameter"].as<double>();
    kind["diameter"] = p.diameter;
    for (const char* key : {"width", "thickness", "height"}) scale_length(c["domain"], key, s);
    for (const char* key : {"region_bottom", "region_top"}) scale_length(c["insertion"], key, s);
    scale_length(c["material"], "rolling_friction", s);
    for (const char* key : {"probe_height", "inlet_length_scale"}) scale_length(c["gas"], key, s);
  }
  return case_yaml(c);
}

std::string case_yaml(const YAML::Node& c) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);  // every double read back as written
  out << c;
  return out.c_str() + std::string("\n");
}

}  // namespace fluidize
