#pragma once
// A floating-point sum whose result does not depend on the thread count: fixed blocks summed
// in index order in parallel, then the block sums in order on the host. Kokkos' own
// parallel_reduce combines per-thread partials, so its last bits change with the threads.
#include <Kokkos_Core.hpp>
#include <string>

namespace fluidize {

template <class ExecSpace, class Term>
double deterministic_sum(const char* label, int n, const Term& term) {
  constexpr int block = 1024;
  const int blocks = (n + block - 1) / block;
  // Every block is written below: no zero-fill (on the host that was one more parallel launch per
  // sum, and the CG takes three sums per iteration).
  Kokkos::View<double*, typename ExecSpace::memory_space> partial(
      Kokkos::view_alloc(Kokkos::WithoutInitializing, std::string(label)), blocks);
  Kokkos::parallel_for(
      label, Kokkos::RangePolicy<ExecSpace>(0, blocks), KOKKOS_LAMBDA(const int b) {
        const int end = (b + 1) * block < n ? (b + 1) * block : n;
        double s = 0;
        for (int i = b * block; i < end; ++i) s += term(i);
        partial(b) = s;
      });
  const auto host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), partial);
  double total = 0;
  for (int b = 0; b < blocks; ++b) total += host(b);
  return total;
}

}  // namespace fluidize
