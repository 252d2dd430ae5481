#include "apps/experiment_results.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <locale>
#include <map>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "apps/gas_run_report.hpp"
#include "io/file_write.hpp"
#include "io/json_writer.hpp"

namespace fluidize {

namespace {

// The columns of a CSV file by name.
std::map<std::string, std::vector<double>> read_columns(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("'" + path + "': cannot read the point's time series");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::istringstream header(line);
  for (std::string name; std::getline(header, name, ',');) names.push_back(name);
  std::map<std::string, std::vector<double>> columns;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    row.imbue(std::locale::classic());
    std::vector<double> values;
    for (std::string cell; std::getline(row, cell, ',');) values.push_back(std::strtod(cell.c_str(), nullptr));
    if (values.size() != names.size()) continue;  // a row cut short by a crash
    for (std::size_t k = 0; k < names.size(); ++k) columns[names[k]].push_back(values[k]);
  }
  return columns;
}

const std::vector<double>& column(const std::map<std::string, std::vector<double>>& c, const std::string& name,
                                  const std::string& path) {
  const auto it = c.find(name);
  if (it == c.end()) throw std::runtime_error("'" + path + "': no column '" + name + "'");
  return it->second;
}

double window_mean(const std::vector<double>& t, const std::vector<double>& x, double begin) {
  double sum = 0;
  int n = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= begin) sum += x[i], ++n;
  return n ? sum / n : 0;
}

}  // namespace

std::string number(double v) {
  std::ostringstream os;
  os.imbue(std::locale::classic());
  os.precision(6);
  os << v;
  return os.str();
}

double buoyant_weight_per_area(const CaseConfig& c) {
  return bed_weight(c).buoyant / (c.domain.width * c.domain.thickness);
}

namespace {

// The rows with the gas on, the columns the results use.
struct GasSeries {
  std::vector<double> t, velocity, dp, coordination, floor_z, wall_z, height, porosity, bubbles;
  void push(const GasSeries& from, std::size_t i) {
    t.push_back(from.t[i]), velocity.push_back(from.velocity[i]), dp.push_back(from.dp[i]);
    coordination.push_back(from.coordination[i]), floor_z.push_back(from.floor_z[i]);
    wall_z.push_back(from.wall_z[i]), height.push_back(from.height[i]), porosity.push_back(from.porosity[i]);
    bubbles.push_back(from.bubbles[i]);
  }
};

GasSeries read_gas_series(const std::string& path) {
  const auto columns = read_columns(path);
  const auto& active = column(columns, "gas_active", path);
  const std::vector<const std::vector<double>*> c{
      &column(columns, "time", path),          &column(columns, "superficial_velocity", path),
      &column(columns, "pressure_drop_dynamic", path), &column(columns, "mean_coordination", path),
      &column(columns, "floor_force_z", path), &column(columns, "wall_force_z", path),
      &column(columns, "bed_height", path),    &column(columns, "bed_porosity", path)};
  // Runs older than the bubble fraction's column have none: NaN, "not measured".
  const auto bubbles = columns.find("bubble_fraction");
  GasSeries all{*c[0], *c[1], *c[2], *c[3], *c[4], *c[5], *c[6], *c[7],
                bubbles != columns.end() ? bubbles->second : std::vector<double>(active.size(), std::nan(""))},
      gas;
  for (std::size_t i = 0; i < active.size(); ++i)
    if (active[i] != 0) gas.push(all, i);
  return gas;
}

PointResult statistics_of(const GasSeries& g, double velocity, const std::string& branch, const ExperimentPlan& plan) {
  const SteadyCriterion criterion{plan.steady_window};
  PointResult r;
  r.velocity = velocity;
  r.branch = branch;
  r.pressure = steady_window(g.t, g.dp, criterion);
  r.coordination = steady_window(g.t, g.coordination, criterion);
  // As summary.json reports them: over the weight, the gas force including the buoyancy.
  const double weight = bed_weight(plan.gas_case).weight;
  const double begin = r.pressure.begin;
  const double floor = window_mean(g.t, g.floor_z, begin);
  r.floor_share = floor / weight;
  r.wall_share = (window_mean(g.t, g.wall_z, begin) - floor) / weight;  // wall_force_z includes the floor
  r.bed_height = window_mean(g.t, g.height, begin);
  r.bed_porosity = window_mean(g.t, g.porosity, begin);
  r.bubble_fraction = window_mean(g.t, g.bubbles, begin);
  r.gas_time = g.t.empty() ? 0.0 : g.t.back() - g.t.front();
  return r;
}

}  // namespace

double logged_wall_time(const std::string& run_log) {
  std::ifstream in(run_log);
  double total = 0;
  const std::string after = " after ", wall = " s wall";
  for (std::string line; std::getline(in, line);) {
    const std::size_t end = line.rfind(wall), begin = line.rfind(after, end);
    if (line.rfind("fluidize: ", 0) != 0 || end == std::string::npos || begin == std::string::npos) continue;
    total += std::strtod(line.c_str() + begin + after.size(), nullptr);
  }
  return total;
}

PointResult point_result(const std::string& path, double velocity, const ExperimentPlan& plan) {
  PointResult r = statistics_of(read_gas_series(path), velocity, "points", plan);
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  r.wall_time = logged_wall_time((dir / "run.log").string());
  try {
    r.status = YAML::LoadFile((dir / "summary.json").string())["status"].as<std::string>();  // JSON is YAML
  } catch (const YAML::Exception&) {
    r.status = "unknown";
  }
  return r;
}

std::vector<PointResult> ramp_results(const std::string& path, const ExperimentPlan& plan) {
  const GasSeries g = read_gas_series(path);
  std::vector<PointResult> levels;
  const std::size_t rising = plan.velocities.size();
  for (std::size_t begin = 0; begin < g.t.size();) {
    std::size_t end = begin;
    while (end < g.t.size() && g.velocity[end] == g.velocity[begin]) ++end;
    GasSeries level;
    for (std::size_t i = begin; i < end; ++i) level.push(g, i);
    levels.push_back(statistics_of(level, g.velocity[begin], levels.size() < rising ? "up" : "down", plan));
    levels.back().status = "ramp";
    begin = end;
  }
  // One run: its cost goes in the first level's row.
  if (!levels.empty())
    levels.front().wall_time = logged_wall_time((std::filesystem::path(path).parent_path() / "run.log").string());
  return levels;
}

SeriesResult summarize_series(const ExperimentPlan& plan, const std::vector<PointResult>& points) {
  namespace corr = correlations;
  SeriesResult r;
  r.series = plan.series;
  r.points = static_cast<int>(points.size());
  r.weight_per_area = buoyant_weight_per_area(plan.gas_case);
  r.inputs = correlation_inputs(plan.gas_case);
  r.hamaker = plan.gas_case.material.hamaker_constant;
  std::vector<CurvePoint> curve, rising, falling;
  std::vector<OnsetSample> bubbles, rising_bubbles;
  auto curve_point = [](const PointResult& p) {
    return CurvePoint{p.velocity, p.pressure.mean, p.pressure.standard_deviation};
  };
  for (const PointResult& p : points) {
    r.points_wall_time += p.wall_time;
    const bool measured = !std::isnan(p.bubble_fraction);
    if (p.branch == "points") {
      curve.push_back(curve_point(p));
      if (measured) bubbles.push_back({p.velocity, p.bubble_fraction});
    }
    if (p.branch == "up") {
      rising.push_back(curve_point(p));
      if (measured) rising_bubbles.push_back({p.velocity, p.bubble_fraction});
    }
    if (p.branch == "down") falling.push_back(curve_point(p));
  }
  // A ramp: U_mf from the decreasing branch (the increasing one carries the packing's history),
  // U_mb from the increasing one; the increasing branch's U_mf is reported beside.
  if (!rising.empty()) falling.push_back(rising.back());  // the top level belongs to both branches
  r.ramp = !rising.empty();
  r.umf = minimum_fluidization(r.ramp ? falling : curve, r.weight_per_area, plan.weight_level);
  r.umb = minimum_bubbling(r.ramp ? rising : curve, plan.bubbling_threshold);
  r.umb_porosity = threshold_onset(r.ramp ? rising_bubbles : bubbles, plan.bubble_fraction_threshold);
  if ((r.ramp ? rising_bubbles : bubbles).empty()) r.umb_porosity.note = "not measured (no bubble_fraction column)";
  r.umf_rising = minimum_fluidization(rising, r.weight_per_area, plan.weight_level);
  // The correlations for the first particle kind, at the porosity of the last fixed-bed point.
  r.eps_mf = points.empty() ? 0 : points.front().bed_porosity;
  double eps_velocity = 0;
  for (const PointResult& p : points)
    if (r.umf.found && p.branch != "up" && p.velocity <= r.umf.bracket_low && p.velocity >= eps_velocity)
      r.eps_mf = p.bed_porosity, eps_velocity = p.velocity;
  const CorrelationInputs& in = r.inputs;
  r.wen_yu = corr::wen_yu_umf(in.powder, in.fluid, in.gravity);
  r.ergun = corr::ergun_umf(in.powder, in.fluid, in.gravity, r.eps_mf, in.sphericity);
  r.baeyens_geldart = corr::baeyens_geldart_umf(in.powder, in.fluid, in.gravity);
  r.eq11 = corr::power_law_umf(in.powder, in.fluid, in.gravity, r.eps_mf, in.aspect_ratio);
  r.abrahamsen_geldart = corr::abrahamsen_geldart_umb(in.powder, in.fluid);
  r.group = corr::geldart_group(in.powder, in.fluid, in.gravity);
  return r;
}

namespace {

JsonObject bubbling_json(const MinimumBubbling& b, double threshold) {
  JsonObject o;
  o.set("found", b.found).set("note", b.note).set("velocity_m_s", b.velocity);
  o.set("bracket_m_s", std::vector<double>{b.bracket_low, b.bracket_high}).set("threshold", threshold);
  return o;
}

}  // namespace

SeriesResult write_results(const std::string& directory, const ExperimentPlan& plan,
                           const std::vector<PointResult>& points) {
  const SeriesResult r = summarize_series(plan, points);
  const double w = r.weight_per_area;
  std::ostringstream csv;
  csv << "branch,velocity_m_s,pressure_drop_Pa,pressure_drop_std_Pa,drop_over_weight,fluctuation,steady,window_begin_s,"
         "window_end_s,coordination,coordination_steady,floor_share,side_wall_share,bed_height_m,bed_porosity,"
         "bubble_fraction,gas_time_s,status,wall_time_s\n";
  for (const PointResult& p : points) {
    const SteadyWindow& s = p.pressure;
    csv << p.branch << ',' << number(p.velocity) << ',' << number(s.mean) << ',' << number(s.standard_deviation) << ','
        << number(s.mean / w) << ',' << number(relative_fluctuation({p.velocity, s.mean, s.standard_deviation})) << ','
        << (s.steady ? 1 : 0) << ',' << number(s.begin) << ',' << number(s.end) << ',' << number(p.coordination.mean)
        << ',' << (p.coordination.steady ? 1 : 0) << ',' << number(p.floor_share) << ',' << number(p.wall_share)
        << ',' << number(p.bed_height) << ',' << number(p.bed_porosity) << ',' << number(p.bubble_fraction) << ','
        << number(p.gas_time) << ',' << p.status << ',' << number(p.wall_time) << '\n';
  }
  write_file_atomically((std::filesystem::path(directory) / "results.csv").string(), csv.str());

  const MinimumFluidization& mf = r.umf;
  const MinimumBubbling& mb = r.umb;
  JsonObject umf;
  umf.set("found", mf.found).set("note", mf.note).set("velocity_m_s", mf.velocity);
  umf.set("bracket_m_s", std::vector<double>{mf.bracket_low, mf.bracket_high}).set("plateau_over_weight", mf.plateau);
  umf.set("fixed_bed_linear_s_m", mf.fixed_bed_linear).set("fixed_bed_quadratic_s2_m2", mf.fixed_bed_quadratic);
  umf.set("weight_level", plan.weight_level).set("reaches_weight", mf.reaches_weight);
  umf.set("weight_velocity_m_s", mf.weight_velocity);
  JsonObject c;
  c.set("porosity_used", r.eps_mf).set("sphericity", r.inputs.sphericity);
  c.set("wen_yu_umf_m_s", r.wen_yu).set("ergun_umf_m_s", r.ergun).set("baeyens_geldart_umf_m_s", r.baeyens_geldart);
  c.set("paper_eq11_umf_m_s", r.eq11).set("abrahamsen_geldart_umb_m_s", r.abrahamsen_geldart);
  c.set("geldart_group", r.group);
  JsonObject out;
  out.set("experiment", plan.path).set("series", plan.series).set("points", r.points);
  out.set("bed_buoyant_weight_per_area_Pa", w).set("aspect_ratio", r.inputs.aspect_ratio);
  out.set("diameter_m", r.inputs.powder.diameter).set("hamaker_J", r.hamaker);
  out.set("protocol", r.ramp ? "ramp (U_mf from the decreasing branch, U_mb from the increasing)" : "points");
  out.set("umf", umf).set("umb", bubbling_json(mb, plan.bubbling_threshold));
  out.set("umb_porosity_field", bubbling_json(r.umb_porosity, plan.bubble_fraction_threshold));
  if (r.ramp)
    out.set("umf_increasing_branch", JsonObject()
                                         .set("found", r.umf_rising.found)
                                         .set("velocity_m_s", r.umf_rising.velocity)
                                         .set("plateau_over_weight", r.umf_rising.plateau));
  out.set("fluidization_index", r.index());
  out.set("fluidization_index_porosity_field", r.index_porosity_field());
  out.set("correlations", c);
  write_file_atomically((std::filesystem::path(directory) / "results.json").string(), out.dump() + "\n");
  return r;
}

std::string SeriesResult::text() const {
  std::ostringstream t;
  if (!series.empty()) t << "series " << series << ": ";
  t << "points: " << points << ", bed weight per area " << number(weight_per_area) << " Pa\n";
  t << "U_mf: " << (umf.found ? number(umf.velocity) + " m/s (between " + number(umf.bracket_low) + " and " +
                                    number(umf.bracket_high) + ", plateau " + number(umf.plateau) + " of the weight)"
                              : "not found (" + umf.note + ")")
    << "\n";
  t << "U_mb: " << (umb.found ? number(umb.velocity) + " m/s" : "not found (" + umb.note + ")")
    << "; by the porosity field "
    << (umb_porosity.found ? number(umb_porosity.velocity) + " m/s" : "not found (" + umb_porosity.note + ")") << "\n";
  t << "correlations at eps " << number(eps_mf) << ": Wen-Yu " << number(wen_yu) << ", Ergun " << number(ergun)
    << ", Baeyens-Geldart " << number(baeyens_geldart) << ", eq. 11 " << number(eq11)
    << " m/s; Abrahamsen-Geldart U_mb " << number(abrahamsen_geldart) << " m/s (group " << group << ")\n";
  return t.str();
}

}  // namespace fluidize
