#pragma once
// First-guess smoothing lengths from the local particle spacing, for ICs without SmoothingLength.
#include <vector>

#include "psph/core/particles.hpp"
#include "psph/tree/octree.hpp"

namespace psph {

// For every particle i (indexed like pos, which must be the positions the tree was built on),
// the radius h_i that encloses round(num_ngb) particles (itself included; at most all of them):
// midway between the distances of the k-th and (k+1)-th nearest particles. Found from a
// local-density estimate of the particle's leaf and doubling neighbour queries; OpenMP-parallel.
std::vector<double> guess_smoothing_lengths(const Octree& tree, const Vec3Field& pos,
                                            double num_ngb);

}  // namespace psph
