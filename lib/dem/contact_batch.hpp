#pragma once
// Touching contacts side by side, so that the contact law runs on a vector
// of them at once (AVX-512 or AVX2 where the processor has it, plain SSE2 where not):
// the step's frictional pair loop gathers its touching pairs into a batch
// and evaluates the batch when it is full. Every lane computes the scalar
// law's arithmetic (linear_contact_law), so a batched step gives the same
// bits as one contact at a time, on any processor.
#include <cstdint>

#include "dem/types.hpp"

namespace triax::dem {

struct ContactBatch {
  static constexpr int kCapacity = 32;
  int count = 0;
  std::int64_t pair[kCapacity];  // the contact list's index of each lane
  // What the law reads (linear_contact_law's ContactInput, one array per
  // field); fs holds the history in and the new history out.
  double bx[kCapacity], by[kCapacity], bz[kCapacity];
  double distance2[kCapacity];  // |branch|^2: the lanes take the root together
  double ri[kCapacity], rj[kCapacity], kn[kCapacity];
  double vix[kCapacity], viy[kCapacity], viz[kCapacity], vjx[kCapacity], vjy[kCapacity], vjz[kCapacity];
  double wix[kCapacity], wiy[kCapacity], wiz[kCapacity], wjx[kCapacity], wjy[kCapacity], wjz[kCapacity];
  double fsx[kCapacity], fsy[kCapacity], fsz[kCapacity];
  // The law's trial (linear_contact_trial) between its two halves: the
  // trial tangential force is kept in fs.
  double nx[kCapacity], ny[kCapacity], nz[kCapacity], fn[kCapacity], limit[kCapacity], fs_norm2[kCapacity];
  double lever_i[kCapacity], lever_j[kCapacity];
  // What it writes besides the history.
  double fx[kCapacity], fy[kCapacity], fz[kCapacity];
  double tix[kCapacity], tiy[kCapacity], tiz[kCapacity];  // lever_i (n x f_s)
  double tjx[kCapacity], tjy[kCapacity], tjz[kCapacity];  // lever_j (n x f_s)

  bool full() const { return count == kCapacity; }

  // Take a touching pair into the next lane (the batch must not be full).
  void add(std::int64_t k, const Vec3& branch, double dist2, double r_i, double r_j, double k_n, const Vec3& v_i,
           const Vec3& v_j, const Vec3& w_i, const Vec3& w_j, const Vec3& shear_force) {
    const int l = count++;
    pair[l] = k;
    bx[l] = branch.x(), by[l] = branch.y(), bz[l] = branch.z(), distance2[l] = dist2;
    ri[l] = r_i, rj[l] = r_j, kn[l] = k_n;
    vix[l] = v_i.x(), viy[l] = v_i.y(), viz[l] = v_i.z(), vjx[l] = v_j.x(), vjy[l] = v_j.y(), vjz[l] = v_j.z();
    wix[l] = w_i.x(), wiy[l] = w_i.y(), wiz[l] = w_i.z(), wjx[l] = w_j.x(), wjy[l] = w_j.y(), wjz[l] = w_j.z();
    fsx[l] = shear_force.x(), fsy[l] = shear_force.y(), fsz[l] = shear_force.z();
  }
};

// The linear law (linear_contact.hpp) on every lane of the batch, with the
// tangential stiffness the law gives for each kn.
void evaluate_contact_batch(ContactBatch& batch, double friction, double dt);

}  // namespace triax::dem
