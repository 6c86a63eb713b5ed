/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   DLSM package: see the package README for authors.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   The stable time step of pair_style dlsm: measured on the actual lattice
   (power iteration), the checksum that says when to measure it again, and
   the Gershgorin bound's spring sum.
------------------------------------------------------------------------- */

#include "dlsm_timestep.h"

#include "atom.h"
#include "comm.h"
#include "dlsm_checksum.h"
#include "dlsm_params.h"
#include "dlsm_physics.h"
#include "domain.h"
#include "fix_dlsm_bonds.h"
#include "force.h"

#include <cmath>
#include <vector>

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   checksum of what the critical time step depends on: the spring constants,
   the surface correction and the shear force's form, the per-type masses and
   each atom's type, per-atom mass and exclusion from the surface correction
   (any order, any rank count). Bonds only break after they were made, which lowers the
   lattice's frequencies: a measurement stays a safe limit then; new bonds
   (build_bonds) measure again.
------------------------------------------------------------------------- */

std::uint64_t DLSMTimestep::signature(LAMMPS *lmp, const DLSMParams &par, int strain_needed,
                                      int exclude_bit)
{
  Atom *atom = lmp->atom;
  const int ntypes = atom->ntypes;
  std::uint64_t h = DLSM::fnv1a(&strain_needed, sizeof strain_needed);
  // the surface factors scale springs, and the conservative shear force is stiffer than the
  // paper's: both change the highest frequency
  h = DLSM::fnv1a(&par.surface, sizeof par.surface, h);
  h = DLSM::fnv1a(&par.shear, sizeof par.shear, h);
  for (int i = 1; i <= ntypes; i++) {
    h = DLSM::fnv1a(par.kn[i] + 1, ntypes * sizeof(double), h);
    h = DLSM::fnv1a(par.ks[i] + 1, ntypes * sizeof(double), h);
  }
  if (atom->mass) h = DLSM::fnv1a(atom->mass + 1, ntypes * sizeof(double), h);
  std::uint64_t atoms = 0, all = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    std::uint64_t a = DLSM::fnv1a(&atom->tag[i], sizeof(tagint));
    a = DLSM::fnv1a(&atom->type[i], sizeof(int), a);
    if (atom->rmass_flag) a = DLSM::fnv1a(&atom->rmass[i], sizeof(double), a);
    // (a particle left out of the surface correction has softer springs)
    const int left_out = (atom->mask[i] & exclude_bit) ? 1 : 0;
    a = DLSM::fnv1a(&left_out, sizeof left_out, a);
    atoms += DLSM::set_term(a);
  }
  MPI_Allreduce(&atoms, &all, 1, MPI_UINT64_T, MPI_SUM, lmp->world);
  return DLSM::fnv1a(&all, sizeof all, h);
}

/* ----------------------------------------------------------------------
   critical time step 2 / omega_max of velocity Verlet for the actual bonds
   and masses: omega_max^2 is the largest eigenvalue of M^-1 K, found by
   power iteration with K applied as a difference of spring forces under a
   small displacement (no breaking: this runs during set-up)
------------------------------------------------------------------------- */

namespace {

/* one measurement's vectors and steps. The iteration vector u lives in the displacement
   x - x0 and M^-1 K u in f, as the iteration is indifferent to the scale of u: at most two
   copies per atom (memory), x0 and, where they are not negligible, the forces f0 at x0 */

class PowerIteration {
 public:
  static constexpr double PERTURB = 1.0e-6;    // largest displacement, in particle sizes

  PowerIteration(LAMMPS *lmp, const std::function<void()> &compute_forces, double dsize) :
      lmp(lmp), compute_forces(compute_forces), dsize(dsize), nlocal(lmp->atom->nlocal),
      x(lmp->atom->x), f(lmp->atom->f), x0(3 * nlocal)
  {
    for (int i = 0; i < nlocal; i++)
      for (int k = 0; k < 3; k++) x0[3 * i + k] = x[i][k];
  }

  // the forces at the current positions in f (zeroed first, the ghosts' positions sent)
  void forces()
  {
    zero_forces();
    lmp->comm->forward_comm();
    compute_forces();
  }

  /* f0 = f(x0), for K u = -(f(x0 + u) - f0). Bonds made at this set-up are at their
     reference lengths, so f0 is round-off: below F0_NEGLIGIBLE of the force of the stiffest
     spring (kmax) stretched by the perturbation it changes K u by less than that fraction,
     and is not stored                                                                      */
  void keep_start_forces(double kmax)
  {
    static constexpr double F0_NEGLIGIBLE = 1.0e-6;    // relative size of an f0 not stored
    forces();
    if (max_abs([&](int i, int k) {
          return f[i][k];
        }) > F0_NEGLIGIBLE * kmax * PERTURB * dsize) {
      f0.resize(3 * nlocal);
      for (int i = 0; i < nlocal; i++)
        for (int k = 0; k < 3; k++) f0[3 * i + k] = f[i][k];
    }
  }

  // x = x0 + u, u = w scaled to the largest displacement PERTURB dsize (w(i, k) on owned
  // atoms); false if w is zero
  template <typename W> bool displace(W w)
  {
    const double wmax = max_abs(w);
    if (wmax == 0.0) return false;
    const double scale = PERTURB * dsize / wmax;
    for (int i = 0; i < nlocal; i++)
      for (int k = 0; k < 3; k++) x[i][k] = x0[3 * i + k] + scale * w(i, k);
    return true;
  }
  bool displace_along_f()
  {
    return displace([&](int i, int k) {
      return f[i][k];
    });
  }

  // f <- M^-1 K u = -(f(x0 + u) - f0) / m; returns lambda = |M^-1 K u|_M / |u|_M, or 0
  double apply()
  {
    Atom *atom = lmp->atom;
    const bool with_f0 = !f0.empty();
    forces();
    double s[2] = {0.0, 0.0}, sall[2];
    for (int i = 0; i < nlocal; i++) {
      const double mi =
          (atom->rmass_flag ? atom->rmass[i] : atom->mass[atom->type[i]]) / lmp->force->ftm2v;
      for (int k = 0; k < 3; k++) {
        const double u = x[i][k] - x0[3 * i + k];
        const double y = -(f[i][k] - (with_f0 ? f0[3 * i + k] : 0.0)) / mi;
        s[0] += mi * y * y;
        s[1] += mi * u * u;
        f[i][k] = y;
      }
    }
    MPI_Allreduce(s, sall, 2, MPI_DOUBLE, MPI_SUM, lmp->world);
    if (!(sall[0] > 0.0 && sall[1] > 0.0)) return 0.0;
    return std::sqrt(sall[0] / sall[1]);
  }

  // the positions and forces as they were
  void restore()
  {
    for (int i = 0; i < nlocal; i++)
      for (int k = 0; k < 3; k++) x[i][k] = x0[3 * i + k];
    lmp->comm->forward_comm();
    zero_forces();
  }

 private:
  LAMMPS *lmp;
  const std::function<void()> &compute_forces;
  const double dsize;
  const int nlocal;
  double **x, **f;
  std::vector<double> x0, f0;

  // f = 0 on owned and ghost atoms
  void zero_forces()
  {
    const int nall = nlocal + lmp->atom->nghost;
    for (int i = 0; i < nall; i++) f[i][0] = f[i][1] = f[i][2] = 0.0;
  }

  // the largest |w(i, k)| over the owned atoms of all ranks
  template <typename W> double max_abs(W w) const
  {
    double local = 0.0, all = 0.0;
    for (int i = 0; i < nlocal; i++)
      for (int k = 0; k < 3; k++) local = MAX(local, std::fabs(w(i, k)));
    MPI_Allreduce(&local, &all, 1, MPI_DOUBLE, MPI_MAX, lmp->world);
    return all;
  }
};

}    // namespace

double DLSMTimestep::measure(LAMMPS *lmp, const std::function<void()> &compute_forces, double dsize,
                             double kmax)
{
  static constexpr int NITER = 100;    // power iterations (converge from below)
  const int dim = lmp->domain->dimension;
  const tagint *tag = lmp->atom->tag;
  PowerIteration p(lmp, compute_forces, dsize);
  p.keep_start_forces(kmax);
  // a start vector that depends on the atom IDs only
  bool moved = p.displace([&](int i, int k) {
    return (k < dim) ? DLSM::point_uniform(tag[i], k, 0, 2718281) - 0.5 : 0.0;
  });
  double lambda = 0.0;
  for (int it = 0; it < NITER && moved; it++) {
    const double estimate = p.apply();
    if (estimate == 0.0) break;
    lambda = estimate;
    moved = p.displace_along_f();
  }
  p.restore();
  return (lambda > 0.0) ? 2.0 / std::sqrt(lambda) : UNLIMITED;
}

/* the largest sum over one particle's bonds of their spring factors (the number of bonds
   without a surface correction): the Gershgorin bound of the stable time step            */

double DLSMTimestep::max_spring_sum(LAMMPS *lmp, const FixDLSMBonds *bonds, bool mirror)
{
  Atom *atom = lmp->atom;
  double smax = 0.0, sall = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    double sum = bonds->npartner[i];
    if (mirror)
      for (int m = 0; m < bonds->npartner[i]; m++)
        sum += DLSM::surface_factor(bonds->surf[i][m]) - 1.0;
    smax = MAX(smax, sum);
  }
  MPI_Allreduce(&smax, &sall, 1, MPI_DOUBLE, MPI_MAX, lmp->world);
  return sall;
}
