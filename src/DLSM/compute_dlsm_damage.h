/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   DLSM package: see the package README for authors.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
// LAMMPS's name for a per-atom compute, and the name it had before 2026-12-22
ComputeStyle(dlsm/damage/atom,ComputeDLSMDamage);
ComputeStyle(dlsm/damage,ComputeDLSMDamage);
// clang-format on
#else

#ifndef LMP_COMPUTE_DLSM_DAMAGE_H
#define LMP_COMPUTE_DLSM_DAMAGE_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeDLSMDamage : public Compute {
 public:
  ComputeDLSMDamage(class LAMMPS *, int, char **);
  ~ComputeDLSMDamage() override;
  void init() override;
  void compute_peratom() override;
  double memory_usage() override;

 private:
  int nmax;
  double *damage;
  class FixDLSMBonds *fix;
};

}    // namespace LAMMPS_NS

#endif
#endif
