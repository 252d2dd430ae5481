#include "apps/run_outputs.hpp"

#include "apps/bed_structure.hpp"
#include "apps/dem_checkpoint.hpp"
#include "core/runtime_info.hpp"

namespace fluidize {

RunOutputs::RunOutputs(std::filesystem::path directory, TimeseriesLayout layout, std::string case_hash,
                       std::string case_source, std::vector<Shape> shapes)
    : directory_(std::move(directory)),
      layout_(layout),
      case_hash_(std::move(case_hash)),
      case_source_(std::move(case_source)),
      shapes_(std::move(shapes)) {}

void RunOutputs::start() {
  series_.emplace((directory_ / "timeseries.csv").string(), layout_.names());
  snapshots_.emplace(directory_.string());
}

void RunOutputs::resume(double time) {
  series_.emplace(TimeseriesWriter::resume((directory_ / "timeseries.csv").string(), layout_.names(), time));
  snapshots_.emplace(SnapshotWriter::resume(directory_.string(), time));
}

void RunOutputs::write_row(const TimeseriesRow& row) { series_->write_row(layout_.values(row)); }

void RunOutputs::write_snapshot(const Solver& solver, const Coupler* gas) {
  ParticleSnapshot snap = make_snapshot(solver.export_state(), shapes_, host_coordination(solver));
  add_structure_fields(snap, solver, gas);
  if (gas) snap.gas = gas_snapshot(*gas);
  snapshots_->write(snap);
}

void RunOutputs::write_checkpoint(const std::string& path, const Solver& solver, const Coupler* gas,
                                  const GasPhaseRecord& record) const {
  Checkpoint ck = to_checkpoint(solver.export_state());
  if (gas) add_gas_state(ck, gas->export_state(), record);
  ck.text_attributes["case_sha256"] = case_hash_;
  ck.text_attributes["case_source"] = case_source_;
  ck.text_attributes["fluidize_version"] = query_runtime_info().fluidize_version;
  fluidize::write_checkpoint(path, ck);
}

}  // namespace fluidize
