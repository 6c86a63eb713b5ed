/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   DLSM package: see the package README for authors.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   fix dlsm/damp: local non-viscous damping (paper Eq. 12),
   f_k <- f_k - chi |f_k| sgn(v_k) per component, with v the half-step
   velocity of velocity Verlet at post_force time; sgn(0) = 0.
------------------------------------------------------------------------- */

#include "fix_dlsm_damp.h"

#include "atom.h"
#include "comm.h"
#include "dlsm_checksum.h"
#include "dlsm_physics.h"
#include "error.h"
#include "memory.h"
#include "modify.h"
#include "pair_dlsm.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

// the code of three signs (-1, 0, 1 each) and back
static inline unsigned char sign_code(int s0, int s1, int s2)
{
  return static_cast<unsigned char>((s0 + 1) + 3 * (s1 + 1) + 9 * (s2 + 1));
}

static inline int sign_of_code(unsigned char code, int k)
{
  static constexpr int POW3[3] = {1, 3, 9};
  return (code / POW3[k]) % 3 - 1;
}

// the global restart record: sign_step, vsum_end (bits), vsum_valid, the work W, then the
// checksum of the four; the per-atom one: its size, the sign code, their checksum
static constexpr int NGLOBAL = 5;
static constexpr int NPERATOM = 3;

/* ---------------------------------------------------------------------- */

FixDLSMDamp::FixDLSMDamp(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), chi(0.0), work(0.0), ilevel_respa(0), sgn(nullptr), nmax(0), sign_step(-1),
    vsum_end(0), vsum_valid(0)
{
  if (narg != 4)
    error->all(FLERR, "Illegal fix dlsm/damp command: expected fix ID group dlsm/damp chi");
  chi = utils::numeric(FLERR, arg[3], false, lmp);
  if (!(chi >= 0.0 && chi < 1.0))
    error->all(FLERR, "Fix dlsm/damp: chi must satisfy 0 <= chi < 1, got {}", arg[3]);

  scalar_flag = 1;
  global_freq = 1;
  extscalar = 1;
  energy_global_flag = 0;
  dynamic_group_allow = 1;
  restart_global = 1;
  restart_peratom = 1;
  create_attribute = 1;
  maxexchange = 1;

  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nmax; i++) set_arrays(i);
}

FixDLSMDamp::~FixDLSMDamp()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(sgn);
}

/* ---------------------------------------------------------------------- */

int FixDLSMDamp::setmask()
{
  return POST_FORCE | MIN_POST_FORCE;
}

/* ----------------------------------------------------------------------
   a trap: atoms whose motion fix move prescribes take no heed of their forces, so damping them
   only changes the forces a load is read from (by up to chi |f|: a platen's load 1 + chi times
   too high); said once per run where the groups share atoms
------------------------------------------------------------------------- */

void FixDLSMDamp::init()
{
  const int *mask = atom->mask;
  for (Fix *f : modify->get_fix_by_style("^move$")) {
    bigint nboth = 0, nall = 0;
    for (int i = 0; i < atom->nlocal; i++)
      if ((mask[i] & groupbit) && (mask[i] & f->groupbit)) nboth++;
    MPI_Allreduce(&nboth, &nall, 1, MPI_LMP_BIGINT, MPI_SUM, world);
    if (nall && comm->me == 0)
      error->warning(FLERR,
                     "Fix dlsm/damp: {} atoms of its group are moved by fix {} (style move), "
                     "which ignores their forces: damping them only changes the forces a load "
                     "is read from (up to a factor 1 + chi); leave them out of the damping group",
                     nall, f->id);
  }
}

/* ----------------------------------------------------------------------
   set-up: a run that continues the last damped step (same step, same
   velocities) damps the set-up forces (the same forces again) as that step
   did; any other start damps by the velocities the atoms have
------------------------------------------------------------------------- */

void FixDLSMDamp::setup(int /*vflag*/)
{
  if (!continues_last_step()) {
    damp_range(0, atom->nlocal, RECORD);
    return;
  }
  bigint nunknown = 0, nall = 0;
  damp_range(0, atom->nlocal, STORED, &nunknown);
  MPI_Allreduce(&nunknown, &nall, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (nall && comm->me == 0)
    error->warning(FLERR,
                   "Fix dlsm/damp: {} atoms have no damping directions of step {} (the restart "
                   "file's per-atom data needs a fix of the same ID and style); their set-up "
                   "forces are damped by their velocities",
                   nall, sign_step);
}

bool FixDLSMDamp::continues_last_step()
{
  if (sign_step != update->ntimestep || !vsum_valid) return false;
  return velocity_checksum() == vsum_end;
}

// minimization moves the atoms without a time step: no direction of a step to continue
void FixDLSMDamp::min_setup(int vflag)
{
  min_post_force(vflag);
}

void FixDLSMDamp::min_post_force(int /*vflag*/)
{
  sign_step = -1;
  add_work(damp_range(0, atom->nlocal, RECORD));
}

/* ---------------------------------------------------------------------- */

void FixDLSMDamp::post_force(int /*vflag*/)
{
  end_post_force(damp_range(0, atom->nlocal, RECORD));
}

// a step's damping is done: its work, and its signs are the last step's
void FixDLSMDamp::end_post_force(double power)
{
  add_work(power);
  sign_step = update->ntimestep;
  vsum_valid = 0;
}

// the velocities at the end of the run's last step
void FixDLSMDamp::post_run()
{
  vsum_end = velocity_checksum();
  vsum_valid = 1;
}

double FixDLSMDamp::damp_range(int from, int to, Directions how, bigint *nunknown)
{
  double **f = atom->f;
  double **v = atom->v;
  const int *mask = atom->mask;
  double power = 0.0;

  for (int i = from; i < to; i++) {
    if (!(mask[i] & groupbit)) continue;
    int s[3];
    const bool stored = how == STORED && sgn[i] != UNKNOWN;
    for (int k = 0; k < 3; k++)
      s[k] = stored ? sign_of_code(sgn[i], k) : DLSM::velocity_sign(v[i][k]);
    if (how == RECORD)
      sgn[i] = sign_code(s[0], s[1], s[2]);
    else if (!stored)
      (*nunknown)++;
    for (int k = 0; k < 3; k++) {
      const double fd = DLSM::damping_force_of_sign(f[i][k], s[k], chi);
      f[i][k] += fd;
      power += fd * v[i][k];
    }
  }
  return power;
}

void FixDLSMDamp::add_work(double power)
{
  // the damping forces do work -chi |f| |v| <= 0 on the particles
  if (!update->setupflag) work -= power * update->dt;
}

// order- and rank-independent checksum of the owned atoms' velocities (and IDs) (collective)
std::uint64_t FixDLSMDamp::velocity_checksum() const
{
  std::uint64_t mine = 0, all = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    std::uint64_t h = DLSM::fnv1a(atom->v[i], 3 * sizeof(double));
    if (atom->tag_enable) h = DLSM::fnv1a(&atom->tag[i], sizeof(tagint), h);
    mine += DLSM::set_term(h);
  }
  MPI_Allreduce(&mine, &all, 1, MPI_UINT64_T, MPI_SUM, world);
  return all;
}

/* ----------------------------------------------------------------------
   energy removed by damping since the fix was defined (energy units)
------------------------------------------------------------------------- */

double FixDLSMDamp::compute_scalar()
{
  double all = 0.0;
  MPI_Allreduce(&work, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

/* ----------------------------------------------------------------------
   per-atom signs: migrate with the atoms, go to restart files
------------------------------------------------------------------------- */

double FixDLSMDamp::memory_usage()
{
  return (double) nmax * sizeof(unsigned char);
}

void FixDLSMDamp::grow_arrays(int n)
{
  memory->grow(sgn, n, "dlsm/damp:sgn");
  nmax = n;
}

void FixDLSMDamp::copy_arrays(int i, int j, int /*delflag*/)
{
  sgn[j] = sgn[i];
}

void FixDLSMDamp::set_arrays(int i)
{
  sgn[i] = UNKNOWN;
}

int FixDLSMDamp::pack_exchange(int i, double *buf)
{
  buf[0] = sgn[i];
  return 1;
}

int FixDLSMDamp::unpack_exchange(int nlocal, double *buf)
{
  sgn[nlocal] = static_cast<unsigned char>(buf[0]);
  return 1;
}

void FixDLSMDamp::write_restart(FILE *fp)
{
  // written by the restart command during a run, at the end of a step: its velocities
  if (update->whichflag == 1 && sign_step == update->ntimestep) {
    vsum_end = velocity_checksum();
    vsum_valid = 1;
  }
  const double W = compute_scalar();
  if (comm->me == 0) {
    double list[NGLOBAL] = {(double) sign_step, DLSM::checksum_as_double(vsum_end),
                            (double) vsum_valid, W, 0.0};
    DLSM::seal(list, NGLOBAL);
    int size = NGLOBAL * sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), NGLOBAL, fp);
  }
}

void FixDLSMDamp::restart(char *buf)
{
  double list[NGLOBAL];
  std::memcpy(list, buf, sizeof(list));
  if (!DLSM::sealed(list, NGLOBAL) ||
      !(std::isfinite(list[0]) && std::isfinite(list[3]) && (list[2] == 0.0 || list[2] == 1.0)))
    error->all(FLERR, "Fix dlsm/damp: corrupted global data in restart file {}",
               PairDLSM::restart_file_of(lmp));
  sign_step = (bigint) list[0];
  vsum_end = DLSM::checksum_of_double(list[1]);
  vsum_valid = (int) list[2];
  work = (comm->me == 0) ? list[3] : 0.0;
}

int FixDLSMDamp::pack_restart(int i, double *buf)
{
  // buf[0] = the size of this block, so other fixes can skip it
  buf[0] = NPERATOM;
  buf[1] = sgn[i];
  DLSM::seal(buf, NPERATOM);
  return NPERATOM;
}

void FixDLSMDamp::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  const int ncol = atom->nextra_store;
  bool ok = true;
  for (int i = 0; i < nth && ok; i++) {
    const double size = extra[nlocal][m];
    ok = size >= 1.0 && size <= ncol - m - NPERATOM && size == std::floor(size);
    if (ok) m += static_cast<int>(size);
  }
  const double *b = &extra[nlocal][m];
  const double code = ok ? b[1] : -1.0;
  ok = ok && b[0] == NPERATOM && DLSM::sealed(b, NPERATOM);
  if (!(ok && code >= 0.0 && code <= UNKNOWN && code == std::floor(code)))
    error->one(FLERR, "Fix dlsm/damp: corrupted per-atom data of atom {} in restart file {}",
               atom->tag[nlocal], PairDLSM::restart_file_of(lmp));
  sgn[nlocal] = static_cast<unsigned char>(code);
}

int FixDLSMDamp::size_restart(int /*i*/)
{
  return NPERATOM;
}

int FixDLSMDamp::maxsize_restart()
{
  return NPERATOM;
}
