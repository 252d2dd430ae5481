#pragma once
// Device helpers of the staggered gas grid: neighbouring face values with the boundary
// conditions applied, the porosity a face carries in the continuity fluxes, and the momentum
// fluxes through the control volume around a face.
#include <Kokkos_Core.hpp>

#include "core/kokkos_compat.hpp"
#include "fluid/gas_grid.hpp"

namespace fluidize::gas_detail {

// Three face arrays, one per velocity component, addressable by the axis.
template <class V>
struct FaceTriple {
  V x, y, z;
  KOKKOS_INLINE_FUNCTION const V& operator[](int d) const { return d == 0 ? x : (d == 1 ? y : z); }
};

// The d-velocity at the face (c[0], c[1], c[2]) of the d-face array shifted by `step` cells along e.
// Along d the neighbour is the next face (boundary faces hold their boundary values). Across a
// wall or the distributor a ghost value mirrors the face (no slip half a cell away); beyond the
// open top the velocity has zero gradient.
template <class V>
KOKKOS_INLINE_FUNCTION double shifted_face_value(const GasGrid& g, const V& ud, int d, const int c[3], int e,
                                                 int step) {
  int s[3] = {c[0], c[1], c[2]};
  const double phi = ud(g.face(d, c[0], c[1], c[2]));
  if (e == d) {
    const int n = g.face_count_along(d);
    int m = c[d] + step;
    if (g.periodic(d)) m = ((m % n) + n) % n;
    if (m < 0 || m >= n) return phi;  // only reached for a boundary face itself; not used there
    s[d] = m;
    return ud(g.face(d, s[0], s[1], s[2]));
  }
  const int n = g.cells_along(e);
  int m = c[e] + step;
  if (g.periodic(e)) {
    m = ((m % n) + n) % n;
  } else if (m < 0 || m >= n) {
    return (e == 2 && m >= n) ? phi : -phi;
  }
  s[e] = m;
  return ud(g.face(d, s[0], s[1], s[2]));
}

// The porosity of the d-face c in the continuity flux eps u: the mean of the two cells beside an
// interior face, the one cell's value at the distributor and the open top, 0 at a wall.
template <class V>
KOKKOS_INLINE_FUNCTION double face_porosity(const GasGrid& g, const V& eps, int d, const int c[3]) {
  const FaceKind kind = g.face_kind(d, c[d]);
  if (kind == FaceKind::wall) return 0;
  int below[3] = {c[0], c[1], c[2]};
  below[d] = g.cell_below_face(d, c[d]);
  if (kind == FaceKind::inflow) return eps(g.cell(c[0], c[1], c[2]));
  if (kind == FaceKind::outflow) return eps(g.cell(below[0], below[1], below[2]));
  return 0.5 * (eps(g.cell(below[0], below[1], below[2])) + eps(g.cell(c[0], c[1], c[2])));
}

// How cell c reads its interstitial velocity along d: the mean over its d-faces of the
// superficial flux eps_f u_f, over its own porosity eps_c, so that a uniform flow through a
// porosity step gives each cell exactly U / eps_c. Faces whose velocity is an unknown of the gas's
// momentum equation (interior) enter with eps_f / eps_c; the distributor's flux U and a wall's 0
// are known and enter as `known_flux`; the open top is left out (its velocity follows from
// continuity after the step). The gas takes the particles' drag back through the same stencil
// (GasSolver::face_coefficients), so the exchange stays exact.
struct CellVelocityStencil {
  int count = 0;          // faces in the mean
  int interior = 0;       // of them, interior faces: positions along d and their eps_f / eps_c
  int position[2] = {0, 0};
  double factor[2] = {0, 0};
  double known_flux = 0;  // sum of eps_f u_f over the known faces [m/s]
};

template <class V>
KOKKOS_INLINE_FUNCTION CellVelocityStencil cell_velocity_stencil(const GasGrid& g, const V& eps, int d,
                                                                 const int c[3], double superficial_velocity) {
  CellVelocityStencil st;
  const int lower = c[d], upper = g.face_above_cell(d, c[d]);
  const int faces = upper == lower ? 1 : 2;
  const int cell = g.cell(c[0], c[1], c[2]);
  const double e = eps(cell);
  for (int t = 0; t < faces; ++t) {
    const int m = t == 0 ? lower : upper;
    const FaceKind kind = g.face_kind(d, m);
    if (kind == FaceKind::outflow) continue;
    ++st.count;
    if (kind == FaceKind::inflow) {
      st.known_flux += superficial_velocity;
    } else if (kind == FaceKind::interior) {
      int f[3] = {c[0], c[1], c[2]};
      f[d] = m;
      st.position[st.interior] = m;
      st.factor[st.interior] = e > 0 ? face_porosity(g, eps, d, f) / e : 1.0;
      ++st.interior;
    }
  }
  return st;
}

// The continuity flux eps u through the e-face at f (porosity `eps` of the time it belongs to).
template <class E, class V>
KOKKOS_INLINE_FUNCTION double continuity_flux(const GasGrid& g, const E& eps, const V& ue, int e, const int f[3]) {
  return face_porosity(g, eps, e, f) * ue(g.face(e, f[0], f[1], f[2]));
}

// div(eps u) of cell c from the continuity fluxes through its faces (a single periodic cell along
// an axis has one face there, hence no flux across it).
template <class E, class V>
KOKKOS_INLINE_FUNCTION double flux_divergence(const GasGrid& g, const E& eps, const FaceTriple<V>& vel, const int c[3]) {
  double divergence = 0;
  for (int d = 0; d < 3; ++d) {
    int hi[3] = {c[0], c[1], c[2]};
    hi[d] = g.face_above_cell(d, c[d]);
    const int f_lo = g.face(d, c[0], c[1], c[2]), f_hi = g.face(d, hi[0], hi[1], hi[2]);
    if (f_lo == f_hi) continue;
    divergence += (continuity_flux(g, eps, vel[d], d, hi) - continuity_flux(g, eps, vel[d], d, c)) / g.spacing(d);
  }
  return divergence;
}

// Flux of the d-velocity through side `step` (+1 or -1) along e of the control volume around the
// interior d-face c: the continuity flux eps u_e at that side (interpolated from the faces that
// meet there) times the upwind value of u_d. Upwind values beyond a wall or the distributor are
// the boundary's (zero); beyond the open top, the face's own. Summed over all momentum faces,
// these fluxes cancel pairwise: the advection term conserves momentum.
template <class E, class V>
KOKKOS_INLINE_FUNCTION double momentum_flux(const GasGrid& g, const E& eps, const FaceTriple<V>& vel, int d,
                                            const int c[3], int e, int step) {
  const V& ud = vel[d];
  const double phi = ud(g.face(d, c[0], c[1], c[2]));
  double mass = 0, neighbor = 0;
  if (e == d) {
    int nb[3] = {c[0], c[1], c[2]};
    const int n = g.face_count_along(d);
    nb[d] = g.periodic(d) ? ((c[d] + step) % n + n) % n : c[d] + step;
    mass = 0.5 * (continuity_flux(g, eps, ud, d, c) + continuity_flux(g, eps, ud, d, nb));
    neighbor = ud(g.face(d, nb[0], nb[1], nb[2]));
  } else {
    int below[3] = {c[0], c[1], c[2]}, above[3] = {c[0], c[1], c[2]};
    below[d] = g.cell_below_face(d, c[d]);
    if (step > 0) {
      below[e] = g.face_above_cell(e, below[e]);
      above[e] = g.face_above_cell(e, above[e]);
    }
    mass = 0.5 * (continuity_flux(g, eps, vel[e], e, below) + continuity_flux(g, eps, vel[e], e, above));
    const int n = g.cells_along(e);
    int m = c[e] + step;
    if (g.periodic(e)) m = ((m % n) + n) % n;
    if (m < 0 || m >= n) {
      neighbor = (e == 2 && m >= n) ? phi : 0.0;
    } else {
      int s[3] = {c[0], c[1], c[2]};
      s[e] = m;
      neighbor = ud(g.face(d, s[0], s[1], s[2]));
    }
  }
  const double upwind = step > 0 ? (mass > 0 ? phi : neighbor) : (mass > 0 ? neighbor : phi);
  return mass * upwind;
}

// The wall shear stress of the standard (Launder-Spalding) wall function: the log law
// u_p / u_tau = ln(E y*) / kappa with u_tau = C_mu^(1/4) k_p^(1/2) beyond y* = 11.225, the viscous
// sublayer mu u_p / y_p below it. Sign of u_p, magnitude tau_w [Pa].
struct LogLawWall {
  bool enabled = true;  // false: no-slip with mu + mu_t, as at any other no-slip face
  double density = 1.205, viscosity = 1.8e-5, c_mu_quarter = 0.5477, kappa = 0.41, e_constant = 9.793;
  KOKKOS_INLINE_FUNCTION double friction_velocity(double k_p) const { return c_mu_quarter * kx::sqrt(k_p); }
  KOKKOS_INLINE_FUNCTION double shear(double u_p, double k_p, double y_p) const {
    const double u_tau = friction_velocity(k_p);
    const double y_star = density * u_tau * y_p / viscosity;
    if (y_star <= 11.225) return viscosity * u_p / y_p;
    return density * u_tau * kappa * u_p / kx::log(e_constant * y_star);
  }
};

// The viscous term div(mu_e grad u_d) at the interior d-face c for a viscosity mu + mu_t(x) with
// mu_t at cell centres: each side's flux carries the viscosity where it is taken, the cell's
// between two d-faces along d, the mean of the (up to) four cells around the edge across e. With
// mu_t = 0 it is mu times the Laplacian of shifted_face_value's stencil. Across a side wall the
// shear is the wall function's (k: the turbulent kinetic energy at cell centres).
template <class V, class C>
KOKKOS_INLINE_FUNCTION double variable_viscous_term(const GasGrid& g, const V& ud, const C& mu_t, const C& k,
                                                    const LogLawWall& wall, double mu, int d, const int c[3]) {
  const double phi = ud(g.face(d, c[0], c[1], c[2]));
  int below[3] = {c[0], c[1], c[2]};
  below[d] = g.cell_below_face(d, c[d]);
  const int cell_below = g.cell(below[0], below[1], below[2]), cell_above = g.cell(c[0], c[1], c[2]);
  const double face_mu_t = 0.5 * (mu_t(cell_below) + mu_t(cell_above));
  double term = 0;
  for (int e = 0; e < 3; ++e) {
    const double he = g.spacing(e);
    for (int step = -1; step <= 1; step += 2) {
      double side_mu_t = face_mu_t;
      if (e == d) {
        side_mu_t = mu_t(step < 0 ? cell_below : cell_above);
      } else {
        const int m = g.neighbor_index(e, c[e], step);
        if (m >= 0) {
          int lo[3] = {below[0], below[1], below[2]}, hi[3] = {c[0], c[1], c[2]};
          lo[e] = m;
          hi[e] = m;
          side_mu_t = 0.5 * (face_mu_t + 0.5 * (mu_t(g.cell(lo[0], lo[1], lo[2])) + mu_t(g.cell(hi[0], hi[1], hi[2]))));
        } else if (e != 2 && wall.enabled) {  // a side wall: the log law, half a cell from the face
          const double k_p = 0.5 * (k(cell_below) + k(cell_above));
          term -= wall.shear(phi, k_p, 0.5 * he) / he;
          continue;
        }
      }
      const double neighbor = shifted_face_value(g, ud, d, c, e, step);
      term += (mu + side_mu_t) * (neighbor - phi) / (he * he);
    }
  }
  return term;
}

}  // namespace fluidize::gas_detail
