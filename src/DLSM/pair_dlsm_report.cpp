/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   DLSM package: see the package README for authors.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   pair_style dlsm, per-bond reports (compute dlsm/bond/local): one bond's
   geometry, deformations, strength and energy by the law the force pass
   uses (DLSM::BondLaw), outside the force pass; and the bonds a force
   computation broke, to the fixes dlsm/broken. Of the same class.
------------------------------------------------------------------------- */

#include "pair_dlsm.h"

#include "atom.h"
#include "comm.h"
#include "dlsm_bond_law.h"
#include "fix_dlsm_bonds.h"
#include "fix_dlsm_broken.h"

#include <cmath>
#include <limits>

using namespace LAMMPS_NS;

void PairDLSM::prepare_reports()
{
  strain_of_owned();    // the partner indices and the owned atoms' strains of this step
  if (ghost_strain_pass != strains.passes()) {
    comm->forward_comm(this);
    ghost_strain_pass = strains.passes();
  }
}

PairDLSM::BondReport PairDLSM::report_bond(int i, int m) const
{
  constexpr double NaN = std::numeric_limits<double>::quiet_NaN();
  BondReport b;
  const int idx = partners.row(i)[m];
  b.j = idx == DLSMPartnerIndex::ABSENT ? -1 : (idx & ~DLSMPartnerIndex::SKIP_BIT);
  b.intact = bonds->state[i][m] == FixDLSMBonds::INTACT;
  b.l0 = bonds->reflen(i, m);
  b.strength = bonds->strength_of(i, m);

  const int *type = atom->type;
  const DLSM::LawRows rows = par.law_rows(type[i]);
  // a broken bond's partner farther than the cutoff rbond: no geometry and no law (a partner on
  // another rank is a ghost only within the cutoff, so any farther one is reported so, on any
  // number of ranks)
  double **x = atom->x;
  if (b.j >= 0 && !b.intact) {
    double d[3];
    for (int k = 0; k < 3; k++) d[k] = x[b.j][k] - x[i][k];
    if (DLSM::length2(d) > par.rbond * par.rbond) b.j = -1;
  }
  if (b.j < 0) {
    for (double &d : b.dx) d = NaN;
    b.r = b.un = b.unmax = b.usmax = NaN;
    b.us = b.energy = 0.0;    // a broken pair beyond contact has no springs
    return b;
  }

  const bool mirror = bonds->compact && par.surface == DLSM::SURFACE_MIRROR;
  const int code = mirror ? bonds->surf[i][m] : 0;
  // the law the force pass uses: without a strain pass (strain_needed 0) no shear spring
  const int jtype = type[b.j];
  const DLSM::BondLaw law = strain_needed
      ? (mirror ? rows.law<true, true>(jtype, code) : rows.law<true, false>(jtype, 0))
      : (mirror ? rows.law<false, true>(jtype, code) : rows.law<false, false>(jtype, 0));

  for (int k = 0; k < 3; k++) b.dx[k] = x[b.j][k] - x[i][k];
  b.r = std::sqrt(DLSM::length2(b.dx));
  b.un = DLSM::normal_deformation(b.r, b.l0);
  b.unmax = b.strength * law.Un;
  b.usmax = law.failure == DLSM::FAIL_NORMAL_SHEAR ? b.strength * law.Us : DLSM::UNBREAKABLE;
  double us2 = 0.0;
  if (b.intact) {
    const double n[3] = {b.dx[0] / b.r, b.dx[1] / b.r, b.dx[2] / b.r};
    const double *eps = strains.strain;
    double us[3];
    DLSM::shear_deformation(&eps[NSTRAIN * i], &eps[NSTRAIN * b.j], n, b.l0, us);
    us2 = DLSM::length2(us);
  }
  b.us = std::sqrt(us2);
  b.energy = law.energy(b.intact, b.un, us2);    // (ks 0 without shear springs)
  return b;
}

void PairDLSM::record_breaks(const std::vector<BreakEvent> &ev)
{
  for (FixDLSMBroken *r : recorders) r->add(ev);
}
