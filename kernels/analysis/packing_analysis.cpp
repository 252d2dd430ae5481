#include "kernels/analysis/packing_analysis.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <unordered_map>

#include "core/constants.hpp"
#include "core/quaternion.hpp"
#include "kernels/laws/ellipsoid.hpp"

namespace fluidize {

namespace {

// A uniform number in [0, 1) from three lattice indices (splitmix64): jittered sampling
// without aliasing against ordered packings, and the same answer on every run.
double jitter(long long a, long long b, long long c, int axis) {
  unsigned long long z = static_cast<unsigned long long>(a) * 0x9E3779B97F4A7C15ULL ^
                         static_cast<unsigned long long>(b) * 0xC2B2AE3D27D4EB4FULL ^
                         static_cast<unsigned long long>(c) * 0x165667B19E3779F9ULL ^
                         static_cast<unsigned long long>(axis + 1) * 0x27D4EB2F165667C5ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * (1.0 / 9007199254740992.0);
}

// Solid indicator on a lattice: which lattice points lie inside any particle.
class SolidLattice {
 public:
  // A lattice point visits a y cell twice when the periodic thickness has fewer than 3 cells;
  // harmless, since solid() stops at the first particle that contains it.
  SolidLattice(const PackingInput& in, double cell)
      : in_(in), cell_(cell), ny_(std::max(1, static_cast<int>(std::floor(in.box.length_y() / cell)))) {
    const int n = static_cast<int>(in.shape.size());
    frames_.reserve(n);
    for (int i = 0; i < n; ++i) {
      const Quat q{in.quaternion[4 * i], in.quaternion[4 * i + 1], in.quaternion[4 * i + 2], in.quaternion[4 * i + 3]};
      frames_.push_back(ellipsoid_frame(q, in.shapes[in.shape[i]].semi_axes));
      const Vec3 c = centre(i);
      cells_[pack(index(c.x - in.box.lo.x), y_index(c.y), index(c.z - in.box.lo.z))].push_back(i);
    }
  }
  Vec3 centre(int i) const { return {in_.position[3 * i], in_.position[3 * i + 1], in_.position[3 * i + 2]}; }
  bool solid(Vec3 p) const {
    const int ix = index(p.x - in_.box.lo.x), iz = index(p.z - in_.box.lo.z);
    const int iy = y_index(p.y);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          int cy = iy + dy;
          if (in_.box.periodic_y) cy = ((cy % ny_) + ny_) % ny_;
          const auto it = cells_.find(pack(ix + dx, cy, iz + dz));
          if (it == cells_.end()) continue;
          for (int i : it->second) {
            const Vec3 d = in_.box.displacement(centre(i), p);
            if (quadratic_form(frames_[i].A, d) <= 1.0) return true;
          }
        }
    return false;
  }

 private:
  int index(double offset) const { return static_cast<int>(std::floor(offset / cell_)); }
  int y_index(double y) const {
    const int iy = static_cast<int>(std::floor((y - in_.box.lo.y) / (in_.box.length_y() / ny_)));
    return std::clamp(iy, 0, ny_ - 1);
  }
  long long pack(int ix, int iy, int iz) const { return (static_cast<long long>(ix) * 1000003LL + iy) * 1000033LL + iz; }

  const PackingInput& in_;
  double cell_;
  int ny_;
  std::vector<EllipsoidFrame> frames_;
  std::unordered_map<long long, std::vector<int>> cells_;
};

}  // namespace

PackingMeasurement measure_packing(const PackingInput& in) {
  PackingMeasurement m;
  const int n = static_cast<int>(in.shape.size());
  if (n == 0) {
    m.note = "no particles";
    return m;
  }
  double d_max = 0, d_min = 1e300, r_max = 0;
  for (const Shape& s : in.shapes) {
    d_max = std::max(d_max, 2 * s.bounding_radius);
    d_min = std::min(d_min, s.equivalent_diameter);
    r_max = std::max(r_max, s.bounding_radius);
  }
  const Box& box = in.box;
  const SolidLattice lattice(in, 2 * r_max);
  const double h = d_min / 6;  // lattice spacing: ~0.1-0.3 % sampling error on a bed of ~100 d^3
  const double y_lo = box.lo.y + (box.periodic_y ? 0.0 : d_max);
  const double y_hi = box.hi.y - (box.periodic_y ? 0.0 : d_max);
  const double x_lo = box.lo.x + 2 * d_max, x_hi = box.hi.x - 2 * d_max;
  if (x_hi - x_lo < 2 * d_max) {
    m.note = "domain too narrow for a region 2 d_max clear of the side walls";
    return m;
  }
  // One jittered sample per lattice cell of size h.
  auto slice_fraction = [&](double z0, double z1, long long& solid, long long& total) {
    const long long nz = static_cast<long long>((z1 - z0) / h), ny = static_cast<long long>((y_hi - y_lo) / h),
                    nx = static_cast<long long>((x_hi - x_lo) / h);
    const long long kz0 = std::llround(z0 / h);
    for (long long kz = 0; kz < nz; ++kz)
      for (long long ky = 0; ky < ny; ++ky)
        for (long long kx = 0; kx < nx; ++kx) {
          const Vec3 p{x_lo + (kx + jitter(kx, ky, kz + kz0, 0)) * h, y_lo + (ky + jitter(kx, ky, kz + kz0, 1)) * h,
                       z0 + (kz + jitter(kx, ky, kz + kz0, 2)) * h};
          ++total;
          solid += lattice.solid(p) ? 1 : 0;
        }
  };

  // Solid-fraction profile in slices of d_max, to find the free surface.
  double z_top = box.lo.z;
  for (int i = 0; i < n; ++i) z_top = std::max(z_top, in.position[3 * i + 2] + r_max);
  std::vector<double> profile;
  for (double z = box.lo.z; z < z_top; z += d_max) {
    long long solid = 0, total = 0;
    slice_fraction(z, z + d_max, solid, total);
    profile.push_back(total ? static_cast<double>(solid) / total : 0.0);
  }
  std::vector<double> sorted = profile;
  std::sort(sorted.begin(), sorted.end());
  const double median = sorted[sorted.size() / 2];
  int top_slice = static_cast<int>(profile.size()) - 1;
  while (top_slice > 0 && profile[top_slice] < 0.5 * median) --top_slice;
  m.bed_height = (top_slice + 1) * d_max;
  m.region_x_lo = x_lo;
  m.region_x_hi = x_hi;
  m.region_z_lo = box.lo.z + 3 * d_max;
  m.region_z_hi = box.lo.z + m.bed_height - 3 * d_max;
  if (m.region_z_hi - m.region_z_lo < 2 * d_max) {
    std::ostringstream os;
    os << "bed too shallow (" << m.bed_height / d_max << " d_max) for a region 3 d_max clear of floor and surface";
    m.note = os.str();
    return m;
  }

  long long solid = 0, total = 0;
  slice_fraction(m.region_z_lo, m.region_z_hi, solid, total);
  const double phi = static_cast<double>(solid) / total;
  m.porosity = 1 - phi;
  // Lattice points are correlated over a particle; count one independent sample per particle volume.
  const double independent = std::max(1.0, total * h * h * h / (pi / 6 * d_min * d_min * d_min));
  m.porosity_standard_error = std::sqrt(phi * (1 - phi) / independent);

  Eigen::Matrix3d order = Eigen::Matrix3d::Zero();
  double p2 = 0, contacts = 0;
  int count = 0;
  for (int i = 0; i < n; ++i) {
    const double x = in.position[3 * i], z = in.position[3 * i + 2];
    if (x < x_lo || x > x_hi || z < m.region_z_lo || z > m.region_z_hi) continue;
    const Quat q{in.quaternion[4 * i], in.quaternion[4 * i + 1], in.quaternion[4 * i + 2], in.quaternion[4 * i + 3]};
    const Vec3 u = rotate(q, Vec3{0, 0, 1});
    const Eigen::Vector3d e(u.x, u.y, u.z);
    order += 1.5 * e * e.transpose() - 0.5 * Eigen::Matrix3d::Identity();
    p2 += 1.5 * u.z * u.z - 0.5;
    contacts += in.coordination.empty() ? 0 : in.coordination[i];
    ++count;
  }
  m.particles_in_region = count;
  if (count > 0) {
    m.coordination_number = contacts / count;
    m.order_parameter = p2 / count;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(order / count);
    m.nematic_order = eig.eigenvalues().maxCoeff();
  }
  m.valid = true;
  std::ostringstream os;
  os << "jittered lattice sampling (spacing d_min/6) over x in [" << x_lo << ", " << x_hi << "], z in [" << m.region_z_lo << ", "
     << m.region_z_hi << "] m, " << total << " points";
  m.note = os.str();
  return m;
}

}  // namespace fluidize
