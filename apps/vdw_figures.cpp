#include "apps/vdw_figures.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>

#include "core/constants.hpp"
#include "core/quaternion.hpp"
#include "core/shape.hpp"
#include "kernels/laws/ellipsoid.hpp"
#include "kernels/laws/surface_gap.hpp"
#include "kernels/laws/van_der_waals.hpp"

namespace fluidize {

namespace {


// Which placement a mode means for a shape: coaxial (symmetry axes along the line of centres)
// or side by side with parallel axes.
bool coaxial(double alpha, ContactMode mode) {
  return alpha < 1 ? mode == ContactMode::face_to_face : alpha > 1 && mode == ContactMode::head_to_head;
}

const char* mode_name(double alpha, ContactMode mode) {
  if (alpha == 1) return "sphere";
  return mode == ContactMode::face_to_face ? "face_to_face" : "head_to_head";
}

// The law itself: no lower clamp, and unshifted_force applies no upper cut-off.
VanDerWaals uncut_law(double hamaker) {
  VanDerWaals law;
  law.hamaker = hamaker;
  law.h_min = 0;
  law.h_max = std::numeric_limits<double>::infinity();
  return law;
}

// Integral of |f| over [h_a, h_b] by 5-point Gauss-Legendre in s = ln h (the integrand f e^s is
// smooth there and spans decades), on pieces at most 0.05 wide: error far below round-off.
double force_integral(double hamaker, double d_p, double alpha, ContactMode mode, double h_a, double h_b) {
  static const double node[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                                 0.9061798459386640};
  static const double weight[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                                   0.2369268850561891};
  const double s_a = std::log(h_a), s_b = std::log(h_b);
  const int pieces = std::max(1, static_cast<int>(std::ceil((s_b - s_a) / 0.05)));
  const double width = (s_b - s_a) / pieces;
  double sum = 0;
  for (int p = 0; p < pieces; ++p) {
    const double mid = s_a + (p + 0.5) * width;
    for (int k = 0; k < 5; ++k) {
      const double h = std::exp(mid + 0.5 * width * node[k]);
      sum += 0.5 * width * weight[k] * spheroid_pair_at_gap(hamaker, d_p, alpha, mode, h).force * h;
    }
  }
  return sum;
}

// Beyond 1000 largest semi-axes Pi(h) < (2e-3)^6 and the rest of the integral is below 1e-16 U.
double integration_top(double d_p, double alpha) {
  const Vec3 a = make_spheroid(d_p, alpha, 1.0).semi_axes;
  return 1000 * std::max({a.x, a.y, a.z});
}

std::vector<double> log_spaced(double lo, double hi, int n) {
  std::vector<double> v(n);
  for (int k = 0; k < n; ++k) v[k] = n == 1 ? lo : lo * std::pow(hi / lo, double(k) / (n - 1));
  return v;
}

struct CsvFile {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file;
  std::string path;
  explicit CsvFile(const std::string& p) : file(std::fopen(p.c_str(), "w"), &std::fclose), path(p) {
    if (!file) throw std::runtime_error(path + ": cannot open for writing: " + std::strerror(errno));
  }
  void finish() {
    if (std::fflush(file.get()) != 0 || std::ferror(file.get()))
      throw std::runtime_error(path + ": cannot write: " + std::strerror(errno));
  }
};

}  // namespace

SpheroidPairAtGap spheroid_pair_at_gap(double hamaker, double d_p, double alpha, ContactMode mode, double h) {
  const Vec3 semi = make_spheroid(d_p, alpha, 1.0).semi_axes;  // (r_e, r_e, r_p)
  const bool along = coaxial(alpha, mode);
  // Body z (the symmetry axis) turned onto x, the line of centres, or left along z.
  const Quat q = along ? axis_angle({0, 1, 0}, 0.5 * pi) : Quat{};
  const Vec3 r{(along ? 2 * semi.z : 2 * semi.x) + h, 0, 0};
  const EllipsoidFrame e = ellipsoid_frame(q, semi);
  const SurfaceGap g = minimum_surface_gap(r, e, e, Vec3{});
  SpheroidPairAtGap out;
  out.gap = g.gap;
  out.eta_chi_sigma = g.curvature_factor;
  out.force = uncut_law(hamaker).unshifted_force(h, g.curvature_factor, semi, semi);
  return out;
}

double interaction_potential(double hamaker, double d_p, double alpha, ContactMode mode, double h) {
  return -force_integral(hamaker, d_p, alpha, mode, h, integration_top(d_p, alpha));
}

std::vector<PotentialRow> potential_table(const VdwFigureSettings& s) {
  const std::vector<double> gaps = log_spaced(s.potential_h_lo, s.potential_h_hi, s.potential_points);
  const double d = s.potential_diameter;
  std::vector<PotentialRow> rows;
  for (double alpha : s.potential_aspect_ratios) {
    const ContactMode mode = ContactMode::face_to_face;
    std::vector<PotentialRow> curve(gaps.size());
    // From the top down, one interval at a time: U(h_k) = U(h_k+1) - integral over [h_k, h_k+1].
    double U = -force_integral(s.hamaker, d, alpha, mode, gaps.back(), integration_top(d, alpha));
    for (int k = static_cast<int>(gaps.size()) - 1; k >= 0; --k) {
      if (k + 1 < static_cast<int>(gaps.size())) U -= force_integral(s.hamaker, d, alpha, mode, gaps[k], gaps[k + 1]);
      const SpheroidPairAtGap p = spheroid_pair_at_gap(s.hamaker, d, alpha, mode, gaps[k]);
      curve[k] = {alpha, d, gaps[k], p.eta_chi_sigma, p.force, U};
    }
    rows.insert(rows.end(), curve.begin(), curve.end());
  }
  return rows;
}

std::vector<ForceWeightRow> force_weight_table(const VdwFigureSettings& s) {
  const std::vector<double> sizes = log_spaced(s.size_lo, s.size_hi, s.size_points);
  std::vector<ForceWeightRow> rows;
  for (double alpha : s.force_aspect_ratios) {
    for (ContactMode mode : {ContactMode::face_to_face, ContactMode::head_to_head}) {
      if (alpha == 1 && mode == ContactMode::head_to_head) continue;  // the same as face to face
      for (double d : sizes) {
        const SpheroidPairAtGap p = spheroid_pair_at_gap(s.hamaker, d, alpha, mode, s.h_min);
        ForceWeightRow r;
        r.mode = mode_name(alpha, mode);
        r.aspect_ratio = alpha;
        r.d_p = d;
        r.h = s.h_min;
        r.eta_chi_sigma = p.eta_chi_sigma;
        r.force = p.force;
        r.weight = s.density * pi / 6 * d * d * d * s.gravity;
        r.ratio = r.force / r.weight;
        rows.push_back(r);
      }
    }
  }
  return rows;
}

void write_potential_csv(const std::string& path, const std::vector<PotentialRow>& rows) {
  CsvFile f(path);
  std::fprintf(f.file.get(), "%s\n", potential_csv_header());
  for (const PotentialRow& r : rows)
    std::fprintf(f.file.get(), "%.6g,%.12g,%.12g,%.12g,%.12g,%.12g\n", r.aspect_ratio, r.d_p, r.h, r.eta_chi_sigma,
                 r.force, r.potential);
  f.finish();
}

void write_force_weight_csv(const std::string& path, const std::vector<ForceWeightRow>& rows) {
  CsvFile f(path);
  std::fprintf(f.file.get(), "%s\n", force_weight_csv_header());
  for (const ForceWeightRow& r : rows)
    std::fprintf(f.file.get(), "%s,%.6g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g\n", r.mode.c_str(), r.aspect_ratio,
                 r.d_p, r.h, r.eta_chi_sigma, r.force, r.weight, r.ratio);
  f.finish();
}

}  // namespace fluidize
