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

#include <cstdint>

namespace LAMMPS_NS {

class FixDLSMDamp : public Fix {
 public:
  FixDLSMDamp(class LAMMPS *, int, char **);
  ~FixDLSMDamp() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void min_setup(int) override;
  void post_force(int) override;
  void min_post_force(int) override;
  void post_run() override;
  double compute_scalar() override;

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

 protected:
  double chi;     // damping constant, 0 <= chi < 1
  double work;    // energy removed by damping so far (this rank)
  int ilevel_respa;

  /* The directions of the last step's damping, so that a run continued at that step (run N;
     run M, or a restart file written then) damps its set-up forces as the step did, with
     the half-step velocities v(t - dt/2) that are gone by then: per atom the three signs
     as one code (sign_code(); UNKNOWN where none was recorded), the step, and the checksum
     of the velocities at the end of that step (a velocity changed since is a new start). */
  unsigned char *sgn;
  int nmax;
  bigint sign_step;                               // step of the recorded signs, -1 if none
  std::uint64_t vsum_end;                         // velocity_checksum() at the end of that step
  int vsum_valid;                                 // 1 if vsum_end is known
  static constexpr unsigned char UNKNOWN = 27;    // (codes of three signs are 0 .. 26)

  enum Directions { RECORD, STORED };
  // damps the owned atoms [from, to) of the group; returns the power of the damping forces.
  // RECORD: by their velocities, recording the signs; STORED: by the recorded signs (by the
  // velocity where an atom has none); nunknown counts those
  double damp_range(int from, int to, Directions = RECORD, bigint *nunknown = nullptr);
  void add_work(double power);
  void end_post_force(double power);
  std::uint64_t velocity_checksum() const;
  bool continues_last_step();
};

}    // namespace LAMMPS_NS

#endif
#endif
