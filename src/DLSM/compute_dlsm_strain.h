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
ComputeStyle(dlsm/strain/atom,ComputeDLSMStrain);
ComputeStyle(dlsm/strain,ComputeDLSMStrain);
// clang-format on
#else

#ifndef LMP_COMPUTE_DLSM_STRAIN_H
#define LMP_COMPUTE_DLSM_STRAIN_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeDLSMStrain : public Compute {
 public:
  ComputeDLSMStrain(class LAMMPS *, int, char **);
  ~ComputeDLSMStrain() override;
  void init() override;
  void compute_peratom() override;
  double memory_usage() override;

 private:
  int nmax;
  double **strain;
  class PairDLSM *pair;
};

}    // namespace LAMMPS_NS

#endif
#endif
