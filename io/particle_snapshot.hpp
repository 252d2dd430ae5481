#pragma once
// Particle snapshots for ParaView: one HDF5 file per output time plus an XDMF sidecar that
// lists them all as a temporal collection of points. Host data only: the solver copies its
// device views into a ParticleSnapshot first.
#include <cstddef>
#include <string>
#include <vector>

namespace fluidize {

// The gas beside the particles, cell-centred on the gas grid (x fastest, then y, then z).
struct GasSnapshotFields {
  int nx = 0, ny = 0, nz = 0;  // 0: no gas in this snapshot
  double origin[3] = {0, 0, 0};   // the grid's lower corner [m]
  double spacing[3] = {0, 0, 0};  // cell edges [m]
  std::vector<double> porosity;   // n cells
  std::vector<double> pressure;   // n cells [Pa]
  std::vector<double> velocity;   // 3 per cell: interstitial gas velocity at the centre [m/s]
  // k-epsilon runs only (empty otherwise): k [m^2/s^2] and mu_t [Pa s] per cell.
  std::vector<double> turbulent_kinetic_energy, turbulent_viscosity;
  std::size_t cells() const { return static_cast<std::size_t>(nx) * ny * nz; }
};

// A per-particle array beyond the fixed ones (the forces taken apart, cluster labels), written
// under its own name and listed in the XDMF index: real or integer values, n x components.
struct ParticleField {
  std::string name;
  int components = 1;
  std::vector<double> real;        // either this
  std::vector<long long> integer;  // or this
  bool is_integer() const { return !integer.empty() || real.empty(); }
  std::size_t values() const { return is_integer() ? integer.size() : real.size(); }
};

struct ParticleSnapshot {  // host arrays, row-major, one row per particle
  double time = 0;
  long long step = 0;
  std::vector<long long> id;         // n
  std::vector<int> shape;            // n, index into the shape table
  std::vector<double> position;      // 3n
  std::vector<double> quaternion;    // 4n (w, x, y, z), body -> space
  std::vector<double> semi_axes;     // 3n (a, b, c) of each particle
  std::vector<double> velocity, angular_velocity, force, torque;  // 3n each
  std::vector<int> coordination;     // n
  std::vector<ParticleField> fields;  // more per-particle arrays, each with its own name
  GasSnapshotFields gas;             // empty (nx = 0) for a DEM-only run
  std::size_t size() const { return id.size(); }
};

// Each file particles_<index>.h5 holds the arrays above under their own names (position is
// (n,3), quaternion (n,4), ...), root attributes "time" and "step", and two derived arrays:
//   orientation (n,3)   the body symmetry axis R(q) e_z;
//   axes_tensor (n,9)   R diag(2a, 2b, 2c) R^T, row-major: ParaView's Tensor Glyph with its default
//                       sphere of radius 0.5 scales the sphere by the eigenvalues along the
//                       eigenvectors and so draws each particle's true ellipsoid.
// With gas, the same file holds gas_porosity, gas_pressure (nz, ny, nx) and gas_velocity
// (nz, ny, nx, 3) as cell data of a second XDMF grid (3DCoRectMesh) at the same time. The extra
// `fields` are datasets of their own names, listed in the root attribute "particle_fields"
// ("name:components:i|f" joined by ';') so that a resumed series indexes them again.
class SnapshotWriter {
 public:
  // A new series: creates the directory if needed and removes snapshot files
  // (particles_NNNNNN.h5, their .tmp leftovers and particles.xdmf) left there by an earlier run.
  explicit SnapshotWriter(std::string directory);

  // Continues a series after a restart from a checkpoint at `time`: keeps the snapshots with
  // time <= `time`, deletes later ones (they will be written again), numbers on after the last kept.
  static SnapshotWriter resume(std::string directory, double time);

  // Writes <directory>/particles_<index, 6 digits>.h5 (via a .tmp file and a rename) and rewrites
  // <directory>/particles.xdmf to list every snapshot of the series. Throws std::invalid_argument
  // if an array has the wrong length, std::runtime_error naming the file if writing fails.
  void write(const ParticleSnapshot& snapshot);

  int count() const { return static_cast<int>(entries_.size()); }  // snapshots in the series
  const std::string& directory() const { return directory_; }
  std::string xdmf_path() const;

 private:
  struct Entry {
    int index = 0;
    double time = 0;
    long long step = 0;
    std::size_t particles = 0;
    int gas_cells[3] = {0, 0, 0};
    double gas_origin[3] = {0, 0, 0};
    double gas_spacing[3] = {0, 0, 0};
    bool gas_turbulence = false;  // the file holds k and mu_t
    std::string fields;           // the "particle_fields" attribute: the extra arrays
  };
  SnapshotWriter(std::string directory, std::vector<Entry> entries);
  void write_xdmf() const;

  std::string directory_;
  std::vector<Entry> entries_;
};

// The name of snapshot `index` inside its directory: particles_000042.h5.
std::string snapshot_file_name(int index);
// Whether `name` is a snapshot file's or the series' XDMF index's.
bool is_snapshot_series_file(const std::string& name);

}  // namespace fluidize
