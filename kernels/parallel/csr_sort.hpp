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

// The arrays of a counting sort, kept by the caller from one sort to the next so that a sort of
// the same sizes allocates nothing: the rows out (offsets, members) and two scratch arrays.
template <class IntView>
struct BinBuffers {
  IntView offsets;  // bins + 1
  IntView members;  // n
  IntView cursor;   // bins
  IntView bin;      // n
};

// `view` with `size` entries: itself when it has them, else a new one (contents undefined).
template <class IntView>
void fit(IntView& view, const char* label, int size) {
  if (static_cast<int>(view.extent(0)) != size) view = IntView(Kokkos::view_alloc(Kokkos::WithoutInitializing, std::string(label)), size);
}

// Counting sort of items 0..n-1 into `bins` bins by bin_of(i) in [0, bins): count, scan, fill with
// atomic cursors, then each bin sorted by item index so the order does not depend on the atomics.
// Afterwards the items of bin b are members[offsets(b), offsets(b+1)), ascending.
template <class ExecSpace, class BinOf, class IntView>
void bin_by_key(int n, int bins, const BinOf& bin_of, BinBuffers<IntView>& buffers) {
  using Policy = Kokkos::RangePolicy<ExecSpace>;
  fit(buffers.offsets, "fluidize::bin_offsets", bins + 1);
  fit(buffers.members, "fluidize::bin_members", n);
  fit(buffers.cursor, "fluidize::bin_cursor", bins);
  fit(buffers.bin, "fluidize::bin_of", n);
  const IntView offsets = buffers.offsets;
  const IntView members = buffers.members;
  const IntView cursor = buffers.cursor;
  const IntView bin = buffers.bin;
  Kokkos::parallel_for(
      "fluidize::csr_clear_bins", Policy(0, bins + 1), KOKKOS_LAMBDA(const int b) {
        offsets(b) = 0;
        if (b < bins) cursor(b) = 0;
      });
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
