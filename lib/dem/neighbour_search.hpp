#pragma once
// Candidate pairs for the contact list: every pair whose surface gap is
// below a skin. At a size ratio of 4 with fines dominating the count, one
// grid sized for the coarse particles puts ~60 fines in every cell, and one
// sized for the fines makes each coarse particle walk ~700 cells. So the
// particles are split into two size classes with a grid each, cells sized
// for the largest member of the class: fine-fine pairs come from the fine
// grid (27 cells), coarse-coarse from the coarse grid (27 cells), and each
// coarse particle finds its fine partners in the fine grid within
// r_coarse + r_fine,max + skin only (~200 cells for a handful of coarse
// particles). Equal or close sizes (r_max < 1.5 r_min) use one grid.
#include <cstdint>
#include <memory>
#include <vector>

#include "dem/types.hpp"

namespace triax::dem {

struct Pair {
  std::int32_t i;  // i < j
  std::int32_t j;
  friend bool operator==(const Pair&, const Pair&) = default;
};

struct NeighbourSearchStats {
  std::int64_t cells = 0;           // in all grids
  std::int64_t cells_visited = 0;
  std::int64_t distance_tests = 0;
  double cell_size = 0.0;           // of the (small-particle) grid
  bool two_grids = false;
};

// All pairs with |x_i - x_j| < r_i + r_j + skin, sorted by (i, j). The box
// [lo, hi] sets the grid extent; particles outside it are clamped into the
// boundary cells, so none is missed. cell_size <= 0 picks the size
// classes above; cell_size > 0 forces ONE grid of that cell size (the
// reference the benchmark compares against).
std::vector<Pair> find_pairs(const std::vector<Vec3>& position, const std::vector<double>& radius,
                             const Vec3& lo, const Vec3& hi, double skin, double cell_size = 0.0,
                             NeighbourSearchStats* stats = nullptr);

// find_pairs with its working memory kept from one search to the next, and
// the pairs written into the storage of `out`. A System searches again at
// every rebuild; fresh buffers each time meant fresh pages, and faulting
// them in took about a third of a search on the 2-core VM here. A copy
// starts with empty buffers: they are scratch, not state.
class NeighbourSearch {
 public:
  NeighbourSearch();
  ~NeighbourSearch();
  NeighbourSearch(const NeighbourSearch&);
  NeighbourSearch& operator=(const NeighbourSearch&);
  NeighbourSearch(NeighbourSearch&&) noexcept;
  NeighbourSearch& operator=(NeighbourSearch&&) noexcept;

  void find(const std::vector<Vec3>& position, const std::vector<double>& radius, const Vec3& lo, const Vec3& hi,
            double skin, std::vector<Pair>& out, double cell_size = 0.0, NeighbourSearchStats* stats = nullptr);

 private:
  struct Buffers;
  std::unique_ptr<Buffers> buffers_;
};

// The same by testing every pair: the reference for tests.
std::vector<Pair> find_pairs_brute_force(const std::vector<Vec3>& position,
                                         const std::vector<double>& radius, double skin);

}  // namespace triax::dem
