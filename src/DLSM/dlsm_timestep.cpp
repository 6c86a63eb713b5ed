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

double DLSMTimestep::measure(LAMMPS *lmp, const std::function<void()> &compute_forces, double dsize,
                             double kmax)
{
  Atom *atom = lmp->atom;
  Comm *comm = lmp->comm;
  MPI_Comm world = lmp->world;
  static constexpr int NITER = 100;                  // power iterations (converge from below)
  static constexpr double PERTURB = 1.0e-6;          // largest displacement, in particle sizes
  static constexpr double F0_NEGLIGIBLE = 1.0e-6;    // relative size of an f0 not stored
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const int dim = lmp->domain->dimension;
  double **x = atom->x;
  double **f = atom->f;
  const tagint *tag = atom->tag;

  // at most two copies per atom (memory): the iteration vector u lives in the displacement
  // x - x0, and M^-1 K u in f, as the iteration is indifferent to the scale of u; the
  // forces f0 at x0 are kept only where they are not negligible (below)
  std::vector<double> x0(3 * nlocal), f0;
  auto mass = [&](int i) {
    return (atom->rmass_flag ? atom->rmass[i] : atom->mass[atom->type[i]]) / lmp->force->ftm2v;
  };
  auto forces = [&]() {
    for (int i = 0; i < nall; i++) f[i][0] = f[i][1] = f[i][2] = 0.0;
    comm->forward_comm();
    compute_forces();
  };
  // x = x0 + u, u = w scaled to the largest displacement PERTURB dsize (w(i, k) on owned atoms)
  auto displace = [&](auto w) {
    double wmax_local = 0.0, wmax = 0.0;
    for (int i = 0; i < nlocal; i++)
      for (int k = 0; k < 3; k++) wmax_local = MAX(wmax_local, std::fabs(w(i, k)));
    MPI_Allreduce(&wmax_local, &wmax, 1, MPI_DOUBLE, MPI_MAX, world);
    if (wmax == 0.0) return false;
    const double scale = PERTURB * dsize / wmax;
    for (int i = 0; i < nlocal; i++)
      for (int k = 0; k < 3; k++) x[i][k] = x0[3 * i + k] + scale * w(i, k);
    return true;
  };

  for (int i = 0; i < nlocal; i++)
    for (int k = 0; k < 3; k++) x0[3 * i + k] = x[i][k];
  forces();
  // K u = -(f(x0 + u) - f0). Bonds made at this set-up are at their reference lengths, so f0
  // is round-off: below F0_NEGLIGIBLE of the force of the stiffest spring stretched by the
  // perturbation it changes K u by less than that fraction, and is not stored
  double fmax_local = 0.0, fmax = 0.0;
  for (int i = 0; i < nlocal; i++)
    for (int k = 0; k < 3; k++) fmax_local = MAX(fmax_local, std::fabs(f[i][k]));
  MPI_Allreduce(&fmax_local, &fmax, 1, MPI_DOUBLE, MPI_MAX, world);
  if (fmax > F0_NEGLIGIBLE * kmax * PERTURB * dsize) {
    f0.resize(3 * nlocal);
    for (int i = 0; i < nlocal; i++)
      for (int k = 0; k < 3; k++) f0[3 * i + k] = f[i][k];
  }
  const bool with_f0 = !f0.empty();

  // a start vector that depends on the atom IDs only
  bool moved = displace([&](int i, int k) {
    return (k < dim) ? DLSM::point_uniform(tag[i], k, 0, 2718281) - 0.5 : 0.0;
  });
  double lambda = 0.0;
  for (int it = 0; it < NITER && moved; it++) {
    forces();
    // f <- M^-1 K u = -(f - f0) / m; lambda = |M^-1 K u|_M / |u|_M
    double s[2] = {0.0, 0.0}, sall[2];
    for (int i = 0; i < nlocal; i++) {
      const double mi = mass(i);
      for (int k = 0; k < 3; k++) {
        const double u = x[i][k] - x0[3 * i + k];
        const double y = -(f[i][k] - (with_f0 ? f0[3 * i + k] : 0.0)) / mi;
        s[0] += mi * y * y;
        s[1] += mi * u * u;
        f[i][k] = y;
      }
    }
    MPI_Allreduce(s, sall, 2, MPI_DOUBLE, MPI_SUM, world);
    if (!(sall[0] > 0.0 && sall[1] > 0.0)) break;
    lambda = std::sqrt(sall[0] / sall[1]);
    moved = displace([&](int i, int k) {
      return f[i][k];
    });
  }

  for (int i = 0; i < nlocal; i++)
    for (int k = 0; k < 3; k++) x[i][k] = x0[3 * i + k];
  comm->forward_comm();
  for (int i = 0; i < nall; i++) f[i][0] = f[i][1] = f[i][2] = 0.0;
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
