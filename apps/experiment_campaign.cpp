#include "apps/experiment_campaign.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "io/file_write.hpp"
#include "io/json_writer.hpp"

namespace fluidize {

namespace {

// The U_mf values the fit takes: each series whose U_mf was found.
std::vector<UmfSample> fit_samples(const std::vector<CampaignRow>& rows) {
  std::vector<UmfSample> samples;
  for (const CampaignRow& row : rows) {
    const SeriesResult& r = row.result;
    if (!r.umf.found) continue;
    const CorrelationInputs& in = r.inputs;
    samples.push_back({r.umf.velocity, r.eps_mf, in.aspect_ratio, in.powder.diameter,
                       in.powder.density - in.fluid.density, in.fluid.viscosity, in.gravity});
  }
  return samples;
}

}  // namespace

CampaignRow packing_measurements(const std::string& packing_dir, const SeriesResult& result) {
  CampaignRow row{result, std::nan(""), std::nan(""),
                  logged_wall_time((std::filesystem::path(packing_dir) / "run.log").string())};
  const std::filesystem::path summary = std::filesystem::path(packing_dir) / "summary.json";
  if (!std::filesystem::exists(summary)) return row;
  try {
    const YAML::Node s = YAML::LoadFile(summary.string());  // JSON is YAML
    const YAML::Node p = s["packing"];
    if (p && p["valid"] && p["valid"].as<bool>()) {
      row.packed_porosity = p["porosity"].as<double>();
      row.packed_coordination = p["coordination_number"].as<double>();
    }
  } catch (const YAML::Exception&) {
    // A summary being rewritten or damaged: reported as not poured yet.
  }
  return row;
}

std::string write_campaign(const std::string& directory, const Experiment& experiment,
                           const std::vector<CampaignRow>& rows) {
  std::ostringstream csv;
  csv << "series,aspect_ratio,diameter_m,hamaker_J,packed_porosity,packed_coordination,points,umf_m_s,umf_low_m_s,"
         "umf_high_m_s,umf_plain_m_s,plateau_over_weight,umb_m_s,umb_low_m_s,umb_high_m_s,umb_porosity_field_m_s,"
         "fluidization_index,eps_mf,wen_yu_umf_m_s,ergun_umf_m_s,baeyens_geldart_umf_m_s,paper_eq11_umf_m_s,"
         "abrahamsen_geldart_umb_m_s,geldart_group,packing_wall_time_s,points_wall_time_s\n";
  auto found = [](bool f, double v) { return f ? number(v) : std::string(); };  // empty: not found
  std::vector<JsonObject> series;
  for (const CampaignRow& row : rows) {
    const SeriesResult& r = row.result;
    csv << r.series << ',' << number(r.inputs.aspect_ratio) << ',' << number(r.inputs.powder.diameter) << ','
        << number(r.hamaker) << ',' << number(row.packed_porosity) << ',' << number(row.packed_coordination) << ','
        << r.points << ',' << found(r.umf.found, r.umf.velocity) << ',' << found(r.umf.found, r.umf.bracket_low)
        << ',' << found(r.umf.found, r.umf.bracket_high) << ','
        << found(r.umf.reaches_weight, r.umf.weight_velocity) << ',' << found(r.umf.found, r.umf.plateau) << ','
        << found(r.umb.found, r.umb.velocity) << ',' << found(r.umb.found, r.umb.bracket_low) << ','
        << found(r.umb.found, r.umb.bracket_high) << ',' << found(r.umb_porosity.found, r.umb_porosity.velocity)
        << ',' << found(r.index() > 0, r.index()) << ',' << number(r.eps_mf) << ',' << number(r.wen_yu) << ','
        << number(r.ergun) << ',' << number(r.baeyens_geldart) << ',' << number(r.eq11) << ','
        << number(r.abrahamsen_geldart) << ',' << r.group << ',' << number(row.packing_wall_time) << ','
        << number(r.points_wall_time) << '\n';
    JsonObject s;
    s.set("series", r.series).set("aspect_ratio", r.inputs.aspect_ratio).set("diameter_m", r.inputs.powder.diameter);
    s.set("hamaker_J", r.hamaker).set("points", r.points);
    if (!std::isnan(row.packed_porosity))
      s.set("packed_porosity", row.packed_porosity).set("packed_coordination", row.packed_coordination);
    s.set("umf_found", r.umf.found).set("umf_m_s", r.umf.velocity);
    s.set("umb_found", r.umb.found).set("umb_m_s", r.umb.velocity);
    s.set("umb_porosity_field_found", r.umb_porosity.found).set("umb_porosity_field_m_s", r.umb_porosity.velocity);
    s.set("fluidization_index", r.index()).set("eps_mf", r.eps_mf);
    s.set("packing_wall_time_s", row.packing_wall_time).set("points_wall_time_s", r.points_wall_time);
    series.push_back(s);
  }
  const std::filesystem::path dir(directory);
  write_file_atomically((dir / "campaign.csv").string(), csv.str());

  const PowerLawFit fit = fit_power_law_umf(fit_samples(rows));
  JsonObject f;
  f.set("found", fit.found).set("note", fit.note);
  if (fit.found)
    f.set("constant", fit.constant)
        .set("porosity_exponent", fit.porosity_exponent)
        .set("aspect_ratio_exponent", fit.aspect_exponent)
        .set("diameter_exponent", fit.diameter_exponent)
        .set("rms_log_residual", fit.rms_log_residual);
  // The paper's own fit, for comparison.
  f.set("paper_eq11", JsonObject()
                          .set("constant", 78.89)
                          .set("porosity_exponent", 3.041)
                          .set("aspect_ratio_exponent", 0.298)
                          .set("diameter_exponent", 2.06));
  JsonObject out;
  out.set("experiment", experiment.path).set("series", series).set("eq11_fit", f);
  write_file_atomically((dir / "campaign.json").string(), out.dump() + "\n");

  std::ostringstream text;
  text << "campaign: " << rows.size() << " series; eq. 11 fit to their U_mf: ";
  if (fit.found)
    text << "U_mf = (rho_p - rho_g) g eps^" << number(fit.porosity_exponent) << " alpha^" << number(fit.aspect_exponent)
         << " d^" << number(fit.diameter_exponent) << " / (" << number(fit.constant) << " (1 - eps) mu), rms log residual "
         << number(fit.rms_log_residual) << " (the paper: 3.041, 0.298, 2.06, 78.89)\n";
  else
    text << fit.note << "\n";
  return text.str();
}

}  // namespace fluidize
