#pragma once
// Particle order along a space-filling curve. Neighbours in space get
// nearby indices, so the step loop finds their data in cache and few pairs
// cross a thread's share (share_plan.hpp). Specimens are numbered this way
// when made or imported, and System renumbers them again when the order
// has decayed (system.hpp, "Renumbering"). Every particle keeps its id
// (ParticleSet::id) through any renumbering.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "dem/material.hpp"
#include "dem/neighbour_search.hpp"
#include "dem/particles.hpp"

namespace triax::dem {

struct SystemState;

// The order along a Z-order (Morton) curve over cells of size `cell`, from
// the lowest corner of the particles' bounding box: entry k is the index in
// `particles` of the k-th particle along the curve. Particles in one cell
// keep their order, or with ties_by_position go by x, then y, then z, so
// that the order (and every bit after it) is a function of the positions
// alone. ParticleOrder::slabs takes slabs one cell thick across the box's
// longest axis in turn, each along a 2D Z-order curve (material.hpp).
std::vector<std::size_t> spatial_order(const ParticleSet& particles, double cell, bool ties_by_position = false,
                                       ParticleOrder curve = ParticleOrder::z_curve);

// `particles` taken in `order` (a permutation of its indices), ids included.
ParticleSet reordered(const ParticleSet& particles, const std::vector<std::size_t>& order);

// A whole state in `order`: the particles, and the contact history with
// each pair renamed, (i, j) sorted again and the stored force turned round
// where i and j swap (it is the force on j).
SystemState reordered(const SystemState& state, const std::vector<std::size_t>& order);

// The summed index distance |j - i| of the pairs of `particles` that
// overlap, among `candidates` (which must hold every overlapping pair),
// with the particles numbered as they are (order empty) or renumbered by
// `order`. Over a uniformly random cut of the numbering it is the expected
// number of overlapping pairs that cross it (times the particle count), so
// it measures how many pairs a thread's share boundary cuts.
double overlapping_pair_gap(const ParticleSet& particles, const std::vector<Pair>& candidates,
                            const std::vector<std::size_t>& order = {});

}  // namespace triax::dem
