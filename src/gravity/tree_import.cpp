#include "psph/gravity/tree_import.hpp"

#include <array>
#include <vector>

namespace psph::gravity {
namespace {

struct SentParticle {
  std::array<double, 3> pos;
  double mass, h;
};

// The parts for every other rank, grouped by destination.
struct Outgoing {
  std::vector<GravityNode> nodes;
  std::vector<SentParticle> particles;
  std::vector<int> node_counts, particle_counts;
};

Outgoing outgoing_parts(const Ranks& ranks, const GravityTree& tree,
                        std::span<const TargetBox> mine, const GravityOptions& options,
                        const WalkGeometry& geometry) {
  std::vector<int> box_counts;
  const std::vector<TargetBox> boxes = ranks.all_gather(mine, &box_counts);
  Outgoing out;
  out.node_counts.assign(ranks.size(), 0);
  out.particle_counts.assign(ranks.size(), 0);
  std::size_t first = 0;
  for (int r = 0; r < ranks.size(); first += box_counts[r], ++r) {
    if (r == ranks.rank()) continue;
    const TreePart part = essential_part(
        tree, std::span(boxes).subspan(first, box_counts[r]), options, geometry);
    out.nodes.insert(out.nodes.end(), part.nodes.begin(), part.nodes.end());
    for (std::size_t k = 0; k < part.mass.size(); ++k)
      out.particles.push_back(
          {{part.pos[0][k], part.pos[1][k], part.pos[2][k]}, part.mass[k], part.h[k]});
    out.node_counts[r] = static_cast<int>(part.nodes.size());
    out.particle_counts[r] = static_cast<int>(part.mass.size());
  }
  return out;
}

// The senders' parts one after the other: their node ranges and links shifted by what precedes.
GravityTree join(const std::vector<GravityNode>& nodes, std::span<const int> node_counts,
                 const std::vector<SentParticle>& particles,
                 std::span<const int> particle_counts) {
  std::vector<GravityNode> joined(nodes);
  std::size_t n = 0;
  std::uint32_t node_shift = 0, particle_shift = 0;
  for (std::size_t r = 0; r < node_counts.size(); ++r) {
    for (int k = 0; k < node_counts[r]; ++k, ++n) {
      joined[n].begin += particle_shift;
      joined[n].end += particle_shift;
      joined[n].next += node_shift;
    }
    node_shift += static_cast<std::uint32_t>(node_counts[r]);
    particle_shift += static_cast<std::uint32_t>(particle_counts[r]);
  }
  Vec3Field pos;
  std::vector<double> mass, h;
  for (const SentParticle& s : particles) {
    for (int a = 0; a < 3; ++a) pos[a].push_back(s.pos[a]);
    mass.push_back(s.mass);
    h.push_back(s.h);
  }
  return GravityTree(std::move(joined), std::move(pos), std::move(mass), std::move(h));
}

}  // namespace

TreeImport import_tree(const Ranks& ranks, const GravityTree& tree,
                       std::span<const TargetBox> mine, const GravityOptions& options,
                       const WalkGeometry& geometry) {
  const Outgoing out = outgoing_parts(ranks, tree, mine, options, geometry);
  const std::vector<int> node_counts = ranks.all_to_all_each(std::span<const int>(out.node_counts));
  const std::vector<int> particle_counts =
      ranks.all_to_all_each(std::span<const int>(out.particle_counts));
  const std::vector<GravityNode> nodes =
      ranks.all_to_all(std::span<const GravityNode>(out.nodes), out.node_counts, node_counts);
  const std::vector<SentParticle> particles = ranks.all_to_all(
      std::span<const SentParticle>(out.particles), out.particle_counts, particle_counts);
  TreeImport in{join(nodes, node_counts, particles, particle_counts)};
  in.nodes = nodes.size();
  for (const GravityNode& n : nodes) in.pruned += n.pruned ? 1 : 0;
  in.particles = particles.size();
  in.bytes = nodes.size() * sizeof(GravityNode) + particles.size() * sizeof(SentParticle);
  return in;
}

}  // namespace psph::gravity
