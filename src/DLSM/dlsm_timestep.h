/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   DLSM package: see the package README for authors.
------------------------------------------------------------------------- */

#ifndef LMP_DLSM_TIMESTEP_H
#define LMP_DLSM_TIMESTEP_H

#include "lmptype.h"

#include <cstdint>
#include <functional>

namespace LAMMPS_NS {

class LAMMPS;
class DLSMParams;
class FixDLSMBonds;

namespace DLSMTimestep {

  // the time step of a model whose highest frequency is zero (no springs act)
  static constexpr double UNLIMITED = 1.0e300;

  /* critical time step 2 / omega_max of velocity Verlet (time): omega_max^2, the largest
     eigenvalue of M^-1 K, by power iteration with K u = -(f(x0 + u) - f(x0)) under
     displacements of at most 1e-6 dsize (distance). compute_forces() adds the forces at the
     current positions to atom->f (zeroed and the ghosts' positions sent before each call);
     kmax is the stiffest spring (force/distance), which tells which f(x0) is negligible.
     Positions and forces are as they were on return. Collective.                        */
  double measure(LAMMPS *, const std::function<void()> &compute_forces, double dsize, double kmax);

  /* checksum of what the critical time step depends on (the spring constants, the surface
     correction, the shear force's form, masses, each atom's type, per-atom mass and
     exclusion from the surface correction by exclude_bit), on any order and rank count.
     Collective.                                                                        */
  std::uint64_t signature(LAMMPS *, const DLSMParams &, int strain_needed, int exclude_bit);

  /* the largest sum over one particle's bonds of their spring factors (the number of bonds
     without the surface correction, mirror): the Gershgorin bound's sum. Collective.     */
  double max_spring_sum(LAMMPS *, const FixDLSMBonds *, bool mirror);

}    // namespace DLSMTimestep
}    // namespace LAMMPS_NS

#endif
