#include "kernels/analysis/cluster_shapes.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/quaternion.hpp"

namespace fluidize {

namespace {

Eigen::Matrix3d rotation_of(const std::vector<double>& q, std::size_t i) {
  const Quat unit = normalized(Quat{q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]});
  const Mat3 r = rotation_matrix(unit);
  Eigen::Matrix3d m;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) m(a, b) = r(a, b);
  return m;
}

// R diag(a^2, b^2, c^2) R^T: the ellipsoid's half-width along u is sqrt(u^T S u), and S / 5 its
// own gyration tensor.
Eigen::Matrix3d squared_axes(const ClusterShapeInput& in, std::size_t i) {
  const Eigen::Matrix3d r = rotation_of(in.quaternion, i);
  const Eigen::Vector3d a2(in.semi_axes[3 * i] * in.semi_axes[3 * i], in.semi_axes[3 * i + 1] * in.semi_axes[3 * i + 1],
                           in.semi_axes[3 * i + 2] * in.semi_axes[3 * i + 2]);
  return r * a2.asDiagonal() * r.transpose();
}

ClusterShape shape_of(const ClusterShapeInput& in, const std::vector<std::size_t>& members, const ChainCriterion& c) {
  ClusterShape out;
  out.label = in.label[members.front()];
  out.members = static_cast<int>(members.size());
  const std::size_t ref = members.front();
  const Vec3 origin{in.position[3 * ref], in.position[3 * ref + 1], in.position[3 * ref + 2]};
  std::vector<Eigen::Vector3d> x;
  std::vector<double> volume;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double total = 0;
  for (std::size_t i : members) {
    const Vec3 d = in.box.displacement(origin, Vec3{in.position[3 * i], in.position[3 * i + 1], in.position[3 * i + 2]});
    x.emplace_back(d.x, d.y, d.z);
    volume.push_back(in.semi_axes[3 * i] * in.semi_axes[3 * i + 1] * in.semi_axes[3 * i + 2]);
    centre += volume.back() * x.back();
    total += volume.back();
  }
  centre /= total;
  Eigen::Matrix3d g = Eigen::Matrix3d::Zero();
  for (std::size_t k = 0; k < members.size(); ++k) {
    const Eigen::Vector3d r = x[k] - centre;
    g += volume[k] * (r * r.transpose() + squared_axes(in, members[k]) / 5.0);
  }
  g /= total;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(g);  // ascending eigenvalues
  const double l1 = eigen.eigenvalues()(2), l2 = eigen.eigenvalues()(1);
  out.elongation = l2 > 0 ? std::sqrt(l1 / l2) : 1.0;
  Eigen::Vector3d u = eigen.eigenvectors().col(2);
  // A sign fixed by the data, so that the axis does not flip between identical runs' builds.
  const int big = static_cast<int>(std::max_element(u.data(), u.data() + 3, [](double a, double b) {
                                     return std::abs(a) < std::abs(b);
                                   }) - u.data());
  if (u(big) < 0) u = -u;
  out.axis = {u(0), u(1), u(2)};
  double lo = 0, hi = 0;
  for (std::size_t k = 0; k < members.size(); ++k) {
    const double along = u.dot(x[k]), half = std::sqrt(u.dot(squared_axes(in, members[k]) * u));
    lo = k == 0 ? along - half : std::min(lo, along - half);
    hi = k == 0 ? along + half : std::max(hi, along + half);
  }
  out.length = hi - lo;
  for (std::size_t i : members)
    if (in.coordination[i] == 0 && in.cohesive_neighbours[i] > 0) ++out.cohesion_only_members;
  out.chain = out.members >= c.chain_min_members && out.elongation >= c.chain_elongation;
  return out;
}

}  // namespace

std::vector<ClusterShape> cluster_shapes(const ClusterShapeInput& in, const ChainCriterion& criterion) {
  std::vector<std::size_t> order(in.label.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return in.label[a] < in.label[b]; });
  std::vector<ClusterShape> out;
  for (std::size_t begin = 0; begin < order.size();) {
    std::size_t end = begin + 1;
    while (end < order.size() && in.label[order[end]] == in.label[order[begin]]) ++end;
    if (end - begin >= 2) {
      std::vector<std::size_t> members(order.begin() + begin, order.begin() + end);
      std::sort(members.begin(), members.end());
      out.push_back(shape_of(in, members, criterion));
    }
    begin = end;
  }
  return out;
}

}  // namespace fluidize
