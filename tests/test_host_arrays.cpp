// Checkpoints hold views in row-major order whatever their layout, so that a checkpoint written
// by a CUDA build (LayoutLeft views) restarts an OpenMP build (LayoutRight) and back: a view
// written with one layout and read into the other holds the same values at the same indices.
#include <gtest/gtest.h>

#include "kernels/parallel/host_arrays.hpp"
#include "tests/test_harness.hpp"

namespace {

using Left3 = Kokkos::View<double* [3], Kokkos::LayoutLeft, Kokkos::HostSpace>;
using Right3 = Kokkos::View<double* [3], Kokkos::LayoutRight, Kokkos::HostSpace>;

double value(int i, int k) { return 10.0 * i + k + 0.5; }

TEST(HostArrays, LayoutLeftWrittenLayoutRightRead) {
  const int n = 7;
  Left3 left("left", n);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) left(i, k) = value(i, k);
  const std::vector<double> flat = fluidize::to_host_vector(left);
  ASSERT_EQ(flat.size(), 3u * n);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(flat[3 * i + k], value(i, k)) << i << " " << k;  // row-major
  // The memory order differs: what a raw copy of the bytes would have scrambled.
  EXPECT_NE(left.data()[1], value(0, 1));

  Right3 right("right", n);
  fluidize::from_host_vector(right, flat, "force");
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(right(i, k), value(i, k)) << i << " " << k;
  EXPECT_EQ(fluidize::to_host_vector(right), flat);  // and back: the same file

  Left3 again("again", n);
  fluidize::from_host_vector(again, fluidize::to_host_vector(right), "force");
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(again(i, k), value(i, k));
}

TEST(HostArrays, RankThreeAndTheLengthChecked) {
  Kokkos::View<double** [2], Kokkos::LayoutLeft, Kokkos::HostSpace> a("a", 3, 4);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j)
      for (int c = 0; c < 2; ++c) a(i, j, c) = 100 * i + 10 * j + c;
  Kokkos::View<double** [2], Kokkos::LayoutRight, Kokkos::HostSpace> b("b", 3, 4);
  fluidize::from_host_vector(b, fluidize::to_host_vector(a), "wall_history");
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j)
      for (int c = 0; c < 2; ++c) EXPECT_EQ(b(i, j, c), a(i, j, c));
  try {
    fluidize::from_host_vector(b, std::vector<double>(5), "wall_history");
    FAIL() << "a short array was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "'wall_history' has 5 values, expected 24");
  }
}

}  // namespace
