#pragma once
// The seed's cohesion figures as tables, computed with the library's own kernels (the
// common-normal gap solve for the closest points and curvature factor, the van der Waals law):
//   Fig. 1c: the interaction potential U_A(h) of two equal spheroids approaching face to face,
//            per aspect ratio, at one volume-equivalent diameter;
//   Fig. 7:  the force at h = h_min over the particle weight against d_p, per contact mode.
// "Face to face" puts the flattest sides together: oblate spheroids coaxial (axes along the line
// of centres, flat faces facing), prolate ones side by side with parallel axes. "Head to head"
// puts the most curved points together: oblate ones rim to rim (parallel axes, side by side),
// prolate ones tip to tip (coaxial). For a sphere both are the same.
#include <string>
#include <vector>

namespace fluidize {

enum class ContactMode { face_to_face, head_to_head };

struct VdwFigureSettings {
  double hamaker = 2.1e-21;   // A_H [J], the seed's default
  double h_min = 1e-9;        // contact separation of Fig. 7 [m], the seed's
  double density = 1349.5;    // rho_p [kg/m^3], the seed's
  double gravity = 9.81;      // [m/s^2]
  // Fig. 1c: the seed's OCR copy does not give the size; 50 um is its Group A case (Figs. 3-6).
  double potential_diameter = 50e-6;  // [m]
  std::vector<double> potential_aspect_ratios{0.25, 0.5, 1.0, 2.0, 3.5};
  double potential_h_lo = 1e-10, potential_h_hi = 1e-6;  // [m], log-spaced
  int potential_points = 81;
  // Fig. 7.
  std::vector<double> force_aspect_ratios{0.25, 0.5, 1.0, 2.0, 3.5};
  double size_lo = 25e-6, size_hi = 10e-3;  // d_p [m], log-spaced
  int size_points = 61;
};

// Two equal spheroids of size d_p and aspect ratio alpha placed at surface gap h in a mode.
struct SpheroidPairAtGap {
  double gap = 0;            // the gap the kernel measures for the placement [m] (= h to round-off)
  double eta_chi_sigma = 0;  // its curvature factor 2 / sqrt(det K) [m]
  double force = 0;          // |f| of seed eq. 7 at h with that factor, no cut-offs [N]
};
SpheroidPairAtGap spheroid_pair_at_gap(double hamaker, double d_p, double alpha, ContactMode mode, double h);

// U_A(h) = -integral from h to infinity of |f(h')| dh' for the same law and placement, no
// cut-offs: Gauss-Legendre in ln h' up to 1000 largest semi-axes (the rest is below 1e-16 U).
// One value; potential_table integrates a whole curve in one pass.
double interaction_potential(double hamaker, double d_p, double alpha, ContactMode mode, double h);

struct PotentialRow {
  double aspect_ratio = 0, d_p = 0, h = 0;
  double eta_chi_sigma = 0, force = 0, potential = 0;  // [m], [N], [J] (< 0: attraction)
};
std::vector<PotentialRow> potential_table(const VdwFigureSettings& settings);

struct ForceWeightRow {
  std::string mode;  // "face_to_face", "head_to_head", or "sphere" for alpha = 1
  double aspect_ratio = 0, d_p = 0, h = 0;
  double eta_chi_sigma = 0, force = 0, weight = 0, ratio = 0;  // [m], [N], m g [N], force / weight
};
std::vector<ForceWeightRow> force_weight_table(const VdwFigureSettings& settings);

// CSV with a header line; throws std::runtime_error when the file cannot be written.
void write_potential_csv(const std::string& path, const std::vector<PotentialRow>& rows);
void write_force_weight_csv(const std::string& path, const std::vector<ForceWeightRow>& rows);

inline const char* potential_csv_header() { return "aspect_ratio,d_p_m,h_m,eta_chi_sigma_m,force_N,potential_J"; }
inline const char* force_weight_csv_header() {
  return "mode,aspect_ratio,d_p_m,h_m,eta_chi_sigma_m,force_N,weight_N,force_over_weight";
}

}  // namespace fluidize
