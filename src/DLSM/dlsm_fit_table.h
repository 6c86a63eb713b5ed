/* -*- c++ -*- ----------------------------------------------------------
   DLSM package for LAMMPS: the distinct lattice spring model.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   The kept reference parts A^-1 of the particles' strain fits, shared:
   A = sum dX (x) dX depends only on the reference vectors of a particle's
   intact bonds, so on a lattice almost all particles have the same A
   (bulk, each kind of face, edge and corner, each pattern of broken bonds).
   Each distinct A is inverted once and stored once; a particle keeps the
   index of its entry (4 bytes instead of the 48 of its own A^-1). Entries
   are equal only for bitwise equal A and bond count, so every particle gets
   exactly the inverse DLSM::invert_fit_matrix() gives for its own A.
   No LAMMPS: unit-tested on its own.
------------------------------------------------------------------------- */

#ifndef LMP_DLSM_FIT_TABLE_H
#define LMP_DLSM_FIT_TABLE_H

#include "dlsm_physics.h"

#include <array>
#include <cstdint>
#include <cstring>
#include <unordered_map>
#include <vector>

namespace DLSM {

class FitTable {
 public:
  static constexpr int SINGULAR = -2;    // find_or_add() of an A that does not span the space

  // the entry of the fit matrix A (Voigt order) of nbond bonds in dim dimensions: an index
  // >= 0, made (A inverted) if there is none yet, or SINGULAR
  int find_or_add(const double *A, int nbond, int dim)
  {
    Key key;
    std::memcpy(key.data(), A, sizeof(double) * NVOIGT);
    key[NVOIGT] = static_cast<std::uint64_t>(nbond) | (static_cast<std::uint64_t>(dim) << 32);
    // neighbouring particles of a lattice mostly share A: try the previous one first
    if (lastid != NONE && key == last) return lastid;
    auto it = index.find(key);
    int id;
    if (it != index.end())
      id = it->second;
    else {
      double Ainv[NVOIGT];
      if (invert_fit_matrix(A, nbond, dim, Ainv)) {
        id = static_cast<int>(inv.size() / NVOIGT);
        inv.insert(inv.end(), Ainv, Ainv + NVOIGT);
        nbonds.push_back(nbond);
      } else
        id = SINGULAR;
      index.emplace(key, id);
    }
    last = key;
    lastid = id;
    return id;
  }
  // A^-1 of an entry (Voigt order); valid until the next find_or_add() or clear()
  const double *inverse(int id) const { return &inv[static_cast<size_t>(NVOIGT) * id]; }
  // the number of bonds of an entry's fit
  int nbond(int id) const { return nbonds[id]; }
  int size() const { return static_cast<int>(inv.size() / NVOIGT); }
  void clear()
  {
    index.clear();
    inv.clear();
    nbonds.clear();
    lastid = NONE;
  }
  // bytes held (the hash map estimated per node)
  double memory_usage() const
  {
    return inv.capacity() * sizeof(double) + nbonds.capacity() * sizeof(int) +
        index.size() * (sizeof(Key) + sizeof(int) + 2 * sizeof(void *)) +
        index.bucket_count() * sizeof(void *);
  }

 private:
  static constexpr int NONE = -1;
  using Key = std::array<std::uint64_t, NVOIGT + 1>;    // A's bits, then nbond and dim
  struct Hash {
    size_t operator()(const Key &k) const
    {
      std::uint64_t h = 1469598103934665603ULL;    // FNV-1a over the words
      for (std::uint64_t w : k) h = (h ^ w) * 1099511628211ULL;
      return static_cast<size_t>(h ^ (h >> 29));
    }
  };
  std::unordered_map<Key, int, Hash> index;
  std::vector<double> inv;    // NVOIGT per entry
  std::vector<int> nbonds;    // per entry
  Key last{};
  int lastid = NONE;
};

}    // namespace DLSM

#endif
