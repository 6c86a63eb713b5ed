/* -*- c++ -*- ----------------------------------------------------------
   DLSM package for LAMMPS: the distinct lattice spring model.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   The choices of pair_style dlsm and of a potential file, as types. Each
   is an int underneath (its restart record holds it as one).
------------------------------------------------------------------------- */

#ifndef LMP_DLSM_OPTIONS_H
#define LMP_DLSM_OPTIONS_H

namespace DLSM {

// the continuum a lattice represents (pair_style dlsm ... plane stress|strain; 3D)
enum Model : int { SOLID3D = 0, PLANE_STRESS = 1, PLANE_STRAIN = 2 };

// the shear spring (shear no|yes|conservative): none, the paper's force, or the exact gradient
// of the shear energy (DLSM::shear_force_at_fixed_strain and DLSM::fit_gradient_matrix)
enum Shear : int { SHEAR_OFF = 0, SHEAR_PAPER = 1, SHEAR_CONSERVATIVE = 2 };

// the failure law (failure normal|normal/shear): DLSM::BondLaw::fails()
enum Failure : int { FAIL_NORMAL = 0, FAIL_NORMAL_SHEAR = 1 };

// the ultimate deformations of a bond (ultimate deformation|strain): Un and Us of its type pair
// for every bond (the paper's), or for a bond of the particle size dsize, the others' scaled by
// their reference length l0 / dsize (a critical bond strain): DLSM::ultimate_length_factor()
enum Ultimate : int { ULTIMATE_DEFORMATION = 0, ULTIMATE_STRAIN = 1 };

// the correction of free surfaces (surface none|mirror): DLSM::surface_factor()
enum Surface : int { SURFACE_NONE = 0, SURFACE_MIRROR = 1 };
// its codes of a bond, 0 .. NSURFACE_CODES - 1 (DLSM::surface_code())
static constexpr int NSURFACE_CODES = 7;

// the size scaling of a potential file's Un (scaling strain|energy): DLSM::scaled_ultimate()
// (SCALE_INVALID: a value read from a corrupted restart file, refused)
enum UnScaling : int { SCALE_INVALID = -1, SCALE_STRAIN = 0, SCALE_ENERGY = 1 };

}    // namespace DLSM

#endif
