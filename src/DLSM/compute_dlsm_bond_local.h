/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   DLSM package: see the package README for authors.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(dlsm/bond/local,ComputeDLSMBondLocal);
// clang-format on
#else

#ifndef LMP_COMPUTE_DLSM_BOND_LOCAL_H
#define LMP_COMPUTE_DLSM_BOND_LOCAL_H

#include "compute.h"
#include "pair_dlsm.h"

#include <vector>

namespace LAMMPS_NS {

class ComputeDLSMBondLocal : public Compute {
 public:
  ComputeDLSMBondLocal(class LAMMPS *, int, char **);
  ~ComputeDLSMBondLocal() override;
  void init() override;
  void compute_local() override;
  double memory_usage() override;

  // the values a row can hold, in the order of their keywords (KEYWORDS)
  enum Value {
    BATOM1,
    BATOM2,
    STATE,
    DIST,
    DX,
    DY,
    DZ,
    DX0,
    DY0,
    DZ0,
    L0,
    UN,
    US,
    UNMAX,
    USMAX,
    STRENGTH,
    ENGPOT,
    NVALUE_KINDS
  };
  // which bonds are listed
  enum Which { ALL, INTACT, BROKEN };

 private:
  std::vector<int> values;    // the Value of each column
  Which which;
  int nmax;    // rows allocated
  double *vlocal;
  double **alocal;
  class PairDLSM *pair;
  class FixDLSMBonds *bonds;
  int count_or_fill(bool fill);
  void fill_row(double *, int i, int m, const PairDLSM::BondReport &);
  void reallocate(int n);
};

}    // namespace LAMMPS_NS

#endif
#endif
