/* -*- c++ -*- ----------------------------------------------------------
   DLSM package for LAMMPS: the distinct lattice spring model
   (Zhao et al. 2011).
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   The law of one bond, without LAMMPS: its spring deformations (paper
   Eqs. 1-3), the forces of an intact bond and of the contact a broken one
   keeps, the failure test and the energy a break releases. The force
   pass of pair_style dlsm and the unit tests call the same functions.
   Strains are in Voigt order (xx yy zz xy xz yz, tensor components);
   lengths in distance units, stiffnesses in force/distance.
------------------------------------------------------------------------- */

#ifndef LMP_DLSM_BOND_LAW_H
#define LMP_DLSM_BOND_LAW_H

#include "dlsm_options.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace DLSM {

// "never breaks": an ultimate deformation no spring reaches
static constexpr double UNBREAKABLE = std::numeric_limits<double>::infinity();

/* normal spring deformation (paper Eq. 1) from the current bond length r
   and the reference length l0: positive in tension (distance)            */

inline double normal_deformation(double r, double l0)
{
  return r - l0;
}

// squared length of a vector (the same operations wherever a bond length is needed)
inline double length2(const double *v)
{
  return v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
}

/* A bond's current vector dx = x_j - x_i with its length r, 1/r and 1/r^2, as the force pass
   uses them. 1/r is formed as r (1/r^2): the square root and the division both start from
   r^2 and run at the same time, where 1/sqrt(r^2) makes the division wait for the root (the
   force pass is bound by its chain of dependent operations: bench/README.md). The forces are
   formed on dx itself, without the unit vector n = dx / r in the chain.                     */

struct BondVector {
  double dx[3];
  double r, rinv, rinv2;    // |dx| (distance), 1/|dx|, 1/|dx|^2
};

inline BondVector bond_vector(double dx0, double dx1, double dx2)
{
  BondVector v = {{dx0, dx1, dx2}, 0.0, 0.0, 0.0};
  const double r2 = length2(v.dx);
  v.r = std::sqrt(r2);
  v.rinv2 = 1.0 / r2;
  v.rinv = v.r * v.rinv2;
  return v;
}

/* shear spring deformation vector us (distance) of a bond with unit vector
   n and reference length l0: the bond strain eps_b = (eps_i + eps_j) / 2
   applied to n, minus its normal part, times l0 (the paper's Eq. 3 is a
   strain; times l0 it is a length and the elastic constants are
   size-independent).
   In two parts, as the force pass uses them: bond_traction() gives T = (eps_i + eps_j) n (twice
   the bond strain applied to n) and Tn = n.T, so that us = (l0/2) (T - Tn n)
   (shear_from_traction()); leaving the 1/2 out of the sums is exact (a power of two).
   bond_traction() is linear in its vector: applied to the bond vector dx it gives r T and
   r^2 Tn (the force pass's Tu, Tnu; traction_of_unit() divides them). */

inline double bond_traction(const double *eps_i, const double *eps_j, const double *n, double *T)
{
  const double e0 = eps_i[0] + eps_j[0], e1 = eps_i[1] + eps_j[1], e2 = eps_i[2] + eps_j[2],
               e3 = eps_i[3] + eps_j[3], e4 = eps_i[4] + eps_j[4], e5 = eps_i[5] + eps_j[5];
  T[0] = e0 * n[0] + e3 * n[1] + e4 * n[2];
  T[1] = e3 * n[0] + e1 * n[1] + e5 * n[2];
  T[2] = e4 * n[0] + e5 * n[1] + e2 * n[2];
  return T[0] * n[0] + T[1] * n[1] + T[2] * n[2];
}

inline void shear_from_traction(const double *T, double Tn, const double *n, double l0, double *us)
{
  const double hl = 0.5 * l0;
  for (int k = 0; k < 3; k++) us[k] = hl * (T[k] - Tn * n[k]);
}

inline void shear_deformation(const double *eps_i, const double *eps_j, const double *n, double l0,
                              double *us)
{
  double T[3];
  const double Tn = bond_traction(eps_i, eps_j, n, T);
  shear_from_traction(T, Tn, n, l0, us);
}

// |us|^2 from the traction (shear_from_traction())
inline double shear2_from_traction(const double *T, double Tn, const double *n, double l0)
{
  double us[3];
  shear_from_traction(T, Tn, n, l0, us);
  return length2(us);
}

// the unit vector n, the traction T and Tn (returned) of a bond from those of its vector v,
// Tu = r T and Tnu = r^2 Tn (bond_traction() applied to v.dx)
inline double traction_of_unit(const BondVector &v, const double *Tu, double Tnu, double *n,
                               double *T)
{
  for (int k = 0; k < 3; k++) {
    n[k] = v.dx[k] * v.rinv;
    T[k] = Tu[k] * v.rinv;
  }
  return Tnu * v.rinv2;
}

/* failure law: a bond breaks when its normal deformation exceeds Un
   (the paper's default) or, with the shear criterion on, when the
   magnitude of its shear deformation exceeds Us                          */

// the normal criterion alone, from the bond's length r and reference length l0
inline bool normal_fails(double r, double l0, double Un)
{
  return normal_deformation(r, l0) > Un;
}

/* contact law of a broken pair: compression-only normal spring of the
   same stiffness, no strength; returns the (non-positive) normal deformation
   that carries force                                                     */

inline double contact_deformation(double un)
{
  return un < 0.0 ? un : 0.0;
}

// spring energy of a spring of stiffness k deformed by a length whose square is d2 (energy)
inline double spring_energy(double k, double d2)
{
  return 0.5 * k * d2;
}

/* force on atom i of an intact bond (vector v from i to j): the normal spring's fn n plus the
   shear spring's ks us, without forming us: ks us = ks (l0/2) (T - Tn n), so
   F = (fn - ks (l0/2) Tn) n + ks (l0/2) T (force units); on the bond vector, with
   n = dx / r, T = Tu / r, Tn = Tnu / r^2 (Tu, Tnu: bond_traction() applied to v.dx),
   F = ((fn - b Tnu / r^2) / r) dx + (b / r) Tu, b = ks l0 / 2                              */

inline void intact_bond_force(double fn, double ks, double l0, const BondVector &v,
                              const double *Tu, double Tnu, double *F)
{
  const double b = ks * (0.5 * l0);
  const double a = (fn - b * Tnu * v.rinv2) * v.rinv;
  const double c = b * v.rinv;
  for (int k = 0; k < 3; k++) F[k] = a * v.dx[k] + c * Tu[k];
}

/* The conservative shear spring (pair_style dlsm ... shear conservative): the force that is
   the exact gradient of the shear energy sum_b ks/2 |us_b|^2 that the paper's force also
   tallies. us depends on the positions through the bond direction n and through the strain
   fits of both ends, so the gradient has two parts:
   (a) at fixed strains, through n: with E = eps_i + eps_j, T = E n, Tn = n.T,
       |us|^2 = (l0^2/4) (T.T - Tn^2), d|us|^2/dn = (l0^2/2) (E T - 2 Tn T), and n = dx / r
       changes by (I - n n) d(dx) / r; shear_force_at_fixed_strain() gives the force on i.
   (b) through each particle's strain: dU/d(eps_i) = G_i = sum over i's bonds of
       ks (l0/2) sym(us (x) n) (bond_strain_work() adds one bond); the fit's part of the
       gradient is DLSM::fit_gradient_matrix() (dlsm_physics.h).                          */

// T and Tn: bond_traction(eps_i, eps_j, n, T)
inline void shear_force_at_fixed_strain(const double *eps_i, const double *eps_j, const double *n,
                                        const double *T, double Tn, double r, double l0, double ks,
                                        double *F)
{
  const double e0 = eps_i[0] + eps_j[0], e1 = eps_i[1] + eps_j[1], e2 = eps_i[2] + eps_j[2],
               e3 = eps_i[3] + eps_j[3], e4 = eps_i[4] + eps_j[4], e5 = eps_i[5] + eps_j[5];
  // g = E T - 2 Tn T, then its part normal to n
  double g[3] = {e0 * T[0] + e3 * T[1] + e4 * T[2] - 2.0 * Tn * T[0],
                 e3 * T[0] + e1 * T[1] + e5 * T[2] - 2.0 * Tn * T[1],
                 e4 * T[0] + e5 * T[1] + e2 * T[2] - 2.0 * Tn * T[2]};
  const double gn = g[0] * n[0] + g[1] * n[1] + g[2] * n[2];
  // F_i = +dU/d(dx) (dx = x_j - x_i): (ks/2) (l0^2/2) (I - n n) g / r
  const double c = 0.25 * ks * l0 * l0 / r;
  for (int k = 0; k < 3; k++) F[k] = c * (g[k] - gn * n[k]);
}

// G += ks (l0/2) sym(us (x) n), the work conjugate of a particle's strain, for one bond
inline void bond_strain_work(const double *us, const double *n, double l0, double ks, double *G)
{
  const double c = 0.5 * ks * l0;
  G[0] += c * us[0] * n[0];
  G[1] += c * us[1] * n[1];
  G[2] += c * us[2] * n[2];
  G[3] += 0.5 * c * (us[0] * n[1] + us[1] * n[0]);
  G[4] += 0.5 * c * (us[0] * n[2] + us[2] * n[0]);
  G[5] += 0.5 * c * (us[1] * n[2] + us[2] * n[1]);
}

/* One bond's springs and strength. Un, Us: the ultimate deformations of its type pair
   (distance; UNBREAKABLE: never), which a heterogeneous model scales per bond by the bond's
   strength factor (DLSM::weibull_from_uniform). us2 is |us|^2 (distance^2), 0 without
   shear springs.                                                                        */

struct BondLaw {
  double kn, ks;    // normal and shear spring stiffnesses (force/distance)
  double Un, Us;    // ultimate normal and shear deformations (distance)
  Failure failure;

  // does the bond of strength factor lambda break at the deformations (un, us2)?
  bool fails(double un, double us2, double lambda) const
  {
    if (un > lambda * Un) return true;
    return failure == FAIL_NORMAL_SHEAR && std::sqrt(us2) > lambda * Us;
  }
  // how near the bond of strength factor lambda is to breaking at (un, us2): the largest of
  // its criteria's deformations over their ultimate values (1 at failure; 0 if unbreakable,
  // negative for a compressed bond under the normal criterion alone)
  double load_ratio(double un, double us2, double lambda) const
  {
    const double rn = un / (lambda * Un);
    if (failure != FAIL_NORMAL_SHEAR) return rn;
    return std::max(rn, std::sqrt(us2) / (lambda * Us));
  }
  // the energy of the intact springs
  double intact_energy(double un, double us2) const
  {
    return spring_energy(kn, un * un) + spring_energy(ks, us2);
  }
  // the normal force (along n, positive in tension) and the energy of a broken pair's contact
  double contact_force(double un) const { return kn * contact_deformation(un); }
  double contact_energy(double un) const
  {
    const double c = contact_deformation(un);
    return spring_energy(kn, c * c);
  }
  // the energy a break at (un, us2) releases: the springs' energy beyond what the contact keeps
  double released_energy(double un, double us2) const
  {
    const double c = contact_deformation(un);
    return spring_energy(kn, un * un - c * c) + spring_energy(ks, us2);
  }

  // the force on atom i (v: the bond vector from i to j, un the normal deformation): of an
  // intact bond its springs, the shear spring in the form SHEAR gives (Tu, Tnu: bond_traction()
  // of the strains eps_i, eps_j applied to v.dx; unused with SHEAR_OFF), for
  // SHEAR_CONSERVATIVE at fixed strains (the fit term is the caller's: add_fit_force());
  // of a broken one its contact
  template <Shear SHEAR>
  void force(bool intact, double un, const BondVector &v, double l0, const double *eps_i,
             const double *eps_j, const double *Tu, double Tnu, double *F) const
  {
    if (!intact) {
      const double c = contact_force(un) * v.rinv;
      for (int k = 0; k < 3; k++) F[k] = c * v.dx[k];
      return;
    }
    const double fn = kn * un;
    if (SHEAR == SHEAR_CONSERVATIVE) {
      double n[3], T[3];
      const double Tn = traction_of_unit(v, Tu, Tnu, n, T);
      shear_force_at_fixed_strain(eps_i, eps_j, n, T, Tn, v.r, l0, ks, F);
      for (int k = 0; k < 3; k++) F[k] += fn * n[k];
    } else if (SHEAR == SHEAR_PAPER)
      intact_bond_force(fn, ks, l0, v, Tu, Tnu, F);
    else {
      const double c = fn * v.rinv;
      for (int k = 0; k < 3; k++) F[k] = c * v.dx[k];
    }
  }
  // the energy: of an intact bond its springs', of a broken one its contact's
  double energy(bool intact, double un, double us2) const
  {
    return intact ? intact_energy(un, us2) : contact_energy(un);
  }
};

/* shear conservative: the fit term of a bond in the fits of both its ends, (Q_i + Q_j) dX on
   atom i (Q: DLSM::fit_gradient_matrix(), row-major; dX the reference vector)            */

inline void add_fit_force(const double *qi, const double *qj, const double *dX, double *F)
{
  for (int k = 0; k < 3; k++)
    F[k] += (qi[3 * k] + qj[3 * k]) * dX[0] + (qi[3 * k + 1] + qj[3 * k + 1]) * dX[1] +
        (qi[3 * k + 2] + qj[3 * k + 2]) * dX[2];
}

/* the laws of the bonds of one particle: the rows of its type in the per-type-pair tables,
   read once per particle (the bond loop indexes them by the partner's type, and with the
   surface correction by NSURFACE_CODES * type + the bond's code)                         */

struct LawRows {
  const double *kn, *ks, *Un, *Us;
  const double *knsurf, *kssurf;    // (surface mirror)
  Failure failure;

  // SHEAR: the shear spring's stiffness (else 0); MIRROR: the springs scaled by the code
  template <bool SHEAR, bool MIRROR> BondLaw law(int jtype, int code) const
  {
    const int at = MIRROR ? NSURFACE_CODES * jtype + code : 0;
    return {MIRROR ? knsurf[at] : kn[jtype],
            !SHEAR       ? 0.0
                : MIRROR ? kssurf[at]
                         : ks[jtype],
            Un[jtype], Us[jtype], failure};
  }
};

}    // namespace DLSM

#endif
