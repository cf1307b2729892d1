#pragma once
// The separation x_i - x_j of one pair, as the tree queries report it and the pair functions take
// it. A plain aggregate passed by value: inlined, the compiler keeps its three doubles in
// registers, and the vectorised neighbour loops, which build it per lane from the structure-of-
// arrays NeighbourList, vectorise as with three scalars (docs/architecture.md, "Pair geometry").
namespace psph {

struct Vec3 {
  double x, y, z;
};

inline double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

}  // namespace psph
