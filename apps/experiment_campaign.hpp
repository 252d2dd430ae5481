#pragma once
// The campaign of an experiment with a grid: a row per series (its aspect ratio, size and
// Hamaker constant, the packing's porosity, U_mf, U_mb by both criteria, the index, the
// correlations beside them) in DIR/campaign.csv, and in DIR/campaign.json the same with the
// least-squares fit of the paper's eq. 11 to the series' own U_mf values when they span enough
// shapes and sizes. Written whole, after every finished point.
#include <string>
#include <vector>

#include "apps/experiment_plan.hpp"
#include "apps/experiment_results.hpp"

namespace fluidize {

struct CampaignRow {
  SeriesResult result;
  double packed_porosity = 0;  // the packing's (its summary.json), NaN before it is poured
  double packed_coordination = 0;
  double packing_wall_time = 0;  // the pour's logged wall seconds [s]
};

// The packing's porosity and coordination number from PACKING_DIR/summary.json; NaN when it is
// absent or not valid yet.
CampaignRow packing_measurements(const std::string& packing_dir, const SeriesResult& result);

// Writes campaign.csv and campaign.json into `directory`; returns the printed summary.
std::string write_campaign(const std::string& directory, const Experiment& experiment,
                           const std::vector<CampaignRow>& rows);

}  // namespace fluidize
