#pragma once
// Reductions whose result does not depend on the thread count: fixed blocks reduced in index
// order in parallel, then the block results in order on the host. Kokkos' own parallel_reduce
// combines per-thread partials, so the last bits of its floating-point sums change with the
// threads.
#include <Kokkos_Core.hpp>
#include <string>

namespace fluidize {

// A reduction of a struct of partial results: `Value()` is the identity and
// `value.add(other)` folds `other` in (sums in index order, extremes, counts). `term(i)` returns
// the Value of one index. Several diagnostics then take one pass over the particles.
template <class ExecSpace, class Value, class Term>
Value deterministic_reduce(const char* label, int n, const Term& term) {
  constexpr int block = 1024;
  const int blocks = (n + block - 1) / block;
  // Every block is written below: no zero-fill (on the host that was one more parallel launch per
  // sum, and the CG takes three sums per iteration).
  Kokkos::View<Value*, typename ExecSpace::memory_space> partial(
      Kokkos::view_alloc(Kokkos::WithoutInitializing, std::string(label)), blocks);
  Kokkos::parallel_for(
      label, Kokkos::RangePolicy<ExecSpace>(0, blocks), KOKKOS_LAMBDA(const int b) {
        const int end = (b + 1) * block < n ? (b + 1) * block : n;
        Value s;
        for (int i = b * block; i < end; ++i) s.add(term(i));
        partial(b) = s;
      });
  const auto host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), partial);
  Value total;
  for (int b = 0; b < blocks; ++b) total.add(host(b));
  return total;
}

// One sum: a reduction of a single double.
struct SumOfOne {
  double value = 0;
  KOKKOS_INLINE_FUNCTION void add(const SumOfOne& other) { value += other.value; }
};

template <class ExecSpace, class Term>
double deterministic_sum(const char* label, int n, const Term& term) {
  return deterministic_reduce<ExecSpace, SumOfOne>(label, n, KOKKOS_LAMBDA(const int i) { return SumOfOne{term(i)}; })
      .value;
}

}  // namespace fluidize
