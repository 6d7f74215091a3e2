#include "dem/contact_batch.hpp"

#include <cmath>

#include "dem/linear_contact.hpp"

namespace triax::dem {

// Two builds of the loop, chosen when the program loads: AVX2 (four lanes
// per instruction) and the baseline. Neither may contract or reorder
// (-ffp-contract=off, no fast-math), and sqrt and division are correctly
// rounded in both, so they give the same bits. This file is built without
// errno and FP traps (lib/dem/CMakeLists.txt), which is what lets the loop
// vectorise; the values are the same.
[[gnu::target_clones("avx2", "default")]] void evaluate_contact_batch(ContactBatch& b, double friction, double dt) {
  const int n = b.count;
#pragma omp simd
  for (int l = 0; l < n; ++l) {
    const ContactOutput o = linear_contact_law(
        {b.bx[l], b.by[l], b.bz[l], std::sqrt(b.distance2[l]), b.ri[l], b.rj[l], b.kn[l], tangential_stiffness(b.kn[l]),
         friction, dt, b.vix[l], b.viy[l], b.viz[l], b.vjx[l], b.vjy[l], b.vjz[l], b.wix[l], b.wiy[l], b.wiz[l],
         b.wjx[l], b.wjy[l], b.wjz[l], b.fsx[l], b.fsy[l], b.fsz[l]});
    b.fsx[l] = o.fsx, b.fsy[l] = o.fsy, b.fsz[l] = o.fsz;
    b.fx[l] = o.fx, b.fy[l] = o.fy, b.fz[l] = o.fz;
    b.tix[l] = o.lever_i * o.cx, b.tiy[l] = o.lever_i * o.cy, b.tiz[l] = o.lever_i * o.cz;
    b.tjx[l] = o.lever_j * o.cx, b.tjy[l] = o.lever_j * o.cy, b.tjz[l] = o.lever_j * o.cz;
  }
}

}  // namespace triax::dem
