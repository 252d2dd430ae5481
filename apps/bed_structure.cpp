#include "apps/bed_structure.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

#include "io/hdf5_file.hpp"
#include "kernels/analysis/cluster_shapes.hpp"
#include "kernels/analysis/particle_force_parts.hpp"
#include "kernels/parallel/host_arrays.hpp"

namespace fluidize {

namespace {

using ExecSpace = Kokkos::DefaultExecutionSpace;
using Solver = DemSolver<ExecSpace>;

ParticleField real_field(const char* name, int components, std::vector<double> values) {
  ParticleField f;
  f.name = name;
  f.components = components;
  f.real = std::move(values);
  return f;
}

ParticleField integer_field(const char* name, std::vector<long long> values) {
  ParticleField f;
  f.name = name;
  f.integer = std::move(values);
  return f;
}

template <class T>
std::vector<long long> as_long(const std::vector<T>& v) {
  return {v.begin(), v.end()};
}

// The coupler's drag and pressure parts in the snapshot's particle order (by id).
void add_gas_fields(ParticleSnapshot& snap, const Solver& solver, const CfdDemCoupler<ExecSpace>& gas) {
  const std::size_t n = snap.size();
  const std::vector<double> total = to_host_vector(solver.external_force());
  std::vector<double> over_weight(n);
  const double g = norm(solver.parameters().gravity);
  const auto& shapes = solver.shapes().host;
  for (std::size_t i = 0; i < n; ++i) {
    const double weight = shapes(snap.shape[i]).mass * g;
    over_weight[i] = weight > 0 ? total[3 * i + 2] / weight : 0.0;
  }
  snap.fields.push_back(real_field("gas_force", 3, total));
  snap.fields.push_back(real_field("gas_force_over_weight", 1, over_weight));
  const GasForceParts<ExecSpace::memory_space> parts = gas.force_parts();
  if (parts.id.extent(0) != n) return;
  const std::vector<long long> id = to_host_vector(parts.id);
  const std::vector<double> drag = to_host_vector(parts.drag), pressure = to_host_vector(parts.pressure);
  std::unordered_map<long long, std::size_t> row_of;
  for (std::size_t k = 0; k < n; ++k) row_of[id[k]] = k;
  std::vector<double> d(3 * n), p(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto found = row_of.find(snap.id[i]);
    if (found == row_of.end()) return;  // not the same particles: leave the parts out
    for (int c = 0; c < 3; ++c) d[3 * i + c] = drag[3 * found->second + c], p[3 * i + c] = pressure[3 * found->second + c];
  }
  snap.fields.push_back(real_field("gas_drag_force", 3, d));
  snap.fields.push_back(real_field("gas_pressure_force", 3, p));
}

}  // namespace

StructureCounts measure_structure(const Solver& solver) {
  const PairState<ExecSpace::memory_space> pairs = solver.pair_state();
  const auto id = solver.particles().id;
  StructureCounts s;
  s.contact = count_clusters<ExecSpace>(find_clusters<ExecSpace>(pairs, id, ClusterBond::contact), id);
  s.bond = count_clusters<ExecSpace>(find_clusters<ExecSpace>(pairs, id, ClusterBond::cohesion), id);
  s.cohesion_only = count_cohesion_only<ExecSpace>(solver.coordination(),
                                                   cohesive_neighbours<ExecSpace>(pairs, solver.particles().size()));
  return s;
}

void add_structure_fields(ParticleSnapshot& snap, const Solver& solver, const CfdDemCoupler<ExecSpace>* gas) {
  const PairState<ExecSpace::memory_space> pairs = solver.pair_state();
  const auto id = solver.particles().id;
  const ParticleForceParts<ExecSpace::memory_space> parts = particle_force_parts(solver);
  const auto contact = find_clusters<ExecSpace>(pairs, id, ClusterBond::contact);
  const auto bond = find_clusters<ExecSpace>(pairs, id, ClusterBond::cohesion);
  const std::vector<int> held = to_host_vector(parts.cohesive_neighbours);
  const std::vector<long long> bond_label = to_host_vector(bond.label);
  snap.fields.push_back(real_field("contact_force", 3, to_host_vector(parts.contact)));
  snap.fields.push_back(real_field("cohesion_force", 3, to_host_vector(parts.cohesion)));
  snap.fields.push_back(integer_field("cohesive_neighbours", as_long(held)));
  snap.fields.push_back(integer_field("contact_cluster", to_host_vector(contact.label)));
  snap.fields.push_back(integer_field("bond_cluster", bond_label));
  snap.fields.push_back(integer_field("bond_cluster_size", as_long(to_host_vector(bond.size))));
  const ClusterShapeInput shape_input{solver.parameters().box, bond_label, snap.position, snap.quaternion,
                                      snap.semi_axes, snap.coordination, held};
  std::map<long long, double> chain_length;
  for (const ClusterShape& c : cluster_shapes(shape_input))
    if (c.chain) chain_length[c.label] = c.length;
  std::vector<double> length(snap.size(), 0.0);
  for (std::size_t i = 0; i < snap.size(); ++i) {
    const auto found = chain_length.find(bond_label[i]);
    if (found != chain_length.end()) length[i] = found->second;
  }
  snap.fields.push_back(real_field("chain_length", 1, length));
  if (gas) add_gas_fields(snap, solver, *gas);
}

namespace {

// One snapshot's clusters: how many of each size (two or more), by label.
std::map<long long, int> size_counts(const std::vector<long long>& label) {
  std::map<long long, int> members, out;
  for (long long l : label) ++members[l];
  for (const auto& [l, m] : members)
    if (m >= 2) ++out[m];
  return out;
}

JsonObject distribution(const std::map<long long, double>& total, int snapshots) {
  std::vector<double> sizes, mean;
  for (const auto& [s, c] : total) sizes.push_back(double(s)), mean.push_back(c / snapshots);
  JsonObject o;
  o.set("sizes", sizes).set("mean_clusters_per_snapshot", mean);
  return o;
}

}  // namespace

JsonObject structure_summary(const std::filesystem::path& directory, double from_time) {
  std::vector<std::filesystem::path> files;
  for (const auto& item : std::filesystem::directory_iterator(directory)) {
    const std::string name = item.path().filename().string();
    if (name.rfind("particles_", 0) == 0 && item.path().extension() == ".h5") files.push_back(item.path());
  }
  std::sort(files.begin(), files.end());
  std::map<long long, double> by_contact, by_bond;
  int snapshots = 0;
  double chains = 0, chain_members = 0, chain_held_alone = 0, cohesion_only = 0, longest = 0, length_sum = 0, window_from = -1, window_to = 0;
  for (const auto& path : files) {
    const h5::Node file = h5::open_file_read(path.string());
    const double time = file.read_attribute<double>("time");
    if (time < from_time || !file.has_child("bond_cluster")) continue;
    ++snapshots;
    if (window_from < 0) window_from = time;
    window_to = time;
    for (const auto& [s, c] : size_counts(file.read_dataset<long long>("contact_cluster"))) by_contact[s] += c;
    const std::vector<long long> bond = file.read_dataset<long long>("bond_cluster");
    for (const auto& [s, c] : size_counts(bond)) by_bond[s] += c;
    const std::vector<double> length = file.read_dataset<double>("chain_length");
    const std::vector<long long> coordination = as_long(file.read_dataset<int>("coordination"));
    const std::vector<long long> held = file.read_dataset<long long>("cohesive_neighbours");
    std::map<long long, double> chain_of;
    for (std::size_t i = 0; i < bond.size(); ++i) {
      const bool held_alone = coordination[i] == 0 && held[i] > 0;
      if (length[i] > 0) chain_of[bond[i]] = length[i], ++chain_members, chain_held_alone += held_alone ? 1 : 0;
      if (held_alone) ++cohesion_only;
    }
    chains += double(chain_of.size());
    for (const auto& [l, len] : chain_of) length_sum += len, longest = std::max(longest, len);
  }
  JsonObject o;
  o.set("snapshots", snapshots);
  if (snapshots == 0) return o;
  o.set("window_s", std::vector<double>{window_from, window_to});
  o.set("by_contact", distribution(by_contact, snapshots)).set("by_bond", distribution(by_bond, snapshots));
  JsonObject c;
  c.set("criterion", "bond cluster of >= 3 members with sqrt(l1/l2) >= 3 of its gyration tensor")
      .set("mean_chains_per_snapshot", chains / snapshots)
      .set("mean_members_per_snapshot", chain_members / snapshots)
      .set("mean_members_held_by_cohesion_alone", chain_held_alone / snapshots)
      .set("mean_length_m", chains > 0 ? length_sum / chains : 0.0)
      .set("longest_m", longest);
  o.set("chains", c);
  o.set("mean_cohesion_only_particles", cohesion_only / snapshots);
  return o;
}

}  // namespace fluidize
