/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   DLSM package: see the package README for authors.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(dlsm/damp,FixDLSMDamp);
// clang-format on
#else

#ifndef LMP_FIX_DLSM_DAMP_H
#define LMP_FIX_DLSM_DAMP_H

#include "fix.h"

namespace LAMMPS_NS {

class FixDLSMDamp : public Fix {
 public:
  FixDLSMDamp(class LAMMPS *, int, char **);
  int setmask() override;
  void setup(int) override;
  void min_setup(int) override;
  void post_force(int) override;
  void min_post_force(int) override;
  double compute_scalar() override;

 protected:
  double chi;          // damping constant, 0 <= chi < 1
  double work;         // energy removed by damping so far (this rank)
  int ilevel_respa;

  double damp_range(int from, int to);
  void add_work(double power);
};

}    // namespace LAMMPS_NS

#endif
#endif
