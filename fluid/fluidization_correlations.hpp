#pragma once
// Correlations for the minimum fluidization and minimum bubbling velocities, printed beside an
// experiment's own U_mf and U_mb. SI units throughout; d is the particle's volume-equivalent
// diameter, phi its sphericity, eps the bed porosity, and the Archimedes number
// Ar = rho_g (rho_p - rho_g) g d^3 / mu^2. Host code.
#include <cmath>
#include <string>

namespace fluidize::correlations {

struct Fluid {
  double density = 1.205;     // rho_g [kg/m^3]
  double viscosity = 1.8e-5;  // mu [Pa s]
};

struct Powder {
  double diameter = 0;  // d [m]
  double density = 0;   // rho_p [kg/m^3]
};

inline double archimedes_number(const Powder& p, const Fluid& f, double g) {
  return f.density * (p.density - f.density) * g * p.diameter * p.diameter * p.diameter /
         (f.viscosity * f.viscosity);
}

// Wen & Yu, AIChE J. 12 (1966) 610: Re_mf = sqrt(33.7^2 + 0.0408 Ar) - 33.7.
inline double wen_yu_umf(const Powder& p, const Fluid& f, double g) {
  const double re = std::sqrt(33.7 * 33.7 + 0.0408 * archimedes_number(p, f, g)) - 33.7;
  return re * f.viscosity / (f.density * p.diameter);
}

// Ergun, Chem. Eng. Prog. 48 (1952) 89, with sphericity, at the bed's weight per height
// (1 - eps)(rho_p - rho_g) g: 1.75 Re^2 / (phi eps^3) + 150 (1 - eps) Re / (phi^2 eps^3) = Ar,
// solved for Re_mf.
inline double ergun_umf(const Powder& p, const Fluid& f, double g, double eps_mf, double sphericity) {
  const double e3 = eps_mf * eps_mf * eps_mf;
  const double a = 1.75 / (sphericity * e3);
  const double b = 150 * (1 - eps_mf) / (sphericity * sphericity * e3);
  const double ar = archimedes_number(p, f, g);
  // The positive root of a Re^2 + b Re - Ar = 0, in the form without cancellation.
  const double re = 2 * ar / (b + std::sqrt(b * b + 4 * a * ar));
  return re * f.viscosity / (f.density * p.diameter);
}

// Baeyens & Geldart, Powder Technol. 9 (1974) 55 (fine powders):
// U_mf = (rho_p - rho_g)^0.934 g^0.934 d^1.8 / (1110 mu^0.87 rho_g^0.066).
inline double baeyens_geldart_umf(const Powder& p, const Fluid& f, double g) {
  return std::pow(p.density - f.density, 0.934) * std::pow(g, 0.934) * std::pow(p.diameter, 1.8) /
         (1110 * std::pow(f.viscosity, 0.87) * std::pow(f.density, 0.066));
}

// Abrahamsen & Geldart, Powder Technol. 26 (1980) 35: U_mb = 2.07 exp(0.716 F) d rho_g^0.06 /
// mu^0.347, F the mass fraction of fines below 45 um (0 for a mono-sized powder).
inline double abrahamsen_geldart_umb(const Powder& p, const Fluid& f, double fines_fraction = 0) {
  return 2.07 * std::exp(0.716 * fines_fraction) * p.diameter * std::pow(f.density, 0.06) /
         std::pow(f.viscosity, 0.347);
}

// The paper's eq. 11 (Gan, Zhou & Yu, AIChE J. 62 (2016) 62-77), from its simulations of
// spheroids of aspect ratio alpha: U_mf = (rho_p - rho_g) g eps^3.041 alpha^0.298 d^2.06 /
// (78.89 (1 - eps) mu), at the bed's own porosity at U_mf.
struct PowerLawUmf {
  double constant = 78.89, porosity_exponent = 3.041, aspect_exponent = 0.298, diameter_exponent = 2.06;
};
inline double power_law_umf(const Powder& p, const Fluid& f, double g, double eps_mf, double alpha,
                            const PowerLawUmf& law = {}) {
  return (p.density - f.density) * g * std::pow(eps_mf, law.porosity_exponent) *
         std::pow(alpha, law.aspect_exponent) * std::pow(p.diameter, law.diameter_exponent) /
         (law.constant * (1 - eps_mf) * f.viscosity);
}

// The Geldart group the correlations give: a powder bubbles at U_mf (group B) when
// Abrahamsen-Geldart's U_mb is at or below Baeyens-Geldart's U_mf, and expands homogeneously
// first (group A) above it. Cohesion (group C) and spouting (group D) are outside what these two
// correlations decide.
inline std::string geldart_group(const Powder& p, const Fluid& f, double g) {
  return abrahamsen_geldart_umb(p, f) > baeyens_geldart_umf(p, f, g) ? "A" : "B";
}

}  // namespace fluidize::correlations
