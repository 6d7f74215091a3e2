// The batched contact law against one contact at a time, bit for bit: the
// vector lanes (AVX2 where the processor has it) and the scalar law, and
// the law's component form against the Eigen expressions it replaced.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "dem/contact_batch.hpp"
#include "dem/linear_contact.hpp"

namespace triax::dem {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(const Vec3& a, const Vec3& b) {
  return same_bits(a.x(), b.x()) && same_bits(a.y(), b.y()) && same_bits(a.z(), b.z());
}

// The law as the engine wrote it in Eigen expressions before the component
// form (kept here as the reference the rewrite must match bit for bit).
ContactResult eigen_form_law(const Vec3& branch, double distance, double ri, double rj, double kn, double ks,
                             double friction, double dt, const Vec3& vi, const Vec3& vj, const Vec3& wi,
                             const Vec3& wj, Vec3& shear_force) {
  const Vec3 n = branch * (1.0 / distance);
  const double overlap = ri + rj - distance;
  ContactResult out;
  out.lever_i = ri - 0.5 * overlap;
  out.lever_j = rj - 0.5 * overlap;
  Vec3 fs = shear_force;
  const double old_norm2 = fs.squaredNorm();
  if (old_norm2 > 0.0) {
    fs -= fs.dot(n) * n;
    const double twist = 0.5 * dt * (wi + wj).dot(n);
    fs += twist * n.cross(fs);
    const double new_norm2 = fs.squaredNorm();
    if (new_norm2 > 0.0) fs *= std::sqrt(old_norm2 / new_norm2);
  }
  const Vec3 vrel = (vj - vi) - (out.lever_j * wj + out.lever_i * wi).cross(n);
  const Vec3 vt = vrel - vrel.dot(n) * n;
  fs -= (ks * dt) * vt;
  const double fn = kn * overlap;
  const double limit = friction * fn;
  const double fs_norm2 = fs.squaredNorm();
  if (fs_norm2 > limit * limit) fs *= limit / std::sqrt(fs_norm2);
  shear_force = fs;
  out.force_on_j = fn * n + fs;
  out.n_cross_fs = n.cross(fs);
  return out;
}

// A touching contact with random geometry and motion, its history one of:
// none, a sticking one, one beyond the Coulomb limit, one along the normal
// (projected to zero) or one too small to square (underflow).
struct RandomContact {
  Vec3 branch, vi, vj, wi, wj, shear;
  double ri, rj, kn;
};

RandomContact random_contact(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto vec = [&](double scale) -> Vec3 { return Vec3(u(rng), u(rng), u(rng)) * scale; };
  RandomContact c;
  c.ri = 1e-4 * (1.5 + u(rng));
  c.rj = 1e-4 * (1.5 + u(rng));
  c.branch = vec(1.0).normalized() * (c.ri + c.rj) * (1.0 - 0.01 * (1.0 + u(rng)));
  c.kn = 2e4 * (1.5 + u(rng));
  c.vi = vec(0.1), c.vj = vec(0.1), c.wi = vec(1e3), c.wj = vec(1e3);
  const double fn = c.kn * (c.ri + c.rj - c.branch.norm());
  switch (rng() % 5) {
    case 0: c.shear = Vec3::Zero(); break;
    case 1: c.shear = vec(0.1 * fn); break;
    case 2: c.shear = vec(10.0 * fn); break;
    case 3: c.shear = c.branch * (fn / c.branch.norm()); break;
    default: c.shear = vec(1e-170); break;
  }
  return c;
}

constexpr double kFriction = 0.5, kDt = 2e-8;

TEST(ContactBatch, EveryLaneGivesTheScalarLawsBits) {
  std::mt19937_64 rng(7);
  int compared = 0;
  for (int round = 0; round < 2000; ++round) {
    ContactBatch batch;
    std::vector<RandomContact> in;
    const int count = 1 + static_cast<int>(rng() % ContactBatch::kCapacity);  // full and partial batches
    for (int l = 0; l < count; ++l) {
      in.push_back(random_contact(rng));
      const RandomContact& c = in.back();
      batch.add(l, c.branch, c.branch.squaredNorm(), c.ri, c.rj, c.kn, c.vi, c.vj, c.wi, c.wj, c.shear);
    }
    evaluate_contact_batch(batch, kFriction, kDt);
    for (int l = 0; l < count; ++l) {
      RandomContact c = in[static_cast<std::size_t>(l)];
      const ContactResult r = linear_contact(c.branch, c.branch.norm(), c.ri, c.rj, c.kn, tangential_stiffness(c.kn),
                                             kFriction, kDt, c.vi, c.vj, c.wi, c.wj, c.shear);
      ASSERT_TRUE(same_bits(Vec3(batch.fsx[l], batch.fsy[l], batch.fsz[l]), c.shear))
          << "round " << round << " lane " << l;
      ASSERT_TRUE(same_bits(Vec3(batch.fx[l], batch.fy[l], batch.fz[l]), r.force_on_j)) << "round " << round;
      ASSERT_TRUE(same_bits(Vec3(batch.tix[l], batch.tiy[l], batch.tiz[l]), r.lever_i * r.n_cross_fs));
      ASSERT_TRUE(same_bits(Vec3(batch.tjx[l], batch.tjy[l], batch.tjz[l]), r.lever_j * r.n_cross_fs));
      ++compared;
    }
  }
  EXPECT_GT(compared, 10000);
}

TEST(ContactBatch, TheComponentFormIsTheEigenFormBitForBit) {
  std::mt19937_64 rng(11);
  for (int k = 0; k < 200000; ++k) {
    const RandomContact c = random_contact(rng);
    Vec3 s1 = c.shear, s2 = c.shear;
    const double d = c.branch.norm();
    const ContactResult a =
        linear_contact(c.branch, d, c.ri, c.rj, c.kn, c.kn, kFriction, kDt, c.vi, c.vj, c.wi, c.wj, s1);
    const ContactResult b =
        eigen_form_law(c.branch, d, c.ri, c.rj, c.kn, c.kn, kFriction, kDt, c.vi, c.vj, c.wi, c.wj, s2);
    ASSERT_TRUE(same_bits(s1, s2)) << "contact " << k;
    ASSERT_TRUE(same_bits(a.force_on_j, b.force_on_j)) << "contact " << k;
    ASSERT_TRUE(same_bits(a.n_cross_fs, b.n_cross_fs)) << "contact " << k;
    ASSERT_TRUE(same_bits(a.lever_i, b.lever_i) && same_bits(a.lever_j, b.lever_j)) << "contact " << k;
  }
}

}  // namespace
}  // namespace triax::dem
