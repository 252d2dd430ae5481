#include "apps/experiment_results.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <locale>
#include <map>
#include <sstream>
#include <stdexcept>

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

std::string number(double v) {
  std::ostringstream os;
  os.imbue(std::locale::classic());
  os.precision(6);
  os << v;
  return os.str();
}

}  // namespace

double buoyant_weight_per_area(const CaseConfig& c) {
  return bed_weight(c).buoyant / (c.domain.width * c.domain.thickness);
}

namespace {

// The rows with the gas on, the columns the results use.
struct GasSeries {
  std::vector<double> t, velocity, dp, coordination, floor_z, wall_z, height, porosity;
  void push(const GasSeries& from, std::size_t i) {
    t.push_back(from.t[i]), velocity.push_back(from.velocity[i]), dp.push_back(from.dp[i]);
    coordination.push_back(from.coordination[i]), floor_z.push_back(from.floor_z[i]);
    wall_z.push_back(from.wall_z[i]), height.push_back(from.height[i]), porosity.push_back(from.porosity[i]);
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
  GasSeries all{*c[0], *c[1], *c[2], *c[3], *c[4], *c[5], *c[6], *c[7]}, gas;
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
  return r;
}

}  // namespace

PointResult point_result(const std::string& path, double velocity, const ExperimentPlan& plan) {
  return statistics_of(read_gas_series(path), velocity, "points", plan);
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
    begin = end;
  }
  return levels;
}

std::string write_results(const std::string& directory, const ExperimentPlan& plan,
                          const std::vector<PointResult>& points) {
  namespace corr = correlations;
  const double w = buoyant_weight_per_area(plan.gas_case);
  std::ostringstream csv;
  csv << "branch,velocity_m_s,pressure_drop_Pa,pressure_drop_std_Pa,drop_over_weight,fluctuation,steady,window_begin_s,"
         "window_end_s,coordination,coordination_steady,floor_share,side_wall_share,bed_height_m,bed_porosity\n";
  std::vector<CurvePoint> curve;
  for (const PointResult& p : points) {
    const SteadyWindow& s = p.pressure;
    csv << p.branch << ',' << number(p.velocity) << ',' << number(s.mean) << ',' << number(s.standard_deviation) << ','
        << number(s.mean / w) << ',' << number(relative_fluctuation({p.velocity, s.mean, s.standard_deviation})) << ','
        << (s.steady ? 1 : 0) << ',' << number(s.begin) << ',' << number(s.end) << ',' << number(p.coordination.mean)
        << ',' << (p.coordination.steady ? 1 : 0) << ',' << number(p.floor_share) << ',' << number(p.wall_share)
        << ',' << number(p.bed_height) << ',' << number(p.bed_porosity) << '\n';
    if (p.branch == "points") curve.push_back({p.velocity, s.mean, s.standard_deviation});
  }
  // A ramp: U_mf from the decreasing branch (the increasing one carries the packing's history),
  // U_mb from the increasing one; the increasing branch's U_mf is reported beside.
  std::vector<CurvePoint> rising, falling;
  for (const PointResult& p : points) {
    if (p.branch == "up") rising.push_back({p.velocity, p.pressure.mean, p.pressure.standard_deviation});
    if (p.branch == "down") falling.push_back({p.velocity, p.pressure.mean, p.pressure.standard_deviation});
  }
  if (!rising.empty()) falling.push_back(rising.back());  // the top level belongs to both branches
  write_file_atomically((std::filesystem::path(directory) / "results.csv").string(), csv.str());

  const bool ramp = !rising.empty();
  const MinimumFluidization mf = minimum_fluidization(ramp ? falling : curve, w, plan.weight_level);
  const MinimumBubbling mb = minimum_bubbling(ramp ? rising : curve, plan.bubbling_threshold);
  const MinimumFluidization mf_rising = minimum_fluidization(rising, w, plan.weight_level);
  // The correlations for the first particle kind, at the porosity of the last fixed-bed point.
  const CorrelationInputs in = correlation_inputs(plan.gas_case);
  double eps_mf = points.empty() ? 0 : points.front().bed_porosity, eps_velocity = 0;
  for (const PointResult& p : points)
    if (mf.found && p.branch != "up" && p.velocity <= mf.bracket_low && p.velocity >= eps_velocity)
      eps_mf = p.bed_porosity, eps_velocity = p.velocity;
  const double wen_yu = corr::wen_yu_umf(in.powder, in.fluid, in.gravity);
  const double ergun = corr::ergun_umf(in.powder, in.fluid, in.gravity, eps_mf, in.sphericity);
  const double baeyens_geldart = corr::baeyens_geldart_umf(in.powder, in.fluid, in.gravity);
  const double eq11 = corr::power_law_umf(in.powder, in.fluid, in.gravity, eps_mf, in.aspect_ratio);
  const double abrahamsen_geldart = corr::abrahamsen_geldart_umb(in.powder, in.fluid);
  const std::string group = corr::geldart_group(in.powder, in.fluid, in.gravity);

  JsonObject umf;
  umf.set("found", mf.found).set("note", mf.note).set("velocity_m_s", mf.velocity);
  umf.set("bracket_m_s", std::vector<double>{mf.bracket_low, mf.bracket_high}).set("plateau_over_weight", mf.plateau);
  umf.set("fixed_bed_linear_s_m", mf.fixed_bed_linear).set("fixed_bed_quadratic_s2_m2", mf.fixed_bed_quadratic);
  umf.set("weight_level", plan.weight_level).set("reaches_weight", mf.reaches_weight);
  umf.set("weight_velocity_m_s", mf.weight_velocity);
  JsonObject umb;
  umb.set("found", mb.found).set("note", mb.note).set("velocity_m_s", mb.velocity);
  umb.set("bracket_m_s", std::vector<double>{mb.bracket_low, mb.bracket_high});
  umb.set("threshold", plan.bubbling_threshold);
  JsonObject c;
  c.set("porosity_used", eps_mf).set("sphericity", in.sphericity);
  c.set("wen_yu_umf_m_s", wen_yu).set("ergun_umf_m_s", ergun).set("baeyens_geldart_umf_m_s", baeyens_geldart);
  c.set("paper_eq11_umf_m_s", eq11).set("abrahamsen_geldart_umb_m_s", abrahamsen_geldart);
  c.set("geldart_group", group);
  JsonObject out;
  out.set("experiment", plan.path).set("points", static_cast<int>(points.size()));
  out.set("bed_buoyant_weight_per_area_Pa", w).set("aspect_ratio", in.aspect_ratio);
  out.set("diameter_m", in.powder.diameter);
  out.set("protocol", ramp ? "ramp (U_mf from the decreasing branch, U_mb from the increasing)" : "points");
  out.set("umf", umf).set("umb", umb);
  if (ramp)
    out.set("umf_increasing_branch", JsonObject()
                                         .set("found", mf_rising.found)
                                         .set("velocity_m_s", mf_rising.velocity)
                                         .set("plateau_over_weight", mf_rising.plateau));
  out.set("fluidization_index", mf.found && mb.found ? mb.velocity / mf.velocity : 0.0);
  out.set("correlations", c);
  write_file_atomically((std::filesystem::path(directory) / "results.json").string(), out.dump() + "\n");

  std::ostringstream text;
  text << "points: " << points.size() << ", bed weight per area " << number(w) << " Pa\n";
  text << "U_mf: " << (mf.found ? number(mf.velocity) + " m/s (between " + number(mf.bracket_low) + " and " +
                                      number(mf.bracket_high) + ", plateau " + number(mf.plateau) + " of the weight)"
                                : "not found (" + mf.note + ")")
       << "\n";
  text << "U_mb: " << (mb.found ? number(mb.velocity) + " m/s" : "not found (" + mb.note + ")") << "\n";
  text << "correlations at eps " << number(eps_mf) << ": Wen-Yu " << number(wen_yu) << ", Ergun " << number(ergun)
       << ", Baeyens-Geldart " << number(baeyens_geldart) << ", eq. 11 " << number(eq11)
       << " m/s; Abrahamsen-Geldart U_mb " << number(abrahamsen_geldart) << " m/s (group " << group << ")\n";
  return text.str();
}

}  // namespace fluidize
