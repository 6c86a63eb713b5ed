/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   DLSM package: see the package README for authors.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   The local index of each bond partner of the owned atoms, for the passes
   of pair_style dlsm. The bond store (fix DLSM/BONDS) knows partners by
   tag; atom->map() and closest_image() give their local index, which
   changes only at reneighboring (atoms migrate and are sorted only then)
   or when bonds are changed between runs (the store's version): the
   indices are made then and read by every pass in between.
------------------------------------------------------------------------- */

#ifndef LMP_DLSM_PARTNER_INDEX_H
#define LMP_DLSM_PARTNER_INDEX_H

#include "pointers.h"

#include <climits>
#include <cstdint>

namespace LAMMPS_NS {

class FixDLSMBonds;

class DLSMPartnerIndex : protected Pointers {
 public:
  // an entry's value: the partner's local index; ABSENT where the partner is not on this rank
  // (only a broken bond's partner may be: an intact one is an error); with SKIP_BIT set where
  // the bond joins two owned atoms and is computed from the partner's end (the lower tag)
  static constexpr int ABSENT = -1;
  static constexpr int SKIP_BIT = INT_MIN;    // the sign bit: never part of a local index

  explicit DLSMPartnerIndex(class LAMMPS *);
  ~DLSMPartnerIndex() override;

  // rows for the owned atoms with the store's slots per atom; true if they were made anew
  // (the indices then are to be made again)
  bool grow(const FixDLSMBonds *);
  // whether the indices are those of the current atoms and bonds
  bool current(const FixDLSMBonds *) const;
  void invalidate() { ncalls = -1; }
  // the indices of the owned atoms [from, to); returns the number of intact bonds whose
  // partner is out of reach. Ranges are independent (threads); built() when all are made
  bigint build_range(const FixDLSMBonds *, int from, int to);
  void built(const FixDLSMBonds *);
  // the error for an intact bond whose partner is out of reach: the first such bond (of the
  // lowest atom ID) on all ranks, and why (collective)
  [[noreturn]] void missing_partner_error(const FixDLSMBonds *);

  // the entries of owned atom i (maxpartner slots per atom in one block, no row pointers)
  const int *row(int i) const { return index + (bigint) i * stride; }
  // one past the last entry of owned atom i that a pass computing each bond once uses (not
  // SKIP_BIT); the partners are stored by decreasing tag, so without ghost partners this is
  // about half of npartner
  int end(int i, int npartner) const { return nend[i] == NEND_ALL ? npartner : nend[i]; }
  int capacity() const { return nrows; }    // rows made: owned atoms, with headroom
  double memory_usage() const;

 private:
  static constexpr int NEND_ALL = UINT16_MAX;    // (beyond 2 bytes) use all the partners
  int *index;
  std::uint16_t *nend;
  int nrows;        // rows (owned atoms, with headroom)
  int stride;       // slots per row: the store's maxpartner when they were made
  bigint ncalls;    // neighbor->ncalls when the indices were made (-1: to be made)
  int version;      // the store's version then
  int *row_to_build(int i) { return index + (bigint) i * stride; }
};

}    // namespace LAMMPS_NS

#endif
