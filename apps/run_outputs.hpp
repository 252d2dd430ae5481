#pragma once
// The files a run keeps in its output directory: timeseries.csv, the particle snapshots with
// particles.xdmf, checkpoint.h5 (and failure_checkpoint.h5 when a guard stops the run).
#include <Kokkos_Core.hpp>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "apps/gas_state_io.hpp"
#include "apps/timeseries_row.hpp"
#include "io/particle_snapshot.hpp"
#include "io/timeseries.hpp"

namespace fluidize {

class RunOutputs {
 public:
  using Solver = DemSolver<Kokkos::DefaultExecutionSpace>;
  using Coupler = CfdDemCoupler<Kokkos::DefaultExecutionSpace>;

  // case_source: the case file's text, kept in every checkpoint so that a run can start from
  // this one's packing (--from) and check that it fits.
  RunOutputs(std::filesystem::path directory, TimeseriesLayout layout, std::string case_hash, std::string case_source,
             std::vector<Shape> shapes);

  // A fresh run: new time series and snapshot series (an earlier run's files are replaced).
  void start();
  // After a restart at `time`: the rows and snapshots up to `time` are kept, later ones dropped.
  void resume(double time);

  void write_row(const TimeseriesRow& row);
  // The particles, and the gas fields when `gas` is given.
  void write_snapshot(const Solver& solver, const Coupler* gas);
  // The DEM state, and with `gas` the coupler's state and the gas phase's record.
  void write_checkpoint(const std::string& path, const Solver& solver, const Coupler* gas,
                        const GasPhaseRecord& record) const;

  std::string checkpoint_path() const { return (directory_ / "checkpoint.h5").string(); }
  std::string failure_checkpoint_path() const { return (directory_ / "failure_checkpoint.h5").string(); }
  const std::filesystem::path& directory() const { return directory_; }

 private:
  std::filesystem::path directory_;
  TimeseriesLayout layout_;
  std::string case_hash_;
  std::string case_source_;
  std::vector<Shape> shapes_;
  std::optional<TimeseriesWriter> series_;
  std::optional<SnapshotWriter> snapshots_;
};

}  // namespace fluidize
