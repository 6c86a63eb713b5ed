/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   DLSM package: see the package README for authors.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(DLSM/BONDS,FixDLSMBonds);
// clang-format on
#else

#ifndef LMP_FIX_DLSM_BONDS_H
#define LMP_FIX_DLSM_BONDS_H

#include "fix.h"

#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace LAMMPS_NS {

/* ----------------------------------------------------------------------
   Persistent bond store of pair_style dlsm (internal fix, created by the
   pair style). Per owned atom: the number of partners, their tags, the
   reference bond vector (partner minus atom, at bond creation) and the
   state (intact or broken), a strength factor (heterogeneity), plus the
   atom's own tag at bond creation, so that a renumbering of atom IDs is
   detected instead of silently
   re-wiring the bonds. Each bond is stored at both ends. The data
   migrate with the atoms and go to restart files.
------------------------------------------------------------------------- */

class FixDLSMBonds : public Fix {
 public:
  /* JUST_BROKEN: broke in the last force computation. It acts as broken, but the strain
     fit of a set-up force computation (the first of a run, or after read_restart, at the
     step the bond broke) still counts it, as the force computation of that step did: so a
     run resumed at any step recomputes the forces the uninterrupted run had. The next
     step's strain pass turns it into BROKEN. */
  enum { INTACT = 0, BROKEN = 1, JUST_BROKEN = 2 };
  static constexpr const char *ID = "DLSM_BONDS";    // the one instance's fix ID
  static constexpr int VALUES_PER_BOND = 6;          // tag, reference vector (3), state, strength
  static constexpr int PER_ATOM = 3;                 // npartner, selftag, erel

  FixDLSMBonds(class LAMMPS *, int, char **);
  ~FixDLSMBonds() override;
  int setmask() override;

  double memory_usage() override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;

  // per-bond data: one contiguous block per kind with a fixed number of slots per atom,
  // addressed like LAMMPS's 2D arrays (rows[i][m]) but without their array of row pointers
  // (8 bytes per atom and kind)
  template <typename T> struct Rows {
    T *data = nullptr;
    int stride = 0;    // slots per atom
    T *operator[](int i) const { return data + (bigint) i * stride; }
    explicit operator bool() const { return data != nullptr; }
  };

  // the strength factor of a bond from atom position x_i along its reference vector d
  using StrengthFn = std::function<double(const double *xi, const double *d)>;
  // make the bonds (once): every pair of the full list closer than rbond (distance), intact, with
  // strength factors from strength_of (empty: homogeneous); collective
  void make_bonds(const class NeighList *, double rbond, const StrengthFn &strength_of);

  // set the per-atom capacity (all ranks, collective), whether the bonds carry strength
  // factors, and whether their reference vectors are table entries (compact_flag: dirtab is
  // set, by make_direction_table() or from a restart file); only while no bonds exist
  void set_maxpartner(int, int heterogeneous_flag = 0, int compact_flag = 0);
  double strength_of(int i, int m) const { return strength ? strength[i][m] : 1.0; }
  // bond store state
  int created;    // 1 once the bonds of this simulation have been made
  // raised by every change between runs of which bonds exist or are intact (what the pair
  // style keeps derived from them is then stale)
  int version;
  int maxpartner;     // capacity of the per-atom partner lists
  int *npartner;      // # of partners of each owned atom
  tagint *selftag;    // the atom's own tag when its bonds were made (detects renumbering)
  double *erel;       // energy released by the atom's broken bonds (half of each, energy units)
  Rows<tagint> partner;    // partner tags
  Rows<double> ref;        // reference bond vectors, 3 per partner (distance); empty when compact
  // compact storage of a lattice: each bond's reference vector is an entry of a table shared
  // by all ranks (x, y, z, length per entry; an entry's negative is its own entry, so both
  // ends of a bond see exactly opposite vectors); dir holds the entry per partner
  int compact;
  std::vector<double> dirtab;
  Rows<unsigned char> dir;
  static constexpr int MAXDIR = 256;          // entries a code can address
  using DirKey = std::array<long long, 3>;    // a vector's grid point (DIR_GRID rbond)

  // the reference vector of partner m of local atom i, and its length (distance)
  const double *refvec(int i, int m) const
  {
    return compact ? &dirtab[4 * dir[i][m]] : &ref[i][3 * m];
  }
  double reflen(int i, int m) const
  {
    if (compact) return dirtab[4 * dir[i][m] + 3];
    const double *r = &ref[i][3 * m];
    return std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  }
  // compact storage is decided before the bonds are stored, so that the full vectors are
  // never held: add_direction() every reference vector about to be stored (vectors on one
  // grid point of DIR_GRID rbond are one entry), then make_direction_table() (collective)
  // builds dirtab and returns 1 if all ranks together have at most MAXDIR entries; then
  // set_maxpartner(), then set_reference() for each bond
  void add_direction(const double *v, double rbond);
  int make_direction_table();
  void set_reference(int i, int m, const double *v);
  Rows<signed char> state;    // INTACT, BROKEN or JUST_BROKEN
  // surface correction code of each bond (DLSM::surface_code; its springs are scaled by
  // DLSM::surface_factor), set by pair_style dlsm surface mirror; compact storage only
  Rows<unsigned char> surf;
  void set_surface_code(int i, int m, unsigned char code) { surf[i][m] = code; }
  // factor on the ultimate deformations of each bond (heterogeneity); allocated only for a
  // heterogeneous model (empty: every factor is 1)
  Rows<double> strength;
  int heterogeneous;    // 1 if the bonds carry strength factors

  // index of tag in the partner list of local atom i, -1 if absent
  int find_partner(int i, tagint tag) const;

  // the state changes. In a force computation: entry m of owned atom i breaks (BROKEN, or
  // JUST_BROKEN where a strain fit of this step counted it) and the atom's share of the
  // released energy (energy units) is booked; its owned partner j's entry likewise (returns
  // whether it was intact); a JUST_BROKEN entry that no fit counts any more becomes BROKEN
  // (the strain pass)
  void break_entry(int i, int m, signed char s, double erel_share)
  {
    state[i][m] = s;
    erel[i] += erel_share;
  }
  bool break_partner_entry(int j, tagint itag, signed char s, double erel_share)
  {
    signed char &st = state[j][find_partner(j, itag)];
    const bool was_intact = st == INTACT;
    st = s;
    erel[j] += erel_share;
    return was_intact;
  }
  void settle(int i, int m) { state[i][m] = BROKEN; }
  // between runs: settle every JUST_BROKEN entry; break the bonds (lower tag, higher tag) of a
  // sorted list (dlsm_crack)
  void settle_just_broken();
  void cut_pairs(const std::vector<std::pair<tagint, tagint>> &pairs);
  // the restart file the store was read from (for messages)
  std::string restart_file_name() const;

 private:
  int nmax;
  double dirgrid;                                     // grid spacing of the keys (distance)
  std::map<DirKey, std::array<double, 3>> dircand;    // canonical key -> smallest vector on it
  std::map<DirKey, int> dircode;                      // canonical key -> index of its entry pair
  int diroverflow;                                    // more candidates than a table can hold
  DirKey direction_key(double *v, int &flipped) const;
  void set_strides();
  int size_of_block(int npartner) const;
  bool block_valid(const double *) const;
  template <typename T> void grow_rows(Rows<T> &, int, const char *);
  template <typename T> void destroy_rows(Rows<T> &);
  void destroy_all_rows();
};

}    // namespace LAMMPS_NS

#endif
#endif
