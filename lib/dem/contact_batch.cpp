#include "dem/contact_batch.hpp"

#include <cmath>

#include "dem/linear_contact.hpp"

namespace triax::dem {
namespace {

// The law's second half on every lane (coulomb_limited); without MaySlide
// no lane may slide.
template <bool MaySlide>
[[gnu::always_inline]] inline void limit_and_write(ContactBatch& b) {
  const int n = b.count;
#pragma omp simd
  for (int l = 0; l < n; ++l) {
    const ContactOutput o = coulomb_limited<MaySlide>({b.fsx[l], b.fsy[l], b.fsz[l], b.nx[l], b.ny[l], b.nz[l],
                                                       b.fn[l], b.limit[l], b.fs_norm2[l], b.lever_i[l],
                                                       b.lever_j[l]});
    b.fsx[l] = o.fsx, b.fsy[l] = o.fsy, b.fsz[l] = o.fsz;
    b.fx[l] = o.fx, b.fy[l] = o.fy, b.fz[l] = o.fz;
    b.tix[l] = o.lever_i * o.cx, b.tiy[l] = o.lever_i * o.cy, b.tiz[l] = o.lever_i * o.cz;
    b.tjx[l] = o.lever_j * o.cx, b.tjy[l] = o.lever_j * o.cy, b.tjz[l] = o.lever_j * o.cz;
  }
}

}  // namespace

// Three builds of the loops, chosen when the program loads: AVX-512 (eight
// lanes per instruction; +4-6 % a step on this project's Zen 5 VM), AVX2
// (four) and the baseline. None may contract or reorder
// (-ffp-contract=off, no fast-math), and sqrt and division are correctly
// rounded in all, so they give the same bits. This file is built without
// errno and FP traps (lib/dem/CMakeLists.txt), which is what lets the loops
// vectorise; the values are the same. A batch in which no contact slides
// (most of them in a packing at rest) skips the Coulomb cap's root and
// division.
[[gnu::target_clones("avx512f", "avx2", "default")]] void evaluate_contact_batch(ContactBatch& b, double friction, double dt) {
  const int n = b.count;
  int sliding = 0;
#pragma omp simd reduction(| : sliding)
  for (int l = 0; l < n; ++l) {
    const ContactTrial t = linear_contact_trial(
        {b.bx[l], b.by[l], b.bz[l], std::sqrt(b.distance2[l]), b.ri[l], b.rj[l], b.kn[l], tangential_stiffness(b.kn[l]),
         friction, dt, b.vix[l], b.viy[l], b.viz[l], b.vjx[l], b.vjy[l], b.vjz[l], b.wix[l], b.wiy[l], b.wiz[l],
         b.wjx[l], b.wjy[l], b.wjz[l], b.fsx[l], b.fsy[l], b.fsz[l]});
    b.fsx[l] = t.fx, b.fsy[l] = t.fy, b.fsz[l] = t.fz;
    b.nx[l] = t.nx, b.ny[l] = t.ny, b.nz[l] = t.nz;
    b.fn[l] = t.fn, b.limit[l] = t.limit, b.fs_norm2[l] = t.fs_norm2;
    b.lever_i[l] = t.lever_i, b.lever_j[l] = t.lever_j;
    sliding |= slides(t);
  }
  if (sliding)
    limit_and_write<true>(b);
  else
    limit_and_write<false>(b);
}

}  // namespace triax::dem
