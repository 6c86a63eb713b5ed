/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   DLSM package: see the package README for authors.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   pair_style dlsm surface mirror, at set-up: the code of each bond from
   the bond directions its two ends have (DLSM::surface_code; its springs
   are scaled by DLSM::surface_factor in the force pass), with the loaded
   faces of surface/exclude filled by the body's mirror image.
------------------------------------------------------------------------- */

#include "pair_dlsm.h"

#include "atom.h"
#include "comm.h"
#include "dlsm_physics.h"
#include "domain.h"
#include "error.h"
#include "fix_dlsm_bonds.h"

#include <algorithm>
#include <cstdint>

using namespace LAMMPS_NS;

static constexpr int ABSENT = DLSMPartnerIndex::ABSENT;
static constexpr int SKIP_BIT = DLSMPartnerIndex::SKIP_BIT;
// relative distance at which a vector is an entry of the direction table
static constexpr double DIR_MATCH = 1.0e-6;

bool PairDLSM::excluded(int i) const
{
  return (atom->mask[i] & exclude_bit) != 0;
}

/* ----------------------------------------------------------------------
   surface mirror: the code of each bond of the owned atoms from which bond directions its two
   ends have (DLSM::surface_code). Every entry counts, intact or broken: the correction is
   that of the model as its bonds were made, so bonds broken later (and cracks cut by
   dlsm_crack) leave it as it is. Needs the compact storage (a lattice's few directions).
------------------------------------------------------------------------- */

void PairDLSM::surface_codes()
{
  if (!bonds->compact)
    error->all(FLERR,
               "Pair style dlsm: surface mirror needs a lattice packing, whose bonds have "
               "at most {} directions; these bonds have more (an irregular or perturbed packing)",
               FixDLSMBonds::MAXDIR);
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const int *npartner = bonds->npartner;
  auto has = [&](int i, int code) {
    return (dirmask[DIRWORDS * i + code / 32] >> (code % 32)) & 1U;
  };
  dirmask.assign((size_t) DIRWORDS * nall, 0U);
  for (int i = 0; i < nlocal; i++)
    for (int m = 0; m < npartner[i]; m++) {
      const int code = bonds->dir[i][m];
      dirmask[DIRWORDS * i + code / 32] |= 1U << (code % 32);
    }
  if (exclude_bit) loaded_face_images();
  comm_what = COMM_DIRMASK;
  comm->forward_comm(this);
  comm_what = COMM_STRAIN;

  // a particle with all the lattice's bonds has the opposite of each (entry 2c+1 is the
  // negative of 2c): else the packing is not a lattice whose sites are centres of symmetry
  int asymmetric = 0, inside = 0;
  for (int i = 0; i < nlocal; i++) {
    const int *jl = partners.row(i);
    if (excluded(i) && npartner[i] == nbond_lattice) inside = 1;
    for (int m = 0; m < npartner[i]; m++) {
      const int code = bonds->dir[i][m];
      int j = jl[m];
      if (j != ABSENT) j &= ~SKIP_BIT;
      if (npartner[i] == nbond_lattice && !has(i, code ^ 1)) asymmetric = 1;
      // a partner on no rank (its bond is broken and never computed) keeps its own weight out
      const bool xj = j != ABSENT && excluded(j);
      const int hi = DLSM::end_weight(has(i, code ^ 1), excluded(i), xj);
      const int hj = (j == ABSENT) ? 2 : DLSM::end_weight(has(j, code), xj, excluded(i));
      bonds->set_surface_code(i, m, DLSM::surface_code(hi, hj));
    }
  }
  int any[2] = {asymmetric, inside}, all[2] = {0, 0};
  MPI_Allreduce(any, all, 2, MPI_INT, MPI_MAX, world);
  if (all[1])
    error->all(FLERR,
               "Pair style dlsm: surface/exclude group {} holds a particle with all {} "
               "bonds, inside the body: the group is for the particles of loaded faces",
               par.surface_exclude, nbond_lattice);
  if (all[0])
    error->all(FLERR,
               "Pair style dlsm: surface mirror needs a lattice whose sites are centres of "
               "symmetry (sc, fcc, bcc, hex); a particle with all {} bonds lacks the opposite of "
               "one",
               nbond_lattice);
  dirmask.clear();
  dirmask.shrink_to_fit();
}

/* ----------------------------------------------------------------------
   surface/exclude: a particle of a loaded face has the directions of the lattice filled with
   the body's mirror image in the face (DLSM::face_normal from its bonds to the group's other
   particles, DLSM::reflect): its present directions and their images go to its dirmask;
   where its face has no plane, all directions (its bonds are then left uncorrected)
------------------------------------------------------------------------- */

void PairDLSM::loaded_face_images()
{
  const int nlocal = atom->nlocal;
  const int *npartner = bonds->npartner;
  auto vec = [&](int code) {
    return DLSM::Vec3(&bonds->dirtab[4 * code]);
  };
  const int ncode = bonds->dirtab.size() / 4;
  for (int i = 0; i < nlocal; i++) {
    if (!excluded(i)) continue;
    const int *jl = partners.row(i);
    DLSM::Mat3 snn = DLSM::Mat3::Zero();
    for (int m = 0; m < npartner[i]; m++) {
      const int j = jl[m];
      if (j == ABSENT || !excluded(j & ~SKIP_BIT)) continue;
      const DLSM::Vec3 n = vec(bonds->dir[i][m]).normalized();
      snn += n * n.transpose();
    }
    DLSM::Vec3 normal;
    std::uint32_t *bits = &dirmask[(size_t) DIRWORDS * i];
    if (!DLSM::face_normal(snn, domain->dimension, normal)) {
      std::fill_n(bits, DIRWORDS, ~0U);
      continue;
    }
    for (int m = 0; m < npartner[i]; m++) {
      const DLSM::Vec3 v = vec(bonds->dir[i][m]);
      const DLSM::Vec3 image = DLSM::reflect(v, normal);
      for (int c = 0; c < ncode; c++)
        if ((vec(c) - image).norm() < DIR_MATCH * v.norm()) bits[c / 32] |= 1U << (c % 32);
    }
  }
}
