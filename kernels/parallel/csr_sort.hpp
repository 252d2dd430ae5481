#pragma once
// Compressed-row building blocks shared by the DEM broad phase and the gas coupling: an exclusive
// scan, per-row sorting, and a counting sort of items into bins whose rows come out in ascending
// item order. Integer atomics only, so every row's content and order is the same on any thread
// count and backend, and sums gathered row by row are bitwise reproducible.
#include <Kokkos_Core.hpp>
#include <string>

namespace fluidize::csr {

// Sorts a short run of ints in place; bins and list rows hold tens of entries.
KOKKOS_INLINE_FUNCTION void insertion_sort(int* a, int n) {
  for (int k = 1; k < n; ++k) {
    const int v = a[k];
    int m = k - 1;
    while (m >= 0 && a[m] > v) {
      a[m + 1] = a[m];
      --m;
    }
    a[m + 1] = v;
  }
}

// counts(k) for k < n in, exclusive prefix sums out, counts(n) = total; returns the total.
template <class ExecSpace, class View>
int exclusive_scan_in_place(const View& counts) {
  const int n = static_cast<int>(counts.extent(0));
  int total = 0;
  Kokkos::parallel_scan(
      "fluidize::csr_scan", Kokkos::RangePolicy<ExecSpace>(0, n),
      KOKKOS_LAMBDA(const int k, int& partial, const bool final) {
        const int c = counts(k);
        if (final) counts(k) = partial;
        partial += c;
      },
      total);
  return total;
}

// Sorts every row [row_offsets(r), row_offsets(r+1)) of `entries`.
template <class ExecSpace, class OffsetView, class EntryView>
void sort_rows(const OffsetView& row_offsets, const EntryView& entries) {
  const int rows = static_cast<int>(row_offsets.extent(0)) - 1;
  Kokkos::parallel_for(
      "fluidize::csr_sort_rows", Kokkos::RangePolicy<ExecSpace>(0, rows), KOKKOS_LAMBDA(const int r) {
        insertion_sort(entries.data() + row_offsets(r), row_offsets(r + 1) - row_offsets(r));
      });
}

// Counting sort of items 0..n-1 into `bins` bins by bin_of(i) in [0, bins): count, scan, fill with
// atomic cursors, then each bin sorted by item index so the order does not depend on the atomics.
// Afterwards the items of bin b are members[offsets(b), offsets(b+1)), ascending.
template <class ExecSpace, class BinOf, class IntView>
void bin_by_key(int n, int bins, const BinOf& bin_of, IntView& offsets_out, IntView& members_out) {
  using Policy = Kokkos::RangePolicy<ExecSpace>;
  offsets_out = IntView("fluidize::bin_offsets", bins + 1);
  members_out = IntView("fluidize::bin_members", n);
  IntView cursor("fluidize::bin_cursor", bins);
  IntView bin(Kokkos::ViewAllocateWithoutInitializing("fluidize::bin_of"), n);
  const IntView offsets = offsets_out;
  const IntView members = members_out;
  Kokkos::parallel_for(
      "fluidize::csr_count_bins", Policy(0, n), KOKKOS_LAMBDA(const int i) {
        const int b = bin_of(i);
        bin(i) = b;
        Kokkos::atomic_add(&offsets(b), 1);
      });
  exclusive_scan_in_place<ExecSpace>(offsets);
  Kokkos::parallel_for(
      "fluidize::csr_fill_bins", Policy(0, n), KOKKOS_LAMBDA(const int i) {
        const int b = bin(i);
        members(offsets(b) + Kokkos::atomic_fetch_add(&cursor(b), 1)) = i;
      });
  sort_rows<ExecSpace>(offsets, members);
}

}  // namespace fluidize::csr
