/* -*- c++ -*- ----------------------------------------------------------
   DLSM package for LAMMPS: the distinct lattice spring model.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

#ifndef LMP_DLSM_COMM_H
#define LMP_DLSM_COMM_H

#include <mpi.h>

#include <vector>

namespace DLSM {

// every rank's values, in rank order, on every rank (MPI_Allgatherv; collective)
template <typename T>
std::vector<T> all_gather(const std::vector<T> &mine, MPI_Datatype type, MPI_Comm world)
{
  int nprocs = 1;
  MPI_Comm_size(world, &nprocs);
  int nmine = static_cast<int>(mine.size());
  std::vector<int> counts(nprocs), displs(nprocs, 0);
  MPI_Allgather(&nmine, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  for (int p = 1; p < nprocs; p++) displs[p] = displs[p - 1] + counts[p - 1];
  std::vector<T> all(displs[nprocs - 1] + counts[nprocs - 1]);
  MPI_Allgatherv(mine.data(), nmine, type, all.data(), counts.data(), displs.data(), type, world);
  return all;
}

}    // namespace DLSM

#endif
