#pragma once
// One place for what moved between Kokkos 3.4 and 4.x, so no other file needs an #if.
#include <Kokkos_Core.hpp>

namespace fluidize::kx {

#if KOKKOS_VERSION >= 30600
using Kokkos::abs;
using Kokkos::cbrt;
using Kokkos::cos;
using Kokkos::exp;
using Kokkos::fmax;
using Kokkos::floor;
using Kokkos::fmin;
using Kokkos::isfinite;
using Kokkos::log;
using Kokkos::log10;
using Kokkos::pow;
using Kokkos::sin;
using Kokkos::sqrt;
#else
using Kokkos::Experimental::cbrt;
using Kokkos::Experimental::cos;
using Kokkos::Experimental::exp;
using Kokkos::Experimental::fabs;
using Kokkos::Experimental::fmax;
using Kokkos::Experimental::floor;
using Kokkos::Experimental::fmin;
using Kokkos::Experimental::isfinite;
using Kokkos::Experimental::log;
using Kokkos::Experimental::log10;
using Kokkos::Experimental::pow;
using Kokkos::Experimental::sin;
using Kokkos::Experimental::sqrt;
KOKKOS_INLINE_FUNCTION double abs(double x) { return fabs(x); }
#endif

}  // namespace fluidize::kx

namespace fluidize {

// fmax / fmin for a first argument that is never NaN; like them, the result is a when b is NaN.
// One maxsd / minsd: on x86-64 fmax and fmin are libm calls, and they sat in the Newton loop's
// brackets and in every contact's force clip.
KOKKOS_FORCEINLINE_FUNCTION double max_with(double a, double b) { return b > a ? b : a; }
KOKKOS_FORCEINLINE_FUNCTION double min_with(double a, double b) { return b < a ? b : a; }

}  // namespace fluidize
