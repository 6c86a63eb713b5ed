/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   DLSM package: see the package README for authors.
------------------------------------------------------------------------- */

#include "fix_dlsm_bonds.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "memory.h"

using namespace LAMMPS_NS;
using namespace FixConst;

/* ---------------------------------------------------------------------- */

FixDLSMBonds::FixDLSMBonds(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), created(0), epoch(0), maxpartner(1), npartner(nullptr), selftag(nullptr), erel(nullptr), partner(nullptr),
    ref(nullptr), state(nullptr), strength(nullptr), heterogeneous(0), nmax(0)
{
  if (narg != 3) error->all(FLERR, "Illegal fix {} command: takes no arguments", style);

  restart_global = 1;
  restart_peratom = 1;
  create_attribute = 1;
  stores_ids = 1;
  maxexchange_dynamic = 1;
  maxexchange = PER_ATOM + VALUES_PER_BOND * maxpartner;

  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nmax; i++) set_arrays(i);
}

/* ---------------------------------------------------------------------- */

FixDLSMBonds::~FixDLSMBonds()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(npartner);
  memory->destroy(selftag);
  memory->destroy(erel);
  memory->destroy(partner);
  memory->destroy(ref);
  memory->destroy(state);
  memory->destroy(strength);
}

/* ---------------------------------------------------------------------- */

int FixDLSMBonds::setmask()
{
  return 0;
}

/* ---------------------------------------------------------------------- */

void FixDLSMBonds::set_maxpartner(int n, int heterogeneous_flag)
{
  if (created) error->all(FLERR, "Fix {} cannot change its capacity once bonds exist", style);
  maxpartner = MAX(n, 1);
  heterogeneous = heterogeneous_flag;
  maxexchange = PER_ATOM + VALUES_PER_BOND * maxpartner;
  memory->destroy(partner);
  memory->destroy(ref);
  memory->destroy(state);
  memory->destroy(strength);
  strength = nullptr;
  int nmax_keep = nmax;
  nmax = 0;
  grow_arrays(nmax_keep);
  for (int i = 0; i < nmax; i++) set_arrays(i);
}

/* ---------------------------------------------------------------------- */

int FixDLSMBonds::find_partner(int i, tagint tag) const
{
  for (int m = 0; m < npartner[i]; m++)
    if (partner[i][m] == tag) return m;
  return -1;
}

/* ---------------------------------------------------------------------- */

double FixDLSMBonds::memory_usage()
{
  double bytes = (double) nmax * (sizeof(int) + sizeof(tagint) + sizeof(double));
  bytes += (double) nmax * maxpartner * (sizeof(tagint) + 3 * sizeof(double) + sizeof(signed char));
  if (strength) bytes += (double) nmax * maxpartner * sizeof(double);
  return bytes;
}

/* ---------------------------------------------------------------------- */

void FixDLSMBonds::grow_arrays(int n)
{
  memory->grow(npartner, n, "dlsm/bonds:npartner");
  memory->grow(selftag, n, "dlsm/bonds:selftag");
  memory->grow(erel, n, "dlsm/bonds:erel");
  memory->grow(partner, n, maxpartner, "dlsm/bonds:partner");
  memory->grow(ref, n, 3 * maxpartner, "dlsm/bonds:ref");
  memory->grow(state, n, maxpartner, "dlsm/bonds:state");
  if (heterogeneous) memory->grow(strength, n, maxpartner, "dlsm/bonds:strength");
  nmax = n;
}

/* ---------------------------------------------------------------------- */

void FixDLSMBonds::copy_arrays(int i, int j, int /*delflag*/)
{
  npartner[j] = npartner[i];
  selftag[j] = selftag[i];
  erel[j] = erel[i];
  for (int m = 0; m < npartner[i]; m++) {
    partner[j][m] = partner[i][m];
    ref[j][3 * m] = ref[i][3 * m];
    ref[j][3 * m + 1] = ref[i][3 * m + 1];
    ref[j][3 * m + 2] = ref[i][3 * m + 2];
    state[j][m] = state[i][m];
    if (strength) strength[j][m] = strength[i][m];
  }
}

/* ----------------------------------------------------------------------
   atoms created after the bonds were made start with none
------------------------------------------------------------------------- */

void FixDLSMBonds::set_arrays(int i)
{
  npartner[i] = 0;
  selftag[i] = 0;
  erel[i] = 0.0;
}

/* ---------------------------------------------------------------------- */

int FixDLSMBonds::pack_exchange(int i, double *buf)
{
  int m = 0;
  buf[m++] = npartner[i];
  buf[m++] = ubuf(selftag[i]).d;
  buf[m++] = erel[i];
  for (int n = 0; n < npartner[i]; n++) {
    buf[m++] = ubuf(partner[i][n]).d;
    buf[m++] = ref[i][3 * n];
    buf[m++] = ref[i][3 * n + 1];
    buf[m++] = ref[i][3 * n + 2];
    buf[m++] = state[i][n];
    buf[m++] = strength_of(i, n);
  }
  return m;
}

/* ---------------------------------------------------------------------- */

int FixDLSMBonds::unpack_exchange(int nlocal, double *buf)
{
  int m = 0;
  npartner[nlocal] = static_cast<int>(buf[m++]);
  selftag[nlocal] = (tagint) ubuf(buf[m++]).i;
  erel[nlocal] = buf[m++];
  for (int n = 0; n < npartner[nlocal]; n++) {
    partner[nlocal][n] = (tagint) ubuf(buf[m++]).i;
    ref[nlocal][3 * n] = buf[m++];
    ref[nlocal][3 * n + 1] = buf[m++];
    ref[nlocal][3 * n + 2] = buf[m++];
    state[nlocal][n] = static_cast<signed char>(buf[m++]);
    const double factor = buf[m++];
    if (strength) strength[nlocal][n] = factor;
  }
  return m;
}

/* ---------------------------------------------------------------------- */

void FixDLSMBonds::write_restart(FILE *fp)
{
  if (comm->me == 0) {
    double list[3] = {(double) created, (double) maxpartner, (double) heterogeneous};
    int size = 3 * sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), 3, fp);
  }
}

/* ---------------------------------------------------------------------- */

void FixDLSMBonds::restart(char *buf)
{
  auto list = (double *) buf;
  created = 0;
  set_maxpartner(static_cast<int>(list[1]), static_cast<int>(list[2]));
  created = static_cast<int>(list[0]);
}

/* ---------------------------------------------------------------------- */

int FixDLSMBonds::pack_restart(int i, double *buf)
{
  // buf[0] = the size of this block, so other fixes can skip it; then the exchange layout
  const int m = 1 + pack_exchange(i, buf + 1);
  buf[0] = m;
  return m;
}

/* ---------------------------------------------------------------------- */

void FixDLSMBonds::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  m++;
  double *buf = &extra[nlocal][m];
  unpack_exchange(nlocal, buf);
}

/* ---------------------------------------------------------------------- */

int FixDLSMBonds::size_restart(int i)
{
  return 1 + PER_ATOM + VALUES_PER_BOND * npartner[i];
}

/* ---------------------------------------------------------------------- */

int FixDLSMBonds::maxsize_restart()
{
  return 1 + PER_ATOM + VALUES_PER_BOND * maxpartner;
}
