// `fluidize forces`: one force evaluation of a checkpoint's state, written as a checkpoint whose
// forces and torques are that evaluation's. With --compare, the difference from another such
// file: the same state evaluated by another build (a GPU build against the CPU one).
#include <Kokkos_Core.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <unordered_map>

#include "apps/case_setup.hpp"
#include "apps/cli_errors.hpp"
#include "apps/commands.hpp"
#include "apps/dem_checkpoint.hpp"
#include "apps/restart_validation.hpp"
#include "io/case_file.hpp"
#include "io/checkpoint.hpp"
#include "io/file_hash.hpp"

namespace fluidize::cli {

namespace {

using Space = Kokkos::DefaultExecutionSpace;

// The largest difference of one per-particle vector, relative to the root mean square of the
// reference's magnitudes: a per-particle relative error would blow up where the contacts on a
// particle nearly cancel.
struct VectorDifference {
  double rms = 0;           // of the reference
  double max_relative = 0;  // max |a - b| / rms
  long long worst_id = -1;
};

// row_of: the reference's row of each id.
VectorDifference compare_vectors(const DemHostState& a, const DemHostState& ref,
                                 const std::unordered_map<long long, std::size_t>& row_of,
                                 const std::vector<double> DemHostState::*field) {
  const std::vector<double>& va = a.*field;
  const std::vector<double>& vr = ref.*field;
  VectorDifference d;
  double sum = 0;
  for (std::size_t i = 0; i < ref.id.size(); ++i)
    sum += vr[3 * i] * vr[3 * i] + vr[3 * i + 1] * vr[3 * i + 1] + vr[3 * i + 2] * vr[3 * i + 2];
  d.rms = std::sqrt(sum / std::max<std::size_t>(1, ref.id.size()));
  double worst = 0;
  for (std::size_t i = 0; i < a.id.size(); ++i) {
    const std::size_t r = row_of.at(a.id[i]);
    const double dx = va[3 * i] - vr[3 * r], dy = va[3 * i + 1] - vr[3 * r + 1], dz = va[3 * i + 2] - vr[3 * r + 2];
    const double diff = std::sqrt(dx * dx + dy * dy + dz * dz);
    if (diff > worst || d.worst_id < 0) {
      worst = diff;
      d.worst_id = a.id[i];
    }
  }
  d.max_relative = d.rms > 0 ? worst / d.rms : worst;
  return d;
}

// The reference must hold the same particles (ids), else the comparison means nothing.
void require_same_particles(const DemHostState& a, const DemHostState& ref, const std::string& ref_path) {
  std::vector<long long> ia = a.id, ir = ref.id;
  std::sort(ia.begin(), ia.end());
  std::sort(ir.begin(), ir.end());
  if (ia != ir)
    throw std::runtime_error("--compare " + ref_path + ": its particles (" + std::to_string(ir.size()) +
                             ") are not this state's (" + std::to_string(ia.size()) + "): same ids expected");
}

}  // namespace

int run_forces(const ForcesOptions& o) {
  CaseConfig config;
  Checkpoint input;
  try {
    config = load_case_file(o.case_path);
    input = read_checkpoint(o.checkpoint_path);
  } catch (const std::exception& e) {
    std::cerr << "fluidize forces: " << e.what() << "\n";
    return exit_usage;
  }
  const auto hash = input.text_attributes.find("case_sha256");
  if (hash == input.text_attributes.end() || hash->second != sha256_file_hex(o.case_path)) {
    std::cerr << "fluidize forces: " << o.checkpoint_path << ": the checkpoint was written for a different case file "
              << "(its sha256 differs from " << o.case_path << "'s)\n";
    return exit_usage;
  }
  PreparedCase pc;
  DemHostState state;
  try {
    pc = prepare_case_settings(config);  // the particles come from the checkpoint
    state = from_checkpoint(input);
    validate_restart_state(state, static_cast<int>(pc.shapes.size()));
  } catch (const std::exception& e) {
    std::cerr << "fluidize forces: " << o.checkpoint_path << ": " << e.what() << "\n";
    return exit_usage;
  }

  // Sized as the case: restart_from refuses a checkpoint with another number of particles, or
  // with contacts its rebuilt pair list does not hold; bad input, as for `run --restart`.
  DemSolver<Space> solver(pc.params, pc.shapes, ParticleState<Space::memory_space>(pc.total_particles));
  try {
    solver.restart_from(state);
  } catch (const std::exception& e) {
    std::cerr << "fluidize forces: " << o.checkpoint_path << ": " << e.what() << "\n";
    return exit_usage;
  }
  solver.initialize();  // the forces and torques of this state, its contact histories included
  const DemHostState evaluated = solver.export_state();
  Checkpoint out = to_checkpoint(evaluated);
  out.text_attributes = input.text_attributes;
  out.text_attributes["evaluated_by"] = Space::name();
  write_checkpoint(o.output_path, out);
  std::printf("forces: %zu particles, %s, written to %s\n", evaluated.id.size(), Space::name(), o.output_path.c_str());

  if (o.compare_path.empty()) return exit_ok;
  DemHostState ref;
  try {
    ref = from_checkpoint(read_checkpoint(o.compare_path));
    require_same_particles(evaluated, ref, o.compare_path);
  } catch (const std::exception& e) {
    std::cerr << "fluidize forces: " << e.what() << "\n";
    return exit_usage;
  }
  std::unordered_map<long long, std::size_t> row_of;
  for (std::size_t i = 0; i < ref.id.size(); ++i) row_of[ref.id[i]] = i;
  const VectorDifference f = compare_vectors(evaluated, ref, row_of, &DemHostState::force);
  const VectorDifference t = compare_vectors(evaluated, ref, row_of, &DemHostState::torque);
  std::printf("| quantity | rms of reference | max difference / rms | at particle id |\n|---|---|---|---|\n");
  std::printf("| force | %.6g N | %.3g | %lld |\n", f.rms, f.max_relative, f.worst_id);
  std::printf("| torque | %.6g N m | %.3g | %lld |\n", t.rms, t.max_relative, t.worst_id);
  const bool agree = f.max_relative <= o.tolerance && t.max_relative <= o.tolerance;
  std::printf("forces: %s %s %s --tolerance %g\n", agree ? "agree with" : "DIFFER from", o.compare_path.c_str(),
              agree ? "within" : "beyond", o.tolerance);
  return agree ? exit_ok : exit_failure;
}

}  // namespace fluidize::cli
