/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   DLSM package: see the package README for authors.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(dlsm/broken,FixDLSMBroken);
// clang-format on
#else

#ifndef LMP_FIX_DLSM_BROKEN_H
#define LMP_FIX_DLSM_BROKEN_H

#include "fix.h"
#include "pair_dlsm.h"

#include <vector>

namespace LAMMPS_NS {

class FixDLSMBroken : public Fix {
 public:
  FixDLSMBroken(class LAMMPS *, int, char **);
  ~FixDLSMBroken() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;
  void min_post_force(int) override;
  double memory_usage() override;

  // the bonds that broke in a force computation of pair_style dlsm (called by it)
  void add(const std::vector<PairDLSM::BreakEvent> &);

  // the values a row can hold, in the order of their keywords
  enum Value { BATOM1, BATOM2, STEP, TIME, X, Y, Z, MODE, EREL, UN, US, NVALUE_KINDS };
  enum Mode { NORMAL = 1, SHEAR = 2 };    // the mode column: the criterion the bond failed by

 private:
  std::vector<int> values;        // the Value of each column
  std::vector<double> pending;    // rows recorded since the last publication
  bigint published_step;          // the step of the last publication (-1: none)
  int nmax;                       // rows allocated for the published ones
  double *vlocal;
  double **alocal;
  void publish();
};

}    // namespace LAMMPS_NS

#endif
#endif
