// A batch of touching grain pairs in structure-of-arrays form. The force
// loop gathers up to kSize pairs (positions, velocities, springs copied in),
// evaluate() runs the contact law on all of them in one loop that the
// compiler vectorises across pairs, and the loop then adds the results to
// the grains in the order the pairs were gathered (so the sums keep a fixed
// order).
//
// Per pair: d = x_i - x_j (|d| < r_i + r_j), the levers from the centres to
// the contact point l_i = r_i - d_n/2, l_j = r_j - d_n/2 (the middle of the
// overlap: l_i + l_j = |d|, so the pair's torques balance the moment of its
// forces and a rigid rotation has no slip at the contact), the relative
// velocity of the contact points v_i - v_j - (l_i w_i + l_j w_j) x n.
#pragma once

#include "contact.h"

namespace drumseg::sim {

struct alignas(64) ContactBatch {
  static constexpr int kSize = 128;  // a batch fits in the L1 cache
  int count = 0;
  // In: grains, list entry and species pair of each contact, and their state.
  int i[kSize], j[kSize], entry[kSize], pair[kSize];
  alignas(64) double dx[kSize], dy[kSize], dz[kSize], ri[kSize], rj[kSize], mi[kSize], mj[kSize];
  alignas(64) double dvx[kSize], dvy[kSize], dvz[kSize];
  alignas(64) double wix[kSize], wiy[kSize], wiz[kSize], wjx[kSize], wjy[kSize], wjz[kSize];
  // In and out: the tangential spring.
  alignas(64) double sx[kSize], sy[kSize], sz[kSize];
  // Out: force on i, n x F_t and the levers (torque on i is -l_i n x F_t, on
  // j -l_j n x F_t), and F_n.
  alignas(64) double fx[kSize], fy[kSize], fz[kSize], tx[kSize], ty[kSize], tz[kSize], li[kSize], lj[kSize];
  alignas(64) double fn[kSize];
  // With rolling friction only: in, the grains' 1/I; out, the rolling torque
  // on i (on j its negative; contact.h's rolling_torque).
  alignas(64) double inv_ii[kSize], inv_ij[kSize], rx[kSize], ry[kSize], rz[kSize];

  // The contact law on pairs [0, count); `materials` indexed by pair[], each
  // contact's constants from its grains' radii and masses (R*, m*). With
  // mu_r > 0 also the rolling torques, capped for a step of rolling_dt.
  void evaluate(const ContactMaterial* materials, double dt, double mu_r = 0.0, double rolling_dt = 0.0);
};

// Grain-wall contacts in the same form: the caller fills the normal n (into
// the grain), the overlap, the contact point's velocity v - r w x n and the
// grain's radius and mass (a wall's R* and m*).
struct alignas(64) WallContactBatch {
  static constexpr int kSize = 64;
  int count = 0;
  int grain[kSize], wall[kSize], pair[kSize];
  alignas(64) double nx[kSize], ny[kSize], nz[kSize], overlap[kSize], vx[kSize], vy[kSize], vz[kSize];
  alignas(64) double radius[kSize], mass[kSize];
  alignas(64) double sx[kSize], sy[kSize], sz[kSize];  // in and out
  // Out: force on the grain, its tangential part and F_n.
  alignas(64) double fx[kSize], fy[kSize], fz[kSize], tx[kSize], ty[kSize], tz[kSize], fn[kSize];
  // With rolling friction only: in, the grain's spin and 1/I; out, its rolling torque.
  alignas(64) double wx[kSize], wy[kSize], wz[kSize], inv_i[kSize], rx[kSize], ry[kSize], rz[kSize];

  // Room for the three walls of one more grain.
  bool full() const { return count > kSize - 3; }

  // The contact law on contacts [0, count); `walls` indexed by pair[]. With
  // mu_r > 0 also the rolling torques, capped for a step of rolling_dt.
  void evaluate(const ContactMaterial* walls, double dt, double mu_r = 0.0, double rolling_dt = 0.0);
};

}  // namespace drumseg::sim
