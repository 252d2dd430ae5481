#pragma once
// The shape of each cluster (host code, on labels from kernels/analysis/particle_clusters.hpp):
// the gyration tensor of the solid, its elongation, its length along the long axis, and whether
// it is a chain. Clusters are taken in label order and members in index order, so the results do
// not depend on threads.
//
// Gyration tensor: G = sum_i V_i [(x_i - x_c)(x_i - x_c)^T + R_i diag(a^2, b^2, c^2) R_i^T / 5] / sum V_i,
// the second moment of the clustered solid itself (each ellipsoid's own term is its exact one),
// so two touching spheres are not a line but have sqrt(l1/l2) = sqrt(6) = 2.45; a straight row of
// N equal touching spheres has l1/l2 = (5 N^2 - 2)/3 (3 spheres: sqrt = 3.79), a tetrahedron 1.
// Elongation = sqrt(l1/l2) with l1 >= l2 >= l3 its eigenvalues. A chain: at least
// `chain_min_members` members and an elongation of at least `chain_elongation`.
// Positions are unwrapped across a periodic y by the minimum image from the cluster's first
// member, exact for clusters shorter than half the period.
#include <vector>

#include "core/domain.hpp"

namespace fluidize {

struct ClusterShapeInput {
  Box box;
  std::vector<long long> label;     // per particle
  std::vector<double> position;     // 3 per particle
  std::vector<double> quaternion;   // 4 per particle (w, x, y, z), body -> space
  std::vector<double> semi_axes;    // 3 per particle
  std::vector<int> coordination;    // contacts per particle
  std::vector<int> cohesive_neighbours;  // neighbours held by cohesion alone
};

struct ChainCriterion {
  int chain_min_members = 3;
  double chain_elongation = 3.0;
};

struct ClusterShape {
  long long label = 0;
  int members = 0;
  double elongation = 1;        // sqrt(l1 / l2)
  double length = 0;            // extent of the members' surfaces along the long axis [m]
  Vec3 axis{0, 0, 1};           // the long axis (unit)
  int cohesion_only_members = 0;  // members touching nobody, held by van der Waals alone
  bool chain = false;
};

// Every cluster of two or more members, in ascending label order.
std::vector<ClusterShape> cluster_shapes(const ClusterShapeInput& in, const ChainCriterion& criterion = {});

}  // namespace fluidize
