#include "apps/run_driver.hpp"

#include <Kokkos_Core.hpp>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include "apps/case_setup.hpp"
#include "apps/cli_errors.hpp"
#include "apps/dem_checkpoint.hpp"
#include "apps/gas_state_io.hpp"
#include "apps/gas_sweep.hpp"
#include "apps/packing_start.hpp"
#include "apps/progress_line.hpp"
#include "apps/restart_validation.hpp"
#include "apps/run_guards.hpp"
#include "apps/run_outputs.hpp"
#include "apps/run_summary.hpp"
#include "apps/bed_structure.hpp"
#include "apps/gas_run_report.hpp"
#include "apps/settle_criterion.hpp"
#include "apps/steady_hold.hpp"
#include "coupling/coupled_step.hpp"
#include "io/case_file.hpp"
#include "io/file_hash.hpp"
#include "io/file_write.hpp"
#include "io/output_directory.hpp"

namespace fluidize {

namespace {

volatile std::sig_atomic_t stop_signal = 0;
extern "C" void on_stop_signal(int sig) { stop_signal = sig; }

using Space = Kokkos::DefaultExecutionSpace;
using Solver = DemSolver<Space>;
using Coupler = CfdDemCoupler<Space>;

long long steps_for(double interval, double dt) {
  return interval > 0 ? std::max(1LL, std::llround(interval / dt)) : 0;
}

// Cadences in steps, derived from the case and dt alone, so a restart resumes them exactly.
struct Cadence {
  long long check = 1, snapshot = 0, checkpoint = 0, end = 0;

  Cadence(const CaseConfig& c, double dt) {
    check = std::max(1LL, steps_for(c.settle.check_interval, dt));
    if (c.output.timeseries_interval > 0) check = steps_for(c.output.timeseries_interval, dt);
    snapshot = steps_for(c.output.snapshot_interval, dt);
    checkpoint = steps_for(c.output.checkpoint_interval, dt);
    end = std::max(1LL, std::llround(c.time.end_time / dt));
  }
};

// One `fluidize run`: set-up, a fresh start or a restart, the time loop (coupled step, gas
// guard and sweep, checks with the time series, DEM guards, settling and the gas start, output
// cadences, stop conditions), then the last outputs and the summary.
class CaseRun {
 public:
  CaseRun(const RunOptions& opt, CaseConfig config, PreparedCase pc)
      : opt_(opt),
        config_(std::move(config)),
        pc_(std::move(pc)),
        case_hash_(sha256_hex(config_.source_text)),
        solver_(pc_.params, pc_.shapes, upload_particles<Space::memory_space>(pc_.insertion)),
        settle_(config_, pc_),
        hold_(config_.gas),
        cadence_(config_, pc_.params.dt) {}

  // Returns 0 when ready, else the exit status.
  int set_up();
  int start_or_resume();
  // Returns the exit status so far (1 when an exception ended the loop).
  int loop();
  int finish();

 private:
  int read_starting_state();
  Coupler* gas() { return coupler_ ? &*coupler_ : nullptr; }
  // The gas fields go into snapshots once the gas is on.
  const Coupler* gas_for_snapshot() const { return coupler_ && record_.active ? &*coupler_ : nullptr; }
  TimeseriesRow row() const;
  void start_gas_now();
  // A pour in still gas (gas on from the start at U = 0, no sweep): the particles fall at their
  // terminal speed, and the run ends once they are at rest, as a pour without gas does.
  bool pours_in_still_gas() const {
    return coupler_ && config_.gas.start == GasStart::immediately && config_.gas.superficial_velocity == 0 &&
           config_.gas.sweep_velocities.empty();
  }
  bool after_gas_step();
  void end_level_if_steady();
  bool check(bool gas_step);
  void stop_for_inspection(const std::string& what);

  const RunOptions& opt_;
  std::optional<Checkpoint> restart_;
  std::optional<DemHostState> packing_;  // --from: the packing this run starts from
  std::optional<OutputDirectory> directory_;
  CaseConfig config_;
  PreparedCase pc_;
  std::string case_hash_;
  Solver solver_;
  std::optional<Coupler> coupler_;
  std::optional<CoupledStep<Space>> step_;
  GasSweep sweep_;
  GasPhaseRecord record_;
  SettleCriterion settle_;
  SteadyHold hold_;
  Cadence cadence_;
  std::optional<RunOutputs> outputs_;
  DemDiagnostics diag_;
  long long first_step_ = 0;
  int last_outside_ = 0;
  std::string status_ = "end_time_reached";
  int exit_status_ = 0;
  int stopped_by_ = 0;  // the signal that stopped the run, or 0
  double wall_ = 0;
};

// The state a run starts from besides a fresh pour: its own checkpoint (--restart, which must be
// this case's) or another run's packing (--from). Read before the output directory is claimed
// (and with --overwrite emptied), so a refused one touches nothing.
int CaseRun::read_starting_state() {
  if (!opt_.restart_path.empty()) {
    try {
      restart_ = read_checkpoint(opt_.restart_path);
    } catch (const std::exception& e) {
      std::cerr << "fluidize: --restart: " << e.what() << "\n";
      return cli::exit_usage;
    }
    const auto hash = restart_->text_attributes.find("case_sha256");
    if (hash == restart_->text_attributes.end() || hash->second != case_hash_) {
      std::cerr << "fluidize: " << opt_.restart_path << ": the checkpoint was written for a different case file "
                << "(its sha256 differs from " << opt_.case_path << "'s); restart with the same case\n";
      return cli::exit_usage;
    }
  }
  if (!opt_.from_path.empty()) {
    if (restart_) {
      std::cerr << "fluidize: --from and --restart exclude each other: --restart continues this case's own run, "
                   "--from starts this case from another run's packing\n";
      return cli::exit_usage;
    }
    try {
      packing_ = packing_state(read_checkpoint(opt_.from_path), opt_.from_path, config_);
      validate_restart_state(*packing_, static_cast<int>(pc_.shapes.size()));
    } catch (const std::exception& e) {
      std::cerr << "fluidize: --from: " << e.what() << "\n";
      return cli::exit_usage;
    }
  }
  return 0;
}

int CaseRun::set_up() {
  namespace fs = std::filesystem;
  if (const int rc = read_starting_state()) return rc;
  try {
    directory_.emplace(
        OutputClaim{opt_.output_dir, case_hash_, opt_.case_path, !opt_.restart_path.empty(), opt_.overwrite});
  } catch (const OutputDirectoryError& e) {
    std::cerr << "fluidize: " << e.what() << "\n";
    return cli::exit_usage;
  }
  try {
    if (pc_.coupling) coupler_.emplace(*pc_.coupling, solver_);
  } catch (const std::exception& e) {
    std::cerr << "fluidize: " << opt_.case_path << ": gas: " << e.what() << "\n";
    return cli::exit_usage;
  }
  step_.emplace(solver_, gas());
  if (coupler_ && !config_.gas.sweep_velocities.empty())
    sweep_ =
        GasSweep(config_.gas.sweep_velocities, config_.gas.sweep_hold_times, coupler_->gas().parameters().dt);
  const bool turbulent = coupler_ && config_.gas.turbulence == GasTurbulence::k_epsilon;
  outputs_.emplace(fs::path(opt_.output_dir), TimeseriesLayout(coupler_.has_value(), turbulent), case_hash_,
                   config_.source_text, pc_.shapes);
  return 0;
}

int CaseRun::start_or_resume() {
  if (restart_) {
    try {  // the checkpoint's state, checked before any of it is used
      const Checkpoint& ck = *restart_;
      if (coupler_) {
        CouplingHostState gas_state;
        if (read_gas_state(ck, gas_state, record_)) {
          validate_restart_state(gas_state);
          coupler_->restore(gas_state);
          if (sweep_.active() && !record_.sweep_ends.empty()) {
            if (record_.sweep_ends.size() != sweep_.ends.size())
              throw std::runtime_error("gas_sweep_ends: " + std::to_string(record_.sweep_ends.size()) +
                                       " levels, the case's sweep has " + std::to_string(sweep_.ends.size()));
            sweep_.ends = record_.sweep_ends;
          }
          if (sweep_.active())
            coupler_->set_superficial_velocity(sweep_.velocity_after(coupler_->gas().steps()));
        }
        if (record_.active) step_->resume_gas(record_.start_step);
      }
      const DemHostState dem = from_checkpoint(ck);
      validate_restart_state(dem, static_cast<int>(pc_.shapes.size()));
      solver_.restart_from(dem);
    } catch (const std::exception& e) {
      std::cerr << "fluidize: " << opt_.restart_path << ": " << e.what() << "\n";
      return cli::exit_usage;
    }
  } else {
    try {
      if (packing_) {
        // The packing first: the gas starts on its bed.
        solver_.restart_from(*packing_);
        if (coupler_ && config_.gas.start == GasStart::immediately) start_gas_now();
        std::cerr << "fluidize: starting from the packing " << opt_.from_path << " (" << packing_->id.size()
                  << " particles)\n";
      } else {
        if (coupler_ && config_.gas.start == GasStart::immediately) start_gas_now();
        solver_.initialize();
      }
    } catch (const std::exception& e) {
      std::cerr << "fluidize: " << opt_.case_path << ": " << e.what() << "\n";
      return cli::exit_usage;
    }
  }
  try {
    if (restart_) {
      outputs_->resume(solver_.time());
      std::cerr << "fluidize: restarted from " << opt_.restart_path << " at step " << solver_.step_count()
                << " (t = " << solver_.time() << " s)\n";
    } else {
      outputs_->start();
    }
    first_step_ = solver_.step_count();
    diag_ = solver_.diagnostics();
    last_outside_ = diag_.outside_domain;
    if (first_step_ == 0) {
      outputs_->write_row(row());
      outputs_->write_snapshot(solver_, gas_for_snapshot());
    }
  } catch (const std::exception& e) {
    std::cerr << "fluidize: " << e.what() << "\n";
    return cli::exit_failure;
  }
  return 0;
}

TimeseriesRow CaseRun::row() const {
  TimeseriesRow r = dem_row(diag_, solver_.time(), solver_.step_count(), solver_.particles().size(),
                            solver_.list_builds(), settle_.energy_per_weight(diag_));
  set_structure_columns(r, measure_structure(solver_));
  if (coupler_ && record_.active) set_gas_columns(r, coupler_->last());
  return r;
}

void CaseRun::start_gas_now() {
  step_->start_gas();
  record_.active = true;
  record_.start_step = step_->gas_start_step();
  record_.start_time = solver_.time();
}

// After a gas step: its guard, then the sweep's next level. False when the run must stop.
bool CaseRun::after_gas_step() {
  const std::string failure = gas_guard_failure(coupler_->last());
  if (!failure.empty()) {
    std::ostringstream what;
    what << "run stopped at step " << solver_.step_count() << " (t = " << solver_.time()
         << " s): " << failure;
    stop_for_inspection(what.str());
    return false;
  }
  const long long done = coupler_->gas().steps();
  if (sweep_.level_boundary(done) && !sweep_.finished(done)) {
    coupler_->set_superficial_velocity(sweep_.velocity_after(done));
    std::cerr << "fluidize: t = " << solver_.time() << " s: sweep level " << sweep_.level_after(done) + 1
              << " of " << sweep_.velocities.size() << ", U = " << sweep_.velocity_after(done) << " m/s\n";
  }
  return true;
}

// A sweep held until steady (gas.sweep with gas.hold): the level that ran the last gas step ends
// there once steady, and the next one starts (the ends go into the checkpoints).
void CaseRun::end_level_if_steady() {
  const long long done = coupler_->gas().steps();
  const int level = sweep_.level_of_step(done);
  if (!hold_.steady(record_, solver_.time(), level)) return;
  sweep_.end_level_at(done);
  record_.sweep_ends = sweep_.ends;
  std::cerr << "fluidize: t = " << solver_.time() << " s: sweep level " << level + 1 << " steady over t = "
            << hold_.window_begin() << " .. " << solver_.time() << " s";
  if (!sweep_.finished(done)) {
    coupler_->set_superficial_velocity(sweep_.velocity_after(done));
    std::cerr << "; level " << level + 2 << " of " << sweep_.velocities.size() << ", U = "
              << sweep_.velocity_after(done) << " m/s";
  }
  std::cerr << "\n";
}

// A check (every timeseries interval, at every gas step and at the end): the diagnostics, the
// gas sample, the time-series row, the DEM guards, progress, and settling, which ends a DEM-only
// run and switches the gas on in a coupled one (the seed's protocol). False when the run stops.
bool CaseRun::check(bool gas_step) {
  diag_ = solver_.diagnostics();
  const TimeseriesRow r = row();
  if (gas_step) {
    const CouplingMeasurement& m = coupler_->last();
    const double level = sweep_.active() ? sweep_.level_of_step(coupler_->gas().steps()) : 0;
    record_.samples.push_back({solver_.time(), level, m.pressure_drop_dynamic, m.bed_height, m.bed_porosity,
                               m.gas_force_z, diag_.floor_force_z, diag_.wall_force_z, diag_.momentum_z,
                               r.mean_coordination, r.kinetic_energy});
  }
  outputs_->write_row(r);
  const std::string failure = dem_guard_failure(diag_, solver_, pc_, config_);
  if (!failure.empty()) {
    stop_for_inspection(failure);
    return false;
  }
  if (diag_.outside_domain != last_outside_) {
    std::cerr << "fluidize: warning: " << diag_.outside_domain
              << " particle(s) now have their centre outside the domain (kept, counted in timeseries.csv)\n";
    last_outside_ = diag_.outside_domain;
  }
  return true;
}

void CaseRun::stop_for_inspection(const std::string& what) {
  const std::string path = outputs_->failure_checkpoint_path();
  outputs_->write_checkpoint(path, solver_, gas(), record_);
  std::cerr << "fluidize: " << what << " The state was written to " << path << " for inspection.\n";
  status_ = "failed";
  exit_status_ = 1;
}

int CaseRun::loop() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  ProgressLine progress(config_.output.progress_interval, solver_.time(), config_.time.end_time,
                        solver_.particles().size(), opt_.quiet);
  const auto wall_start = std::chrono::steady_clock::now();
  try {
    while (solver_.step_count() < cadence_.end) {
      if (opt_.max_steps >= 0 && solver_.step_count() >= opt_.max_steps) {  // a restart at the limit
        status_ = "stopped_max_steps";
        break;
      }
      const bool gas_step = step_->advance();
      const long long step = solver_.step_count();
      if (gas_step && !after_gas_step()) break;
      if (step % cadence_.check == 0 || step == cadence_.end || gas_step) {
        if (!check(gas_step)) break;
        progress.update(step - first_step_, solver_.time(), diag_, settle_.energy_per_weight(diag_));
        if ((!record_.active || pours_in_still_gas()) && settle_.at_rest(solver_.time(), diag_)) {
          if (!coupler_ || pours_in_still_gas()) {
            status_ = "settled";
            break;
          }
          start_gas_now();
          std::cerr << "fluidize: bed settled at t = " << solver_.time()
                    << " s; gas on at U = " << coupler_->gas().parameters().superficial_velocity << " m/s\n";
          outputs_->write_snapshot(solver_, gas_for_snapshot());
        }
      }
      if (cadence_.snapshot && step % cadence_.snapshot == 0)
        outputs_->write_snapshot(solver_, gas_for_snapshot());
      if (cadence_.checkpoint && step % cadence_.checkpoint == 0)
        outputs_->write_checkpoint(outputs_->checkpoint_path(), solver_, gas(), record_);
      if (stop_signal) {
        stopped_by_ = stop_signal;
        status_ = stop_signal == SIGINT ? "interrupted_sigint" : "interrupted_sigterm";
        break;
      }
      if (gas_step && sweep_.active() && hold_.active()) end_level_if_steady();
      if (gas_step && sweep_.finished(coupler_->gas().steps())) {
        status_ = "sweep_complete";
        break;
      }
      if (gas_step && !sweep_.active() && hold_.steady(record_, solver_.time())) {
        std::cerr << "fluidize: steady over t = " << hold_.window_begin() << " .. " << solver_.time()
                  << " s (pressure drop, coordination number and kinetic energy; gas.hold)\n";
        status_ = "steady";
        break;
      }
      if (opt_.max_steps >= 0 && step >= opt_.max_steps) {
        status_ = "stopped_max_steps";
        break;
      }
    }
    if (exit_status_ == 0) {
      diag_ = solver_.diagnostics();
      outputs_->write_checkpoint(outputs_->checkpoint_path(), solver_, gas(), record_);
      outputs_->write_snapshot(solver_, gas_for_snapshot());
    }
  } catch (const std::exception& e) {
    std::cerr << "fluidize: error at step " << solver_.step_count() << ": " << e.what() << "\n";
    return cli::exit_failure;
  }
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  wall_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return 0;
}

int CaseRun::finish() {
  const RunSummaryInput in{opt_,  config_, pc_,   case_hash_, solver_, diag_, settle_.energy_per_weight(diag_),
                           gas(), record_, sweep_};
  const RunEnd end{status_, exit_status_ != 0, wall_, solver_.step_count() - first_step_};
  try {
    JsonObject summary = run_summary(in, end);
    // The structure over the steady window of a run held until steady, else over the window the
    // gas averages use (the last level's second half), or at the end of a DEM-only run.
    double from = solver_.time();
    if (status_ == "steady") {
      from = hold_.window_begin();
    } else if (record_.active && !record_.samples.empty()) {
      const double start = averaging_window_start(record_.samples, static_cast<int>(record_.samples.back().level));
      if (start >= 0) from = start;
    }
    summary.set("structure", structure_summary(outputs_->directory(), from));
    write_file_atomically((outputs_->directory() / "summary.json").string(), summary.dump() + "\n");
  } catch (const std::exception& e) {
    std::cerr << "fluidize: summary.json: " << e.what() << "\n";
    return cli::exit_failure;
  }
  std::cerr << "fluidize: " << status_ << " at step " << solver_.step_count() << " (t = " << solver_.time()
            << " s) after " << wall_ << " s wall\n";
  std::cout << "outputs in " << outputs_->directory().string()
            << ": summary.json, timeseries.csv, particles.xdmf (ParaView), checkpoint.h5"
            << (exit_status_ ? ", failure_checkpoint.h5" : "") << "\n";
  if (status_.rfind("interrupted", 0) == 0 || status_ == "stopped_max_steps")
    std::cout << "continue with: fluidize run " << opt_.case_path << " -o " << opt_.output_dir
              << " --restart " << outputs_->checkpoint_path() << "\n";
  if (exit_status_ == 0 && stopped_by_ != 0) return cli::exit_signal_base + stopped_by_;
  return exit_status_;
}

}  // namespace

int run_case(const RunOptions& opt) {
  CaseConfig config;
  PreparedCase pc;
  try {
    config = load_case_file(opt.case_path);
    pc = prepare_case(config);
  } catch (const CaseFileError& e) {
    std::cerr << "fluidize: " << e.what() << "\n";
    return cli::exit_usage;
  } catch (const std::exception& e) {
    std::cerr << "fluidize: " << opt.case_path << ": " << e.what() << "\n";
    return cli::exit_usage;
  }
  CaseRun run(opt, std::move(config), std::move(pc));
  if (const int rc = run.set_up()) return rc;
  if (const int rc = run.start_or_resume()) return rc;
  if (const int rc = run.loop()) return rc;
  return run.finish();
}

}  // namespace fluidize
