/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   DLSM package: see the package README for authors.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(dlsm/damp/omp,FixDLSMDampOMP);
// clang-format on
#else

#ifndef LMP_FIX_DLSM_DAMP_OMP_H
#define LMP_FIX_DLSM_DAMP_OMP_H

#include "fix_dlsm_damp.h"

namespace LAMMPS_NS {

class FixDLSMDampOMP : public FixDLSMDamp {
 public:
  FixDLSMDampOMP(class LAMMPS *lmp, int narg, char **arg) : FixDLSMDamp(lmp, narg, arg) {}
  void post_force(int) override;
};

}    // namespace LAMMPS_NS

#endif
#endif
