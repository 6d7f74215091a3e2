#include "dem/neighbour_search.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "dem/team_counting_sort.hpp"

namespace triax::dem {
namespace {

// A uniform grid over a subset of the particles (members in ascending
// particle order within each cell).
struct Grid {
  Vec3 lo = Vec3::Zero();
  double h = 1.0;
  std::array<int, 3> n{1, 1, 1};
  std::vector<std::int32_t> cell_start{0, 0};  // CSR: members of cell c are
  std::vector<std::int32_t> members;           // members[cell_start[c] .. cell_start[c+1])

  int clamp_cell(double x, int axis) const {
    const double s = std::floor((x - lo[axis]) / h);
    if (!(s > 0)) return 0;  // also catches NaN
    return s >= n[axis] - 1 ? n[axis] - 1 : static_cast<int>(s);
  }
  int cell_of(const Vec3& x) const {
    return (clamp_cell(x[2], 2) * n[1] + clamp_cell(x[1], 1)) * n[0] + clamp_cell(x[0], 0);
  }
  // Distance along one axis from x to cell c's slab; boundary cells reach to
  // infinity because clamped particles may lie beyond the box.
  double gap(double x, int c, int axis) const {
    const double cell_lo = c == 0 ? -std::numeric_limits<double>::infinity() : lo[axis] + c * h;
    const double cell_hi =
        c == n[axis] - 1 ? std::numeric_limits<double>::infinity() : lo[axis] + (c + 1) * h;
    return std::max({0.0, cell_lo - x, x - cell_hi});
  }
  std::int64_t cells() const { return static_cast<std::int64_t>(cell_start.size()) - 1; }
};

// The cells of a grid over [lo, hi] for `members` members, of size h or
// larger (cheap: the team fills it, fill_grid).
void shape_grid(Grid& g, std::size_t members, const Vec3& lo, const Vec3& hi, double h) {
  g.lo = lo;
  // Keep the cell count near the member count even for a dilute box.
  const double max_cells = std::max<double>(64.0, 8.0 * static_cast<double>(members));
  for (;;) {
    double cells = 1.0;
    for (int a = 0; a < 3; ++a) cells *= std::max(1.0, std::floor((hi[a] - lo[a]) / h));
    if (cells <= max_cells) break;
    h *= 1.25;
  }
  g.h = h;
  for (int a = 0; a < 3; ++a) g.n[a] = std::max(1, static_cast<int>(std::floor((hi[a] - lo[a]) / h)));
  g.cell_start.resize(static_cast<std::size_t>(g.n[0]) * g.n[1] * g.n[2] + 1);
  g.members.resize(members);
}

// Called by every thread of the team: the members of `subset` into g's
// cells, ascending within each (cell_of_member and fill are scratch, sized
// for the subset and the cells; every vector keeps its storage from the
// last search).
void fill_grid(Grid& g, const std::vector<Vec3>& position, const std::vector<std::int32_t>& subset,
               std::vector<std::int32_t>& cell_of_member, std::vector<std::int32_t>& fill) {
  const auto members = static_cast<std::int64_t>(subset.size());
#pragma omp for schedule(static)
  for (std::int64_t k = 0; k < members; ++k) cell_of_member[k] = g.cell_of(position[subset[k]]);
  team_counting_sort(
      g.cells(),
      [&](auto visit) {
        for (std::int64_t k = 0; k < members; ++k) visit(k);
      },
      [&](std::int64_t k) { return cell_of_member[k]; },
      [&](std::int64_t k, std::int32_t place) { g.members[place] = subset[k]; }, g.cell_start, fill);
}

// A thread's counters and found pairs each on a line of their own: with
// the two threads' side by side, every count and every push_back moved a
// line between the cores (binary 20k on 2 threads, 2-core VM: the search
// took 0.27 us per particle, 0.20 now; one thread 0.37).
struct alignas(64) Counters {
  std::int64_t cells_visited = 0, tests = 0;
};

struct alignas(64) FoundPairs {
  std::vector<Pair> pairs;  // storage kept from one search to the next
};

// Every member j of the cells that meet the ball of radius `reach` around
// xi for which accept(j) holds and the gap is below the skin.
template <class Accept>
void scan(const Grid& g, std::int32_t i, double reach, const std::vector<Vec3>& position,
          const std::vector<double>& radius, double skin, Accept accept, std::vector<Pair>& out, Counters& count) {
  const Vec3& xi = position[i];
  const double ri = radius[i];
  std::array<int, 3> first{}, last{};
  for (int a = 0; a < 3; ++a) {
    first[a] = g.clamp_cell(xi[a] - reach, a);
    last[a] = g.clamp_cell(xi[a] + reach, a);
  }
  // Squared distances from xi to each slab of the range, once per axis
  // (on the stack: this runs once per particle and rebuild).
  constexpr int kSpan = 64;
  std::array<std::array<double, kSpan>, 3> stack_g2;
  std::array<std::vector<double>, 3> heap_g2;  // only for absurdly small forced cells
  std::array<double*, 3> g2{};
  for (int a = 0; a < 3; ++a) {
    const int span = last[a] - first[a] + 1;
    if (span <= kSpan) {
      g2[a] = stack_g2[a].data();
    } else {
      heap_g2[a].resize(static_cast<std::size_t>(span));
      g2[a] = heap_g2[a].data();
    }
    for (int c = first[a]; c <= last[a]; ++c) {
      const double d = g.gap(xi[a], c, a);
      g2[a][c - first[a]] = d * d;
    }
  }
  const double reach2 = reach * reach;
  for (int cz = first[2]; cz <= last[2]; ++cz) {
    const double gz = g2[2][cz - first[2]];
    if (gz >= reach2) continue;
    for (int cy = first[1]; cy <= last[1]; ++cy) {
      const double gzy = gz + g2[1][cy - first[1]];
      if (gzy >= reach2) continue;
      const int row = (cz * g.n[1] + cy) * g.n[0];
      for (int cx = first[0]; cx <= last[0]; ++cx) {
        if (gzy + g2[0][cx - first[0]] >= reach2) continue;
        ++count.cells_visited;
        for (std::int32_t m = g.cell_start[row + cx]; m < g.cell_start[row + cx + 1]; ++m) {
          const std::int32_t j = g.members[m];
          if (!accept(j)) continue;
          ++count.tests;
          const double cutoff = ri + radius[j] + skin;
          if ((position[j] - xi).squaredNorm() < cutoff * cutoff) out.push_back(i < j ? Pair{i, j} : Pair{j, i});
        }
      }
    }
  }
}

// Called by every thread of the team: the found parts sorted by (i, j) into
// out (sized for all of them), a counting sort on i and then each row by j
// by the thread that placed it. Each row's order is unique, so the team
// changes nothing.
void sort_pairs(const std::vector<FoundPairs>& parts, std::int64_t particles, std::vector<std::int64_t>& start,
                std::vector<std::int64_t>& fill, std::vector<Pair>& out) {
  const KeyRange mine = team_counting_sort(
      particles,
      [&](auto visit) {
        for (const FoundPairs& part : parts)
          for (const Pair& p : part.pairs) visit(p);
      },
      [](const Pair& p) { return p.i; }, [&](const Pair& p, std::int64_t place) { out[place] = p; }, start, fill);
  // fill[k] is where row k ends (start[k + 1] may be another thread's).
  for (std::int64_t k = mine.first; k < mine.last; ++k)
    std::sort(out.begin() + start[k], out.begin() + fill[k], [](const Pair& a, const Pair& b) { return a.j < b.j; });
}

}  // namespace

struct NeighbourSearch::Buffers {
  std::vector<std::int32_t> small, large, cell_of_member, cell_fill;
  Grid small_grid, large_grid;
  std::vector<FoundPairs> found;  // by thread
  std::vector<Counters> counters;        // by thread
  std::vector<std::int64_t> row_start, row_fill;
};

NeighbourSearch::NeighbourSearch() : buffers_(std::make_unique<Buffers>()) {}
NeighbourSearch::~NeighbourSearch() = default;
NeighbourSearch::NeighbourSearch(const NeighbourSearch&) : NeighbourSearch() {}
NeighbourSearch& NeighbourSearch::operator=(const NeighbourSearch& other) {
  if (this != &other) buffers_ = std::make_unique<Buffers>();
  return *this;
}
NeighbourSearch::NeighbourSearch(NeighbourSearch&&) noexcept = default;
NeighbourSearch& NeighbourSearch::operator=(NeighbourSearch&&) noexcept = default;

std::vector<Pair> find_pairs(const std::vector<Vec3>& position, const std::vector<double>& radius,
                             const Vec3& lo, const Vec3& hi, double skin, double cell_size,
                             NeighbourSearchStats* stats) {
  std::vector<Pair> out;
  NeighbourSearch().find(position, radius, lo, hi, skin, out, cell_size, stats);
  return out;
}

void NeighbourSearch::find(const std::vector<Vec3>& position, const std::vector<double>& radius, const Vec3& lo,
                           const Vec3& hi, double skin, std::vector<Pair>& out, double cell_size,
                           NeighbourSearchStats* stats) {
  if (!buffers_) buffers_ = std::make_unique<Buffers>();  // moved from
  Buffers& b = *buffers_;
  const std::size_t count = position.size();
  out.clear();
  if (stats) *stats = NeighbourSearchStats{};
  if (count == 0) return;
  const auto [min_it, max_it] = std::minmax_element(radius.begin(), radius.end());
  const double r_min = *min_it, r_max = *max_it;
  // Two size classes split at the geometric mean when the sizes differ enough.
  const bool two = cell_size <= 0 && r_max > 1.5 * r_min;
  const double split = two ? std::sqrt(r_min * r_max) : std::numeric_limits<double>::infinity();
  std::vector<std::int32_t>& small = b.small;
  std::vector<std::int32_t>& large = b.large;
  small.clear();
  large.clear();
  double r_small_max = 0.0;
  for (std::size_t p = 0; p < count; ++p) {
    if (radius[p] <= split) {
      small.push_back(static_cast<std::int32_t>(p));
      r_small_max = std::max(r_small_max, radius[p]);
    } else {
      large.push_back(static_cast<std::int32_t>(p));
    }
  }
  Grid& small_grid = b.small_grid;
  Grid& large_grid = b.large_grid;
  shape_grid(small_grid, small.size(), lo, hi, cell_size > 0 ? cell_size : 2 * r_small_max + skin);
  if (two) shape_grid(large_grid, large.size(), lo, hi, 2 * r_max + skin);
  b.cell_of_member.resize(std::max(small.size(), large.size()));
  b.cell_fill.resize(static_cast<std::size_t>(std::max(small_grid.cells(), two ? large_grid.cells() : 0)));
  b.row_start.resize(count + 1);
  b.row_fill.resize(count);

  // One team for the grids, the scan and the sort. Each thread scans a
  // contiguous block of particles; the sort makes the result independent
  // of the team anyway.
  const int threads = count >= 1024 ? omp_get_max_threads() : 1;
  b.found.resize(static_cast<std::size_t>(threads));
  for (FoundPairs& part : b.found) part.pairs.clear();
  b.counters.assign(static_cast<std::size_t>(threads), Counters{});
  std::vector<FoundPairs>& found = b.found;
  std::vector<Counters>& counters = b.counters;
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    fill_grid(small_grid, position, small, b.cell_of_member, b.cell_fill);
#pragma omp barrier
    if (two) fill_grid(large_grid, position, large, b.cell_of_member, b.cell_fill);
#pragma omp barrier
#pragma omp for schedule(static)
    for (std::int64_t k = 0; k < static_cast<std::int64_t>(count); ++k) {
      const auto i = static_cast<std::int32_t>(k);
      const double ri = radius[i];
      // A pair within a class is found by its larger member (the higher
      // index on a tie); a pair across classes by the large one.
      const auto owns = [&](std::int32_t j) { return radius[j] < ri || (radius[j] == ri && j > i); };
      if (ri <= split) {
        scan(small_grid, i, 2 * ri + skin, position, radius, skin, owns, found[t].pairs, counters[t]);
      } else {
        scan(large_grid, i, 2 * ri + skin, position, radius, skin, owns, found[t].pairs, counters[t]);
        scan(small_grid, i, ri + r_small_max + skin, position, radius, skin, [](std::int32_t) { return true; },
             found[t].pairs, counters[t]);
      }
    }
    // On the master: memory another thread allocates stays in its own
    // malloc arena when freed, and the pairs' storage travels between the
    // search and the contact list, so a worker's resize left a second copy
    // behind (binary 160k on two threads: 141 -> 146-150 MiB peak).
#pragma omp master
    {
      std::size_t total = 0;
      for (const FoundPairs& part : found) total += part.pairs.size();
      out.resize(total);
    }
#pragma omp barrier
    sort_pairs(found, static_cast<std::int64_t>(count), b.row_start, b.row_fill, out);
  }
  if (stats) {
    stats->cells = small_grid.cells() + (two ? large_grid.cells() : 0);
    stats->cell_size = small_grid.h;
    stats->two_grids = two;
    for (const Counters& c : counters) {
      stats->distance_tests += c.tests;
      stats->cells_visited += c.cells_visited;
    }
  }
}

std::vector<Pair> find_pairs_brute_force(const std::vector<Vec3>& position,
                                         const std::vector<double>& radius, double skin) {
  std::vector<Pair> pairs;
  const auto count = static_cast<std::int32_t>(position.size());
  for (std::int32_t i = 0; i < count; ++i)
    for (std::int32_t j = i + 1; j < count; ++j) {
      const double cutoff = radius[i] + radius[j] + skin;
      if ((position[j] - position[i]).squaredNorm() < cutoff * cutoff) pairs.push_back({i, j});
    }
  return pairs;
}

}  // namespace triax::dem
