/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   DLSM package: see the package README for authors.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   dlsm_crack: a pre-existing crack. Every intact bond of pair_style dlsm
   whose reference segment crosses the crack becomes broken (zero strength,
   compression-only contact).
     dlsm_crack segment x1 y1 x2 y2 [units box|lattice]
     dlsm_crack rect cx cy cz ux uy uz vx vy vz [units box|lattice]
   A bond is cut at both of its ends whichever end finds the crossing, so
   the result does not depend on the number of ranks.
------------------------------------------------------------------------- */

#include "dlsm_crack.h"

#include "atom.h"
#include "comm.h"
#include "dlsm_comm.h"
#include "dlsm_geometry.h"
#include "domain.h"
#include "error.h"
#include "fix_dlsm_bonds.h"
#include "lattice.h"
#include "modify.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>
#include <vector>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

// the crack's shape (segment, rect, polygon) and its coordinates in box units, from the
// command's arguments
void DLSMCrack::parse(int narg, char **arg)
{
  shape = arg[0];
  int nvalues, first = 1;    // coordinates and the index of the first
  if (shape == "segment")
    nvalues = 4;
  else if (shape == "rect" || shape == "polygon") {
    if (domain->dimension == 2) error->all(FLERR, "dlsm_crack {} requires dimension 3", shape);
    if (shape == "rect")
      nvalues = 9;
    else {
      if (narg < 2) utils::missing_cmd_args(FLERR, "dlsm_crack polygon", error);
      const int nv = utils::inumeric(FLERR, arg[1], false, lmp);
      if (nv < 3) error->all(FLERR, "dlsm_crack polygon needs at least 3 vertices, got {}", nv);
      // (before 3 nv coordinates are counted or stored: nv may be any integer)
      if (nv > (narg - 2) / 3)
        error->all(FLERR, "dlsm_crack polygon: {} vertices need {} coordinates, got {}", nv,
                   3 * (bigint) nv, narg - 2);
      nvalues = 3 * nv;
      first = 2;
    }
  } else
    error->all(FLERR, "dlsm_crack: unknown crack shape {} (allowed: segment, rect, polygon)",
               shape);
  if (narg < first + nvalues)
    error->all(FLERR, "dlsm_crack {} needs {} coordinates, got {}", shape, nvalues, narg - first);

  v.assign(nvalues, 0.0);
  for (int k = 0; k < nvalues; k++) v[k] = utils::numeric(FLERR, arg[first + k], false, lmp);
  int iarg = first + nvalues;
  bool lattice_units = false;
  while (iarg < narg) {
    if (strcmp(arg[iarg], "units") == 0) {
      if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "dlsm_crack units", error);
      if (strcmp(arg[iarg + 1], "box") == 0)
        lattice_units = false;
      else if (strcmp(arg[iarg + 1], "lattice") == 0)
        lattice_units = true;
      else
        error->all(FLERR, "dlsm_crack: unknown units value {} (allowed: box, lattice)",
                   arg[iarg + 1]);
      iarg += 2;
    } else
      error->all(FLERR, "dlsm_crack: unknown keyword {} (allowed: units)", arg[iarg]);
  }
  if (lattice_units) {
    const double scale[3] = {domain->lattice->xlattice, domain->lattice->ylattice,
                             domain->lattice->zlattice};
    const int period = (shape == "segment") ? 2 : 3;
    for (int k = 0; k < nvalues; k++) v[k] *= scale[k % period];
  }
}

// the polygon's normal; a polygon off its plane and a crack of no extent are refused
void DLSMCrack::check_shape()
{
  const int nvalues = v.size();
  DLSM::Vec3 normal = DLSM::Vec3::Zero();
  if (shape == "polygon") {
    // the vertices must lie in one plane (to 1e-9 of the polygon's size)
    const int nv = nvalues / 3;
    double span = 0.0;
    for (int k = 1; k < nv; k++)
      for (int d = 0; d < 3; d++) span = MAX(span, std::fabs(v[3 * k + d] - v[d]));
    normal = DLSM::polygon_normal(v.data(), nv);
    const double len = normal.norm();
    static constexpr double PLANAR_TOL = 1.0e-9;
    if (!(len > 0.0)) error->all(FLERR, "dlsm_crack polygon: the vertices enclose no area");
    double centre[3] = {0.0, 0.0, 0.0};
    for (int k = 0; k < nv; k++)
      for (int d = 0; d < 3; d++) centre[d] += v[3 * k + d] / nv;
    int worst = 0;
    double dmax = 0.0;
    for (int k = 0; k < nv; k++) {
      double dist = 0.0;
      for (int d = 0; d < 3; d++) dist += (v[3 * k + d] - centre[d]) * normal[d] / len;
      if (std::fabs(dist) > std::fabs(dmax)) dmax = dist, worst = k;
    }
    if (std::fabs(dmax) > PLANAR_TOL * span)
      error->all(FLERR,
                 "dlsm_crack polygon: the vertices are not in one plane (vertex {} is {} off "
                 "their mean plane)",
                 worst + 1, dmax);
  }
  for (int d = 0; d < 3; d++) nrm[d] = normal[d];
  const double a[3] = {v[0], v[1], 0.0}, b[3] = {v[2], v[3], 0.0};
  // a crack of no extent would cut nothing
  if (shape == "segment" && a[0] == b[0] && a[1] == b[1])
    error->all(FLERR, "dlsm_crack segment: the two end points are the same point");
  if (shape == "rect") {
    const DLSM::Vec3 u(v[3], v[4], v[5]), w(v[6], v[7], v[8]);
    if (!(u.cross(w).norm() > 0.0))
      error->all(FLERR, "dlsm_crack rect: the edge vectors span no area (zero or parallel)");
  }
}

// the intact bonds the crack crosses, as (lower tag, higher tag) pairs, sorted, each once,
// on every rank (collective)
std::vector<std::pair<tagint, tagint>> DLSMCrack::crossing_pairs(const FixDLSMBonds *bonds) const
{
  const int nvalues = v.size();
  const double a[3] = {v[0], v[1], 0.0}, b[3] = {v[2], v[3], 0.0};
  const DLSM::Vec3 normal(nrm[0], nrm[1], nrm[2]);
  double **x = atom->x;
  const tagint *tag = atom->tag;
  std::vector<tagint> cut;
  for (int i = 0; i < atom->nlocal; i++)
    for (int m = 0; m < bonds->npartner[i]; m++) {
      if (bonds->state[i][m] != FixDLSMBonds::INTACT) continue;
      const double *r = bonds->refvec(i, m);
      const double q[3] = {x[i][0] + r[0], x[i][1] + r[1], x[i][2] + r[2]};
      bool crosses;
      if (shape == "segment")
        crosses = DLSM::crosses_segment(x[i], q, a, b);
      else if (shape == "rect")
        crosses = DLSM::crosses_parallelogram(x[i], q, &v[0], &v[3], &v[6]);
      else
        crosses = DLSM::crosses_polygon(x[i], q, v.data(), nvalues / 3, normal);
      if (crosses) {
        cut.push_back(MIN(tag[i], bonds->partner[i][m]));
        cut.push_back(MAX(tag[i], bonds->partner[i][m]));
      }
    }

  // every rank learns every cut pair, then cuts its own ends of them

  const std::vector<tagint> all = DLSM::all_gather(cut, MPI_LMP_TAGINT, world);
  std::vector<std::pair<tagint, tagint>> pairs;
  for (size_t k = 0; k < all.size(); k += 2) pairs.emplace_back(all[k], all[k + 1]);
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

/* ---------------------------------------------------------------------- */

void DLSMCrack::command(int narg, char **arg)
{
  if (narg < 1) utils::missing_cmd_args(FLERR, "dlsm_crack", error);
  auto bonds = dynamic_cast<FixDLSMBonds *>(modify->get_fix_by_id(FixDLSMBonds::ID));
  if (!bonds || !bonds->created)
    error->all(FLERR, "dlsm_crack needs the bonds of pair_style dlsm: issue run 0 before it");
  parse(narg, arg);
  check_shape();
  const auto pairs = crossing_pairs(bonds);
  bonds->cut_pairs(pairs);    // (the pair style's kept strain fits are then stale)
  if (comm->me == 0) utils::logmesg(lmp, "dlsm_crack {}: {} bonds cut\n", shape, pairs.size());
}
