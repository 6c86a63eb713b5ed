/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   DLSM package: see the package README for authors.
------------------------------------------------------------------------- */

#ifdef COMMAND_CLASS
// clang-format off
CommandStyle(dlsm_crack,DLSMCrack);
// clang-format on
#else

#ifndef LMP_DLSM_CRACK_H
#define LMP_DLSM_CRACK_H

#include "command.h"

#include <string>
#include <utility>
#include <vector>

namespace LAMMPS_NS {

class DLSMCrack : public Command {
 public:
  DLSMCrack(class LAMMPS *lmp) : Command(lmp) {}
  void command(int, char **) override;

 private:
  std::string shape;        // segment, rect or polygon
  std::vector<double> v;    // its coordinates (box units)
  double nrm[3];            // a polygon's normal (DLSM::polygon_normal)
  void parse(int narg, char **arg);
  void check_shape();
  std::vector<std::pair<tagint, tagint>> crossing_pairs(const class FixDLSMBonds *) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
