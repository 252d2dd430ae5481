#pragma once
// Mathematical constants, defined once for host and device code.

namespace fluidize {

inline constexpr double pi = 3.14159265358979323846;

}  // namespace fluidize
