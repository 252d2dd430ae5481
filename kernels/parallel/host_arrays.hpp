#pragma once
// Views copied to and from flat host arrays (checkpoints, snapshots) in row-major order whatever
// the view's layout: a CUDA build's LayoutLeft and an OpenMP build's LayoutRight write the same
// file, and either reads the other's. Host code, at output and restart only.
#include <Kokkos_Core.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace fluidize {

// The view's values, index (i, k, c) at (i m + k) l + c.
template <class View>
std::vector<typename View::non_const_value_type> to_host_vector(const View& v) {
  auto host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), v);
  static_assert(View::rank >= 1 && View::rank <= 3, "views of rank 1 to 3");
  std::size_t count = 1;
  for (unsigned r = 0; r < View::rank; ++r) count *= host.extent(r);
  std::vector<typename View::non_const_value_type> out(count);
  if constexpr (View::rank == 1) {
    for (std::size_t i = 0; i < host.extent(0); ++i) out[i] = host(i);
  } else if constexpr (View::rank == 2) {
    const std::size_t m = host.extent(1);
    for (std::size_t i = 0; i < host.extent(0); ++i)
      for (std::size_t k = 0; k < m; ++k) out[i * m + k] = host(i, k);
  } else {
    const std::size_t m = host.extent(1), l = host.extent(2);
    for (std::size_t i = 0; i < host.extent(0); ++i)
      for (std::size_t k = 0; k < m; ++k)
        for (std::size_t c = 0; c < l; ++c) out[(i * m + k) * l + c] = host(i, k, c);
  }
  return out;
}

// The inverse; a length other than the view's is a std::runtime_error naming `what`.
template <class View, class T>
void from_host_vector(const View& v, const std::vector<T>& data, const std::string& what) {
  auto host = Kokkos::create_mirror_view(v);
  std::size_t count = 1;
  for (unsigned r = 0; r < View::rank; ++r) count *= host.extent(r);
  if (data.size() != count)
    throw std::runtime_error("'" + what + "' has " + std::to_string(data.size()) + " values, expected " +
                             std::to_string(count));
  if constexpr (View::rank == 1) {
    for (std::size_t i = 0; i < host.extent(0); ++i) host(i) = data[i];
  } else if constexpr (View::rank == 2) {
    const std::size_t m = host.extent(1);
    for (std::size_t i = 0; i < host.extent(0); ++i)
      for (std::size_t k = 0; k < m; ++k) host(i, k) = data[i * m + k];
  } else {
    const std::size_t m = host.extent(1), l = host.extent(2);
    for (std::size_t i = 0; i < host.extent(0); ++i)
      for (std::size_t k = 0; k < m; ++k)
        for (std::size_t c = 0; c < l; ++c) host(i, k, c) = data[(i * m + k) * l + c];
  }
  Kokkos::deep_copy(v, host);
}

}  // namespace fluidize
