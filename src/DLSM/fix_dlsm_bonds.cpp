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
#include "dlsm_checksum.h"
#include "dlsm_comm.h"
#include "dlsm_physics.h"
#include "error.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair_dlsm.h"

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <functional>
#include <map>
#include <utility>
#include <vector>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ---------------------------------------------------------------------- */

FixDLSMBonds::FixDLSMBonds(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), created(0), version(0), maxpartner(1), npartner(nullptr), selftag(nullptr),
    erel(nullptr), heterogeneous(0), compact(0), nmax(0), dirgrid(0.0), diroverflow(0)
{
  if (narg != 3) error->all(FLERR, "Illegal fix {} command: takes no arguments", style);

  restart_global = 1;
  restart_peratom = 1;
  create_attribute = 1;
  stores_ids = 1;
  maxexchange_dynamic = 1;
  maxexchange = PER_ATOM + VALUES_PER_BOND * maxpartner;
  set_strides();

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
  destroy_all_rows();
}

/* ---------------------------------------------------------------------- */

// slots per atom of the per-bond arrays, from maxpartner
void FixDLSMBonds::set_strides()
{
  partner.stride = dir.stride = state.stride = strength.stride = surf.stride = maxpartner;
  ref.stride = 3 * maxpartner;
}

template <typename T> void FixDLSMBonds::grow_rows(Rows<T> &rows, int n, const char *name)
{
  rows.data = (T *) memory->srealloc(rows.data, sizeof(T) * (bigint) n * rows.stride, name);
}

template <typename T> void FixDLSMBonds::destroy_rows(Rows<T> &rows)
{
  memory->sfree(rows.data);
  rows.data = nullptr;
}

// every per-bond array
void FixDLSMBonds::destroy_all_rows()
{
  destroy_rows(partner);
  destroy_rows(ref);
  destroy_rows(dir);
  destroy_rows(state);
  destroy_rows(strength);
  destroy_rows(surf);
}

/* ---------------------------------------------------------------------- */

int FixDLSMBonds::setmask()
{
  return 0;
}

/* ---------------------------------------------------------------------- */

void FixDLSMBonds::set_maxpartner(int n, int heterogeneous_flag, int compact_flag)
{
  if (created) error->all(FLERR, "Fix {} cannot change its capacity once bonds exist", style);
  maxpartner = MAX(n, 1);
  heterogeneous = heterogeneous_flag;
  compact = compact_flag;
  if (!compact) dirtab.clear();
  maxexchange = PER_ATOM + VALUES_PER_BOND * maxpartner;
  destroy_all_rows();
  set_strides();
  int nmax_keep = nmax;
  nmax = 0;
  grow_arrays(nmax_keep);
  for (int i = 0; i < nmax; i++) set_arrays(i);
}

/* ----------------------------------------------------------------------
   the bonds of the owned atoms from a full neighbor list: every pair closer
   than rbond, at its reference vector, intact, with the strength factor
   strength_of(x_i, d) (none: homogeneous). Once, collective
------------------------------------------------------------------------- */

void FixDLSMBonds::make_bonds(const NeighList *list, double rbond, const StrengthFn &strength_of)
{
  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  double **x = atom->x;
  tagint *tag = atom->tag;
  const double rbsq = rbond * rbond;
  auto bonded = [&](int i, int j, double *d) {
    for (int k = 0; k < 3; k++) d[k] = x[j][k] - x[i][k];
    return d[0] * d[0] + d[1] * d[1] + d[2] * d[2] < rbsq;
  };
  double d[3];

  // pass 1: capacity, and the distinct reference vectors

  int nlocal_max = 0;
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    int n = 0;
    for (int jj = 0; jj < numneigh[i]; jj++) {
      if (!bonded(i, firstneigh[i][jj] & NEIGHMASK, d)) continue;
      add_direction(d, rbond);
      n++;
    }
    nlocal_max = MAX(nlocal_max, n);
  }
  int maxp = 0;
  MPI_Allreduce(&nlocal_max, &maxp, 1, MPI_INT, MPI_MAX, world);
  if (maxp == 0)
    error->all(FLERR, "Pair style dlsm: rbond = {} creates no bonds (lattice spacing larger?)",
               rbond);
  // a lattice's few distinct reference vectors are stored once, as a table (collective)
  const int compact_flag = make_direction_table();
  set_maxpartner(maxp, strength_of ? 1 : 0, compact_flag);

  // pass 2: store partner tags and reference vectors, in decreasing order of the partner's
  // tag: the bonds computed from this end (to a larger tag: PairDLSM::cache_range) come first,
  // so that the force pass of an atom without ghost partners stops after them (nend)

  std::vector<std::pair<tagint, int>> bonds_of_i;
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    int n = 0;
    bonds_of_i.clear();
    for (int jj = 0; jj < numneigh[i]; jj++) {
      const int j = firstneigh[i][jj] & NEIGHMASK;
      if (bonded(i, j, d)) bonds_of_i.emplace_back(tag[j], j);
    }
    std::sort(bonds_of_i.begin(), bonds_of_i.end(), std::greater<>());
    for (const auto &b : bonds_of_i) {
      const int j = b.second;
      bonded(i, j, d);    // (sets d, the bond vector, again)
      if (find_partner(i, tag[j]) >= 0)
        error->one(FLERR,
                   "Pair style dlsm: atom {} sees two images of atom {} within rbond; the periodic "
                   "box must be longer than 2 rbond",
                   tag[i], tag[j]);
      partner[i][n] = tag[j];
      set_reference(i, n, d);
      state[i][n] = INTACT;
      if (strength) strength[i][n] = strength_of(x[i], d);
      npartner[i] = ++n;
    }
    selftag[i] = tag[i];
  }
  created = 1;
}

/* ----------------------------------------------------------------------
   the table of a lattice's distinct reference vectors. Vectors on one grid
   point of spacing DIR_GRID rbond are one entry; the entry of a grid point
   is the smallest (lexicographic) vector on it over all ranks, with its exact
   negative for the opposite point, so the table is the same on any number
   of ranks and both ends of a bond see exactly opposite vectors.
------------------------------------------------------------------------- */

FixDLSMBonds::DirKey FixDLSMBonds::direction_key(double *v, int &flipped) const
{
  DirKey k = {std::llround(v[0] / dirgrid), std::llround(v[1] / dirgrid),
              std::llround(v[2] / dirgrid)};
  // canonical orientation: the first non-zero grid coordinate positive
  flipped = 0;
  for (int d = 0; d < 3; d++) {
    if (k[d] == 0) continue;
    if (k[d] < 0) {
      flipped = 1;
      for (int e = 0; e < 3; e++) k[e] = -k[e], v[e] = -v[e];
    }
    break;
  }
  return k;
}

// the entry of a grid point: the smallest (lexicographic) vector seen on it
static void keep_smallest(std::map<FixDLSMBonds::DirKey, std::array<double, 3>> &entries,
                          const FixDLSMBonds::DirKey &key, const std::array<double, 3> &v)
{
  auto it = entries.find(key);
  if (it == entries.end())
    entries.emplace(key, v);
  else if (v < it->second)
    it->second = v;
}

void FixDLSMBonds::add_direction(const double *v, double rbond)
{
  static constexpr double DIR_GRID = 1.0e-9;
  dirgrid = DIR_GRID * rbond;
  if (diroverflow) return;
  double w[3] = {v[0], v[1], v[2]};
  int flipped;
  const DirKey k = direction_key(w, flipped);    // (flips w to the canonical orientation)
  keep_smallest(dircand, k, {w[0], w[1], w[2]});
  if (2 * dircand.size() > (size_t) MAXDIR) diroverflow = 1;
}

int FixDLSMBonds::make_direction_table()
{
  dirtab.clear();
  dircode.clear();
  int anyoverflow = 0;
  MPI_Allreduce(&diroverflow, &anyoverflow, 1, MPI_INT, MPI_MAX, world);
  // every rank's entries to every rank: 6 values each (key, vector)
  std::vector<double> send;
  if (!anyoverflow)
    for (const auto &e : dircand) {
      for (int d = 0; d < 3; d++) send.push_back((double) e.first[d]);
      for (int d = 0; d < 3; d++) send.push_back(e.second[d]);
    }
  dircand.clear();
  diroverflow = 0;
  if (anyoverflow) return 0;
  const std::vector<double> all = DLSM::all_gather(send, MPI_DOUBLE, world);
  std::map<DirKey, std::array<double, 3>> table;
  for (size_t k = 0; k < all.size(); k += 6) {
    const DirKey key = {std::llround(all[k]), std::llround(all[k + 1]), std::llround(all[k + 2])};
    keep_smallest(table, key, {all[k + 3], all[k + 4], all[k + 5]});
  }
  if (2 * table.size() > (size_t) MAXDIR) return 0;
  // entries 2c (canonical) and 2c+1 (its negative)
  for (const auto &e : table) {
    dircode[e.first] = dirtab.size() / 8;
    const auto &v = e.second;
    const double len = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    dirtab.insert(dirtab.end(), {v[0], v[1], v[2], len, -v[0], -v[1], -v[2], len});
  }
  return 1;
}

void FixDLSMBonds::set_reference(int i, int m, const double *v)
{
  if (!compact) {
    for (int k = 0; k < 3; k++) ref[i][3 * m + k] = v[k];
    return;
  }
  double w[3] = {v[0], v[1], v[2]};
  int flipped;
  const DirKey k = direction_key(w, flipped);
  auto it = dircode.find(k);
  if (it == dircode.end())
    error->one(FLERR, "Fix {}: a bond vector is missing from the direction table",
               style);    // internal
  dir[i][m] = 2 * it->second + flipped;
  surf[i][m] = DLSM::SURFACE_UNCORRECTED;    // (until pair_style dlsm sets it)
}

/* ---------------------------------------------------------------------- */

int FixDLSMBonds::find_partner(int i, tagint tag) const
{
  for (int m = 0; m < npartner[i]; m++)
    if (partner[i][m] == tag) return m;
  return -1;
}

/* ----------------------------------------------------------------------
   state changes made between runs
------------------------------------------------------------------------- */

// every bond broken at the last force computation is now broken for good (a model without the
// strain pass, which does it otherwise)
void FixDLSMBonds::settle_just_broken()
{
  for (int i = 0; i < atom->nlocal; i++)
    for (int m = 0; m < npartner[i]; m++)
      if (state[i][m] == JUST_BROKEN) state[i][m] = BROKEN;
}

// the bonds (lower tag, higher tag) in pairs (sorted, on every rank) break at the ends owned
// here; a new version
void FixDLSMBonds::cut_pairs(const std::vector<std::pair<tagint, tagint>> &pairs)
{
  const tagint *tag = atom->tag;
  for (int i = 0; i < atom->nlocal; i++)
    for (int m = 0; m < npartner[i]; m++) {
      const std::pair<tagint, tagint> key(MIN(tag[i], partner[i][m]), MAX(tag[i], partner[i][m]));
      if (std::binary_search(pairs.begin(), pairs.end(), key)) state[i][m] = BROKEN;
    }
  version++;
}

/* ---------------------------------------------------------------------- */

double FixDLSMBonds::memory_usage()
{
  double bytes = (double) nmax * (sizeof(int) + sizeof(tagint) + sizeof(double));
  bytes += (double) nmax * maxpartner * (sizeof(tagint) + sizeof(signed char));
  bytes += (double) nmax * maxpartner * (compact ? 2 * sizeof(unsigned char) : 3 * sizeof(double));
  if (strength) bytes += (double) nmax * maxpartner * sizeof(double);
  return bytes;
}

/* ---------------------------------------------------------------------- */

void FixDLSMBonds::grow_arrays(int n)
{
  memory->grow(npartner, n, "dlsm/bonds:npartner");
  memory->grow(selftag, n, "dlsm/bonds:selftag");
  memory->grow(erel, n, "dlsm/bonds:erel");
  grow_rows(partner, n, "dlsm/bonds:partner");
  if (compact) {
    grow_rows(dir, n, "dlsm/bonds:dir");
    grow_rows(surf, n, "dlsm/bonds:surf");
  } else
    grow_rows(ref, n, "dlsm/bonds:ref");
  grow_rows(state, n, "dlsm/bonds:state");
  if (heterogeneous) grow_rows(strength, n, "dlsm/bonds:strength");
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
    if (compact) {
      dir[j][m] = dir[i][m];
      surf[j][m] = surf[i][m];
    } else {
      ref[j][3 * m] = ref[i][3 * m];
      ref[j][3 * m + 1] = ref[i][3 * m + 1];
      ref[j][3 * m + 2] = ref[i][3 * m + 2];
    }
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
    // compact: the table entry, the surface code, an unused slot (one layout for both)
    buf[m++] = compact ? dir[i][n] : ref[i][3 * n];
    buf[m++] = compact ? surf[i][n] : ref[i][3 * n + 1];
    buf[m++] = compact ? 0.0 : ref[i][3 * n + 2];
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
    if (compact) {
      dir[nlocal][n] = static_cast<unsigned char>(buf[m]);
      surf[nlocal][n] = static_cast<unsigned char>(buf[m + 1]);
      m += 3;
    } else {
      ref[nlocal][3 * n] = buf[m++];
      ref[nlocal][3 * n + 1] = buf[m++];
      ref[nlocal][3 * n + 2] = buf[m++];
    }
    state[nlocal][n] = static_cast<signed char>(buf[m++]);
    const double factor = buf[m++];
    if (strength) strength[nlocal][n] = factor;
  }
  return m;
}

/* ----------------------------------------------------------------------
   restart data, checked when read: a format tag, then each record (the
   global one, one per atom) ends with its checksum (DLSM::fnv1a over its
   values), and every value is checked against what the store can hold, so
   a corrupted file stops with an error instead of a crash or a quiet change
------------------------------------------------------------------------- */

// global record: format tag, created, maxpartner, heterogeneous, compact, table entries, the
// table (MAXDIR entries of 4 values, unused ones zero: a fixed size, so that no count read
// from the file decides how far it is read), checksum
static constexpr double RESTART_FORMAT = 20261216.0;    // the format's date
static constexpr int GLOBAL_HEAD = 6;
static constexpr int GLOBAL_SIZE = GLOBAL_HEAD + 4 * FixDLSMBonds::MAXDIR + 1;

void FixDLSMBonds::write_restart(FILE *fp)
{
  if (comm->me == 0) {
    std::vector<double> list(GLOBAL_SIZE, 0.0);
    const double head[GLOBAL_HEAD] = {RESTART_FORMAT,      (double) created,
                                      (double) maxpartner, (double) heterogeneous,
                                      (double) compact,    (double) (dirtab.size() / 4)};
    std::copy(head, head + GLOBAL_HEAD, list.begin());
    std::copy(dirtab.begin(), dirtab.end(), list.begin() + GLOBAL_HEAD);
    DLSM::seal(list.data(), GLOBAL_SIZE);
    int size = GLOBAL_SIZE * sizeof(double);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list.data(), sizeof(double), list.size(), fp);
  }
}

/* ---------------------------------------------------------------------- */

// a value of a restart record that must be an integer in [lo, hi]
static bool integer_in(double v, double lo, double hi)
{
  return v >= lo && v <= hi && v == std::floor(v);
}

void FixDLSMBonds::restart(char *buf)
{
  auto list = (double *) buf;
  if (list[0] != RESTART_FORMAT)
    error->all(FLERR,
               "Fix {}: the restart file {} holds no bond store of format {:.0f} (corrupted, "
               "or written by another version of the DLSM package)",
               style, restart_file_name(), RESTART_FORMAT);
  if (!DLSM::sealed(list, GLOBAL_SIZE))
    error->all(FLERR,
               "Fix {}: the global bond data in restart file {} fail their checksum (the "
               "file is corrupted)",
               style, restart_file_name());
  const int ntab = static_cast<int>(list[5]);
  if (!(integer_in(list[1], 0, 1) && integer_in(list[2], 1, INT_MAX / (VALUES_PER_BOND + 1)) &&
        integer_in(list[3], 0, 1) && integer_in(list[4], 0, 1) && integer_in(list[5], 0, MAXDIR)))
    error->all(FLERR, "Fix {}: invalid global bond data in restart file {}", style,
               restart_file_name());
  created = 0;
  const int compact_flag = static_cast<int>(list[4]);
  if (compact_flag) dirtab.assign(list + GLOBAL_HEAD, list + GLOBAL_HEAD + 4 * ntab);
  set_maxpartner(static_cast<int>(list[2]), static_cast<int>(list[3]), compact_flag);
  created = static_cast<int>(list[1]);
}

/* ---------------------------------------------------------------------- */

int FixDLSMBonds::pack_restart(int i, double *buf)
{
  // buf[0] = the size of this block, so other fixes can skip it; then the exchange layout,
  // then the checksum of all before it
  const int m = 1 + pack_exchange(i, buf + 1) + 1;
  buf[0] = m;
  DLSM::seal(buf, m);
  return m;
}

/* ---------------------------------------------------------------------- */

void FixDLSMBonds::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  const int ncol = atom->nextra_store;
  const tagint itag = atom->tag[nlocal];
  auto corrupted = [&](const char *what) {
    error->one(FLERR, "Fix {}: bond data of atom {} in restart file {} {} (the file is corrupted)",
               style, itag, restart_file_name(), what);
  };
  int m = 0;
  for (int i = 0; i < nth; i++) {
    if (!integer_in(extra[nlocal][m], 1, ncol - m)) corrupted("cannot be found");
    m += static_cast<int>(extra[nlocal][m]);
  }
  if (m >= ncol) corrupted("cannot be found");
  double *buf = &extra[nlocal][m];
  // the block's size and partner count first, so nothing is read beyond the block
  if (!(integer_in(buf[0], 1 + PER_ATOM + 1, MIN(ncol - m, maxsize_restart())) &&
        buf[0] == size_of_block(static_cast<int>(buf[1]))))
    corrupted("have an invalid size");
  const int size = static_cast<int>(buf[0]);
  if (!DLSM::sealed(buf, size)) corrupted("fail their checksum");
  if (!block_valid(buf + 1)) corrupted("hold an impossible value");
  unpack_exchange(nlocal, buf + 1);
}

// the restart block of an atom with n partners, if 0 <= n <= maxpartner, else -1
int FixDLSMBonds::size_of_block(int n) const
{
  return (n >= 0 && n <= maxpartner) ? 1 + PER_ATOM + VALUES_PER_BOND * n + 1 : -1;
}

// an atom's data in the exchange layout (pack_exchange) as read: values the store can hold
// and the model can make
bool FixDLSMBonds::block_valid(const double *b) const
{
  const int n = static_cast<int>(b[0]);
  const tagint self = (tagint) ubuf(b[1]).i;
  if (!(std::isfinite(b[2]) && b[2] >= 0.0)) return false;    // released energy
  for (int k = 0; k < n; k++) {
    const double *v = b + PER_ATOM + VALUES_PER_BOND * k;
    const tagint ptag = (tagint) ubuf(v[0]).i;
    if (ptag < 1 || ptag > atom->map_tag_max || ptag == self) return false;
    if (compact) {
      if (!integer_in(v[1], 0, dirtab.size() / 4 - 1.0) ||
          !integer_in(v[2], 0, DLSM::NSURFACE_CODES - 1) || v[3] != 0.0)
        return false;
    } else if (!(std::isfinite(v[1]) && std::isfinite(v[2]) && std::isfinite(v[3]) &&
                 v[1] * v[1] + v[2] * v[2] + v[3] * v[3] > 0.0))
      return false;
    if (!(v[4] == INTACT || v[4] == BROKEN || v[4] == JUST_BROKEN)) return false;
    if (!(std::isfinite(v[5]) && v[5] > 0.0 && (heterogeneous || v[5] == 1.0))) return false;
  }
  return true;
}

/* ---------------------------------------------------------------------- */

int FixDLSMBonds::size_restart(int i)
{
  return size_of_block(npartner[i]);
}

/* ---------------------------------------------------------------------- */

int FixDLSMBonds::maxsize_restart()
{
  return size_of_block(maxpartner);
}

/* ----------------------------------------------------------------------
   the restart file the data came from, for messages: pair_style dlsm
   records it when it reads its own part of the file
------------------------------------------------------------------------- */

std::string FixDLSMBonds::restart_file_name() const
{
  return PairDLSM::restart_file_of(lmp);
}
