/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   DLSM package: see the package README for authors.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   pair_style dlsm, the steps of its set-up (PairDLSM::setup gives their
   order): the bonds made from a full neighbor list, the constants derived
   from them (volume per particle, alpha, particle size, the spring
   constants and ultimate deformations of each type pair, the set-up
   summary) and the critical time step measured on the actual lattice.
------------------------------------------------------------------------- */

#include "pair_dlsm.h"

#include "atom.h"
#include "comm.h"
#include "dlsm_geometry.h"
#include "dlsm_kernel.h"
#include "dlsm_physics.h"
#include "dlsm_timestep.h"
#include "domain.h"
#include "error.h"
#include "fix_dlsm_bonds.h"
#include "force.h"
#include "lattice.h"
#include "memory.h"
#include "my_page.h"
#include "neigh_list.h"
#include "neighbor.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

using namespace LAMMPS_NS;

static constexpr double BIG = 1.0e300;

/* ----------------------------------------------------------------------
   the critical time step of the actual bonds and masses (DLSMTimestep::measure); no bond
   breaks under its small displacements (measuring_dt)
------------------------------------------------------------------------- */

double PairDLSM::measure_critical_timestep()
{
  double kmax = 0.0;    // the stiffest spring
  for (int a = 1; a <= atom->ntypes; a++)
    for (int b = 1; b <= atom->ntypes; b++)
      kmax = MAX(kmax, MAX(std::fabs(par.kn[a][b]), strain_needed ? std::fabs(par.ks[a][b]) : 0.0));
  measuring_dt = true;
  // the single-thread pass: a threaded variant's per-thread arrays are set up only later
  // (Verlet::setup calls this via Pair::setup before fix omp's setup_pre_force)
  const double dt = DLSMTimestep::measure(
      lmp,
      [this]() {
        PairDLSM::compute(0, 0);
      },
      dsize, kmax);
  strains.invalidate();
  measuring_dt = false;
  return dt;
}

/* ---------------------------------------------------------------------- */

void PairDLSM::build_bonds()
{
  neighbor->build_one(list);
  // each bond's strength factor: its Weibull draw, times its length factor under ultimate
  // strain (l0 over the particle size: the shortest pair within rbond, the shortest reference
  // bond that derive_constants() finds)
  const double d0 = par.ultimate == DLSM::ULTIMATE_STRAIN ? shortest_pair() : 0.0;
  std::function<double(const double *, const double *)> strength;    // (none: all 1)
  if (par.weibull_m > 0.0 || par.ultimate == DLSM::ULTIMATE_STRAIN)
    strength = [this, d0](const double *xi, const double *d) {
      return weibull_strength(xi, d) *
          DLSM::ultimate_length_factor(par.ultimate, std::sqrt(DLSM::length2(d)), d0);
    };
  bonds->make_bonds(list, par.rbond, strength);
  dtcrit_measured = 0.0;    // new bonds: the critical time step is measured again
  // the list is not used again: give its pages back (MyPage::init frees them and keeps one)
  // and its per-atom arrays (NeighList::grow makes them anew if it is ever built again)
  for (int t = 0; t < comm->nthreads; t++) list->ipage[t].init(list->oneatom, list->pgsize);
  list->inum = 0;
  memory->destroy(list->ilist);
  memory->destroy(list->numneigh);
  memory->sfree(list->firstneigh);
  list->firstneigh = nullptr;
  list->maxatom = 0;
  if (comm->me == 0)
    utils::logmesg(lmp,
                   bonds->compact
                       ? fmt::format("pair dlsm: reference vectors stored as a table of "
                                     "{} lattice directions\n",
                                     bonds->dirtab.size() / 4)
                       : std::string("pair dlsm: reference vectors stored per bond (more "
                                     "distinct ones than a lattice has)\n"));
}

// the shortest distance of two particles closer than rbond, from the full list (collective)
double PairDLSM::shortest_pair() const
{
  double **x = atom->x;
  const double rbsq = par.rbond * par.rbond;
  double r2min = BIG;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = list->firstneigh[i][jj] & NEIGHMASK;
      const double d[3] = {x[j][0] - x[i][0], x[j][1] - x[i][1], x[j][2] - x[i][2]};
      const double r2 = DLSM::length2(d);
      if (r2 < rbsq) r2min = MIN(r2min, r2);
    }
  }
  double all = BIG;
  MPI_Allreduce(&r2min, &all, 1, MPI_DOUBLE, MPI_MIN, world);
  return std::sqrt(all);
}

/* ----------------------------------------------------------------------
   strength factor of the bond from xi along d: 1, or Weibull-distributed
   from its midpoint (wrapped into the periodic box, on a grid of
   MIDPOINT_GRID rbond) and the seed: the same at both ends, on any rank
   count, for any atom IDs
------------------------------------------------------------------------- */

double PairDLSM::weibull_strength(const double *xi, const double *d) const
{
  if (par.weibull_m <= 0.0) return 1.0;
  double mid[3] = {xi[0] + 0.5 * d[0], xi[1] + 0.5 * d[1], xi[2] + 0.5 * d[2]};
  domain->remap(mid);
  std::int64_t q[3];
  for (int k = 0; k < 3; k++)
    q[k] = std::llround((mid[k] - domain->boxlo[k]) / (DLSM::MIDPOINT_GRID * par.rbond));
  return DLSM::weibull_from_uniform(DLSM::point_uniform(q[0], q[1], q[2], par.weibull_seed),
                                    par.weibull_m);
}

/* the edge vectors of the lattice's unit cell in box coordinates (scaled and oriented) */

static void lattice_edges(Lattice *lat, double e[3][3])
{
  double c[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (auto &p : c) lat->lattice2box(p[0], p[1], p[2]);
  for (int k = 0; k < 3; k++)
    for (int d = 0; d < 3; d++) e[k][d] = c[k + 1][d] - c[0][d];
}

/* ----------------------------------------------------------------------
   alpha, particle size and spring constants from the stored bonds
------------------------------------------------------------------------- */

void PairDLSM::derive_constants()
{
  volume_per_particle();
  const Coordination c = coordination();
  if (par.surface == DLSM::SURFACE_MIRROR) surface_codes();
  int shear_springs;    // some ks != 0
  const std::string summary = spring_constants(shear_springs);
  if (comm->me == 0 && first_setup) print_summary(c, shear_springs, summary);
  // the shear failure criterion needs the strain pass even where ks = 0 (nu = 1/4)
  strain_needed = shear_springs || par.failure == DLSM::FAIL_NORMAL_SHEAR;
  first_setup = 0;
}

/* volume per particle: keyword volume, else the lattice when the bonds are made; kept (and
   written to restart files) afterwards, like the bonds                                      */

void PairDLSM::volume_per_particle()
{
  const int dim = domain->dimension;
  if (par.vuser > 0.0)
    par.vpart = par.vuser * (dim == 2 ? par.thick : 1.0);
  else if (par.vpart == 0.0) {
    Lattice *lat = domain->lattice;
    if (!lat || lat->style == Lattice::NONE)
      error->all(FLERR,
                 "Pair style dlsm needs the volume per particle: define a lattice or use "
                 "pair_style dlsm keyword volume");
    double e[3][3];
    lattice_edges(lat, e);
    par.vpart = DLSM::cell_measure(e, dim) / lat->nbasis * (dim == 2 ? par.thick : 1.0);
  }
}

/* the per-type masses from the material file's density: m = density * volume per particle,
   for the types whose mass the input did not set (mass, or a data or restart file) and those
   this style set before, when their material changed since (a new pair_coeff); each printed.
   A mass the input set stays (the set-up summary warns where it is not density * volume)   */

void PairDLSM::masses_from_density()
{
  if (atom->rmass_flag || !atom->mass) return;
  const int ntypes = atom->ntypes;
  mass_from_density.resize(ntypes + 1, 0.0);
  auto ours = [&](int i) {
    return par.density[i] > 0.0 &&
        (!atom->mass_setflag[i] ||
         (mass_from_density[i] > 0.0 && atom->mass[i] == mass_from_density[i]));
  };
  bool any = false;
  for (int i = 1; i <= ntypes; i++) any = any || ours(i);
  if (!any) return;
  volume_per_particle();
  for (int i = 1; i <= ntypes; i++) {
    if (!ours(i)) continue;
    const double m = material_mass(i);
    if (atom->mass_setflag[i] && atom->mass[i] == m) continue;
    atom->set_mass(FLERR, i, m);
    mass_from_density[i] = m;
    if (comm->me == 0)
      utils::logmesg(lmp,
                     "pair dlsm: mass of type {} set to {:.6g} (density {:.6g} * volume per "
                     "particle {:.6g})\n",
                     i, m, par.density[i], par.vpart);
  }
}

/* the particle size dsize (the shortest reference bond), the lattice's bonds per site, and
   alpha; the bonds of the model and the most any particle has                               */

PairDLSM::Coordination PairDLSM::coordination()
{
  // alpha over the fully coordinated particles (the interior of a lattice): sum over bonds,
  // each counted once, of l0^2 / V. A model with no such particle (a plate of a few layers)
  // takes the lattice's own: the most coordinated particles of a two-layer sc plate have 13
  // of the 18 bonds, and their alpha would make the springs 1.43 times too stiff

  const int nlocal = atom->nlocal;
  const int *npartner = bonds->npartner;
  int nb_local = 0;
  double dmin_local = BIG;
  bigint nbond_local = 0;
  for (int i = 0; i < nlocal; i++) {
    nb_local = MAX(nb_local, npartner[i]);
    nbond_local += npartner[i];
    for (int m = 0; m < npartner[i]; m++) dmin_local = MIN(dmin_local, bonds->reflen(i, m));
  }
  Coordination c;
  MPI_Allreduce(&nb_local, &c.nbfull, 1, MPI_INT, MPI_MAX, world);
  const int nbfull = c.nbfull;
  MPI_Allreduce(&dmin_local, &dsize, 1, MPI_DOUBLE, MPI_MIN, world);
  double suml2_lattice = 0.0;
  nbond_lattice = (par.vuser > 0.0) ? 0 : lattice_bonds(suml2_lattice);
  double s[2] = {0.0, 0.0}, sall[2];
  for (int i = 0; i < nlocal; i++) {
    if (npartner[i] != nbfull) continue;
    double l2 = 0.0;
    for (int m = 0; m < npartner[i]; m++) {
      const double *r = bonds->refvec(i, m);
      l2 += r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
    }
    s[0] += 0.5 * l2;
    s[1] += 1.0;
  }
  MPI_Allreduce(s, sall, 2, MPI_DOUBLE, MPI_SUM, world);
  MPI_Allreduce(&nbond_local, &c.nbond_all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (c.nbond_all == 0) error->all(FLERR, "Pair style dlsm: the model has no bonds");
  c.nfull = (bigint) sall[1];
  c.thin = nbond_lattice > nbfull;    // no particle has all the lattice's bonds
  const bool thin = c.thin;
  if (par.auser > 0.0)
    alpha = par.auser;
  else
    alpha = thin ? 0.5 * suml2_lattice / par.vpart : sall[0] / sall[1] / par.vpart;
  // a lattice body's interior is most of it, and a full site the commonest; in a random
  // packing the coordination scatters about its mean, the most coordinated particles are a
  // minority, and their alpha makes the springs too soft (26 % on a 2d packing with rbond 1.5 d:
  // 7 bonds against 5.85 on average, alpha 4.71 against 3.48)
  if (par.auser == 0.0 && !thin && !bonds->compact && first_setup) {
    std::vector<bigint> hist(nbfull + 1, 0), hall(nbfull + 1, 0);
    for (int i = 0; i < nlocal; i++) hist[npartner[i]]++;
    MPI_Allreduce(hist.data(), hall.data(), nbfull + 1, MPI_LMP_BIGINT, MPI_SUM, world);
    const int mode = std::max_element(hall.begin(), hall.end()) - hall.begin();
    if (mode != nbfull && comm->me == 0)
      error->warning(FLERR,
                     "Pair style dlsm: {} of {} particles have the most bonds any has ({}), "
                     "{} the commonest number ({}), and alpha is the mean of the former: an "
                     "irregular packing? Give its alpha (pair_style dlsm keyword alpha)",
                     c.nfull, atom->natoms, nbfull, hall[mode], mode);
  }
  if (thin && par.surface == DLSM::SURFACE_NONE && comm->me == 0 && first_setup)
    error->warning(FLERR,
                   "Pair style dlsm: no particle has all {} bonds of the lattice (at most {}: a "
                   "plate of few layers?); its in-plane stiffness lacks the bonds beyond its faces "
                   "(use pair_style dlsm ... surface mirror)",
                   nbond_lattice, nbfull);
  return c;
}

/* the spring constants and ultimate deformations of each type pair, whether some pair can
   break, and the Gershgorin bound of the time step; returns the summary's lines of the pairs */

std::string PairDLSM::spring_constants(int &shear_springs)
{
  const int nlocal = atom->nlocal;
  const int ntypes = atom->ntypes;
  double *mass = atom->mass;
  double mmin_local = BIG;
  if (atom->rmass_flag)
    for (int i = 0; i < nlocal; i++) mmin_local = MIN(mmin_local, atom->rmass[i]);
  double mmin = BIG;
  if (atom->rmass_flag) MPI_Allreduce(&mmin_local, &mmin, 1, MPI_DOUBLE, MPI_MIN, world);
  double dtcrit = BIG;
  const double spring_sum =
      DLSMTimestep::max_spring_sum(lmp, bonds, par.surface == DLSM::SURFACE_MIRROR);
  shear_springs = 0;
  break_active = 0;
  normal_break_active = 0;
  std::string summary;
  for (int i = 1; i <= ntypes; i++)
    for (int j = i; j <= ntypes; j++) {
      // E * length is a force per length in lj, si, cgs; nktv2p converts it elsewhere
      const auto k = DLSM::springs_from_elastic(par.E[i][j], par.nu[i][j], alpha, par.model);
      par.kn[i][j] = par.kn[j][i] = k.kn / force->nktv2p;
      par.ks[i][j] = par.ks[j][i] = par.shear != DLSM::SHEAR_OFF ? k.ks / force->nktv2p : 0.0;
      for (int c = 0; c < DLSM::NSURFACE_CODES; c++) {
        const double fc = DLSM::surface_factor(c);
        par.knsurf[i][DLSM::NSURFACE_CODES * j + c] = par.knsurf[j][DLSM::NSURFACE_CODES * i + c] =
            fc * par.kn[i][j];
        par.kssurf[i][DLSM::NSURFACE_CODES * j + c] = par.kssurf[j][DLSM::NSURFACE_CODES * i + c] =
            fc * par.ks[i][j];
      }
      if (par.ks[i][j] != 0.0) shear_springs = 1;
      if (par.dref[i][j] > 0.0)
        par.Un[i][j] = par.Un[j][i] =
            DLSM::scaled_ultimate(par.Unref[i][j], par.dref[i][j], dsize, par.Unscaling[i][j]);
      if (std::isfinite(par.Un[i][j]) ||
          (par.failure == DLSM::FAIL_NORMAL_SHEAR && std::isfinite(par.Us[i][j])))
        break_active = 1;
      if (std::isfinite(par.Un[i][j])) normal_break_active = 1;
      const double m = atom->rmass_flag ? mmin : MIN(mass[i], mass[j]);
      // a = f / m * ftm2v: the time step of a mass m / ftm2v in the run's units
      const double dt_ij =
          DLSM::critical_timestep(m / force->ftm2v, par.kn[i][j], par.ks[i][j], spring_sum);
      dtcrit = MIN(dtcrit, dt_ij);
      summary += fmt::format("  types {} {}: E {:.6g} nu {:.6g} kn {:.6g} ks {:.6g} Un {:.6g} "
                             "dt bound {:.6g}\n",
                             i, j, par.E[i][j], par.nu[i][j], par.kn[i][j], par.ks[i][j],
                             par.Un[i][j], dt_ij);
    }
  dtcrit_bound = dtcrit;
  return summary;
}

/* ----------------------------------------------------------------------
   the kernels' path (dlsm_kernel.h): the environment variable DLSM_KERNEL (auto, scalar) on a
   CPU with or without AVX2 and FMA; the same on every rank, the one all ranks' CPUs run
------------------------------------------------------------------------- */

void PairDLSM::choose_kernel()
{
  const char *value = std::getenv(DLSM::KERNEL_ENV);
  const int local = DLSM::kernel_for_request(value, DLSM::cpu_has_avx2_fma());
  int path = local;
  MPI_Allreduce(&local, &path, 1, MPI_INT, MPI_MIN, world);
  if (path < 0)
    error->all(FLERR, "Pair style dlsm: unknown {} value {} (allowed: auto, scalar)",
               DLSM::KERNEL_ENV, local < 0 && value ? value : "(on another rank)");
  strains.kernel = path;
}

// the set-up summary (rank 0, at the first set-up), and a mass that is not density * volume
void PairDLSM::print_summary(const Coordination &c, int shear_springs, const std::string &pairs)
{
  // masses should be density * volume per particle (a deliberate mass scaling is allowed)
  static constexpr double MASS_TOL = 1.0e-6;
  double *mass = atom->mass;
  if (!atom->rmass_flag)
    for (int i = 1; i <= atom->ntypes; i++)
      if (par.density[i] > 0.0 && std::fabs(mass[i] - material_mass(i)) > MASS_TOL * mass[i])
        error->warning(FLERR,
                       "Pair style dlsm: mass {:.6g} of type {} differs from density * volume "
                       "per particle = {:.6g}",
                       mass[i], i, material_mass(i));
  utils::logmesg(lmp,
                 "pair dlsm: {} bonds, {:.4g} bonds per particle (max {}), particle size {:.6g}, "
                 "volume per particle {:.6g}, alpha {:.6g}{}, shear springs {}, "
                 "{}, surface {}, kernels {}\n{}",
                 c.nbond_all / 2, (double) c.nbond_all / atom->natoms, c.nbfull, dsize, par.vpart,
                 alpha,
                 par.auser > 0.0 ? " (given)"
                     : c.thin ? fmt::format(" (of the lattice's {} bonds per site)", nbond_lattice)
                              : "",
                 shear_springs ? "on" : "off",
                 !break_active                               ? "unbreakable"
                     : par.ultimate == DLSM::ULTIMATE_STRAIN ? "breakable at the strain Un / d"
                                                             : "breakable",
                 par.surface == DLSM::SURFACE_MIRROR ? "mirror" : "none",
                 DLSM::kernel_name(strains.kernel), pairs);
}

/* ----------------------------------------------------------------------
   bonds per site of the lattice (domain->lattice) within rbond, and the sum of their squared
   lengths over the basis atoms' means (distance^2, each bond counted at both ends); 0 without
   a lattice. The cells within reach: rbond over the smallest height of the cell, plus one
------------------------------------------------------------------------- */

int PairDLSM::lattice_bonds(double &suml2) const
{
  suml2 = 0.0;
  Lattice *lat = domain->lattice;
  if (!lat || lat->style == Lattice::NONE) return 0;
  const int dim = domain->dimension;
  double edges[3][3];
  lattice_edges(lat, edges);
  const double cell = DLSM::cell_measure(edges, 3);
  DLSM::Vec3 e[3];
  for (int k = 0; k < 3; k++) e[k] = DLSM::Vec3(edges[k][0], edges[k][1], edges[k][2]);
  int reach[3] = {0, 0, 0};
  for (int k = 0; k < dim; k++) {
    const double height = cell / e[(k + 1) % 3].cross(e[(k + 2) % 3]).norm();
    reach[k] = static_cast<int>(std::ceil(par.rbond / height)) + 1;
  }
  const double rbsq = par.rbond * par.rbond;
  int nmax_bonds = 0;
  for (int b = 0; b < lat->nbasis; b++) {
    double o[3] = {lat->basis[b][0], lat->basis[b][1], lat->basis[b][2]};
    lat->lattice2box(o[0], o[1], o[2]);
    int nb = 0;
    double l2 = 0.0;
    for (int q = 0; q < lat->nbasis; q++)
      for (int i = -reach[0]; i <= reach[0]; i++)
        for (int j = -reach[1]; j <= reach[1]; j++)
          for (int k = -reach[2]; k <= reach[2]; k++) {
            double p[3] = {i + lat->basis[q][0], j + lat->basis[q][1], k + lat->basis[q][2]};
            lat->lattice2box(p[0], p[1], p[2]);
            const double d[3] = {p[0] - o[0], p[1] - o[1], p[2] - o[2]};
            const double r2 = DLSM::length2(d);
            if (r2 > 0.0 && r2 < rbsq) {
              nb++;
              l2 += r2;
            }
          }
    nmax_bonds = MAX(nmax_bonds, nb);
    suml2 += l2 / lat->nbasis;
  }
  return nmax_bonds;
}
