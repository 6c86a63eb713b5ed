/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   DLSM package: see the package README for authors.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(dlsm/omp,PairDLSMOMP);
// clang-format on
#else

#ifndef LMP_PAIR_DLSM_OMP_H
#define LMP_PAIR_DLSM_OMP_H

#include "pair_dlsm.h"
#include "thr_omp.h"

#include <vector>

namespace LAMMPS_NS {

class PairDLSMOMP : public PairDLSM, public ThrOMP {
 public:
  PairDLSMOMP(class LAMMPS *);

  void compute(int, int) override;
  double memory_usage() override;

 protected:
  void compute_strain() override;
  bigint cache_atoms() override;
  void tally_bond_thr(int, int, int, double, const double *, const double *, ThrData *) override;
  void tally_energy_sum_thr(double, ThrData *) override;

 private:
  std::vector<std::vector<PartnerBreak>> partner_breaks;    // per thread: this pass's breaks
  std::vector<std::vector<BreakEvent>> thread_events;       // per thread: for fix dlsm/broken
};

}    // namespace LAMMPS_NS

#endif
#endif
