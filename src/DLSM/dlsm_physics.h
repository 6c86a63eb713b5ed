/* -*- c++ -*- ----------------------------------------------------------
   DLSM package for LAMMPS: the distinct lattice spring model
   (Zhao et al. 2011; Zhao, Int. J. Rock Mech. Min. Sci. crack propagation paper).
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   The physics of the model as small pure functions, without LAMMPS:
   spring stiffnesses from E and nu, the surface correction, the
   least-squares particle strain, size scaling and heterogeneity of the
   strengths and the stable time step. The law of one bond (deformations,
   forces, failure, contact) is dlsm_bond_law.h, crack crossings and cells
   dlsm_geometry.h. Units: E in pressure units, lengths in distance
   units, alpha in 1/distance, k in force/distance.
------------------------------------------------------------------------- */

#ifndef LMP_DLSM_PHYSICS_H
#define LMP_DLSM_PHYSICS_H

#include "dlsm_bond_law.h"
#include "dlsm_options.h"

#include <Eigen/Dense>

#include <cmath>
#include <cstdint>
#include <limits>

namespace DLSM {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

struct Springs {
  double kn;    // normal spring stiffness (force/distance)
  double ks;    // shear spring stiffness (force/distance), negative for nu > 1/4 (3D)
};

/* spring stiffnesses from Young's modulus E, Poisson's ratio nu and the
   geometry coefficient alpha = sum(l0^2) / V over the bonds of one particle
   (each bond counted once), by Cauchy-Born averaging over an isotropic lattice:
   3D (paper Eqs. 5-6):  kn = 3E / (alpha (1-2nu)),  ks = 3E (1-4nu) / (alpha (1+nu)(1-2nu))
   plane stress:         kn = 2E / (alpha (1-nu)),   ks = 2E (1-3nu) / (alpha (1-nu^2))
   plane strain:         kn = 2E / (alpha (1+nu)(1-2nu)), ks = 2E (1-4nu) / (alpha (1+nu)(1-2nu))
   in 2D alpha = sum(l0^2) / (area per particle * thickness)                  */

inline Springs springs_from_elastic(double E, double nu, double alpha, Model model)
{
  switch (model) {
    case PLANE_STRESS:
      return {2.0 * E / (alpha * (1.0 - nu)),
              2.0 * E * (1.0 - 3.0 * nu) / (alpha * (1.0 - nu * nu))};
    case PLANE_STRAIN:
      return {2.0 * E / (alpha * (1.0 + nu) * (1.0 - 2.0 * nu)),
              2.0 * E * (1.0 - 4.0 * nu) / (alpha * (1.0 + nu) * (1.0 - 2.0 * nu))};
    case SOLID3D:
    default:
      return {3.0 * E / (alpha * (1.0 - 2.0 * nu)),
              3.0 * E * (1.0 - 4.0 * nu) / (alpha * (1.0 + nu) * (1.0 - 2.0 * nu))};
  }
}

/* Lame constants (lambda, mu) of the continuum the springs represent:
   the inverse of springs_from_elastic(). 3D: lambda = alpha (kn - ks) / 15,
   mu = alpha (2kn + 3ks) / 30; 2D (per unit thickness, in-plane):
   lambda = alpha (kn - ks) / 8, mu = alpha (kn + ks) / 8. For plane stress
   these are the in-plane (2D) constants, lambda_2D = 2 lambda mu / (lambda + 2mu). */

struct Lame {
  double lambda, mu;
};

inline Lame lame_from_springs(const Springs &k, double alpha, Model model)
{
  if (model == SOLID3D)
    return {alpha * (k.kn - k.ks) / 15.0, alpha * (2.0 * k.kn + 3.0 * k.ks) / 30.0};
  return {alpha * (k.kn - k.ks) / 8.0, alpha * (k.kn + k.ks) / 8.0};
}

// Lame constants of an isotropic solid with modulus E and Poisson's ratio nu,
// in-plane (2D) ones for plane stress

inline Lame lame_from_elastic(double E, double nu, Model model)
{
  const double mu = E / (2.0 * (1.0 + nu));
  if (model == PLANE_STRESS) return {E * nu / (1.0 - nu * nu), mu};
  return {E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu)), mu};
}

/* surface correction "mirror" (pair_style dlsm ... surface mirror). A particle at a free surface
   lacks the bonds that would cross it; where a lacking bond's opposite, -n, is present, the
   particle's half of that bond counts twice (weight 2, else 1), and a bond's springs are scaled
   by the mean of its two ends' weights. Spring energies are even in n, so under any uniform
   strain every particle that lacks no opposite pair stores exactly the bulk energy density
   times its volume: the elastic constants of a plate of any number of lattice layers, and the
   in-plane stiffness of any flat free surface, are those of the bulk. Lacking pairs (n and -n
   both absent: edges and corners of a block, a single layer) cannot be mirrored.
   A free surface's boundary so lies half a spacing beyond its particles. On a loaded face
   (surface/exclude: grips, platens, a face pulled or pushed as a whole) the body ends at the
   particle centres instead, where the load acts: the face is a plane of mirror symmetry, and a
   particle of it has the bonds of the lattice filled with the mirror image of the body
   (its present bonds and their images in the face plane: face_normal, reflect). A bond of it
   into the body then has its opposite unless a free surface takes it (an edge of the face),
   and its bonds to the face's other particles count half (each has half a cell in the body).
   Weights are counted in halves: 1, 2 or 4 (half, single, double).
   code = the sum of the ends' weights in halves, less 2 (0 to 6).                          */

// the weight of a particle's half of a bond: 2 where the particle has no bond opposite to it
constexpr int mirror_weight(bool opposite_present)
{
  return opposite_present ? 1 : 2;
}

// the weight, in halves, of a particle's half of a bond: twice its mirror weight, but only the
// mirror weight for a bond between two particles of a loaded face (excluded); a loaded face's
// particle tells whether it has an opposite from the lattice filled with the body's image
constexpr int end_weight(bool opposite_present, bool excluded, bool partner_excluded)
{
  return (excluded && partner_excluded ? 1 : 2) * mirror_weight(opposite_present);
}

// the code of a bond from the weights, in halves, of its two ends
constexpr int surface_code(int halves_i, int halves_j)
{
  return halves_i + halves_j - 2;
}

static constexpr int SURFACE_UNCORRECTED = surface_code(2, 2);    // factor 1

// the spring factor of a code: the mean of the ends' weights, (h_i + h_j) / 4
constexpr double surface_factor(int code)
{
  return 0.25 * (code + 2);
}

/* the plane of a loaded face at one of its particles, from the directions of its bonds to the
   face's other particles (surface/exclude): true, with the unit normal m, where they span a
   plane (in 2d: a line of the xy plane), false where they do not (a line or a point of loaded
   particles, a face that bends at the particle).                                            */

static constexpr double FACE_PLANE_TOL = 1.0e-8;    // relative eigenvalue taken as zero

inline bool face_normal(const Mat3 &sum_nn, int dimension, Vec3 &m)
{
  Mat3 s = sum_nn;
  if (dimension == 2) s(2, 2) += s.trace() + 1.0;    // z lies in the "face" of a 2d line
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(s);
  const Vec3 &ev = eig.eigenvalues();    // ascending
  const double tol = FACE_PLANE_TOL * ev(2);
  if (!(ev(2) > 0.0) || ev(0) > tol || ev(1) <= tol) return false;
  m = eig.eigenvectors().col(0);
  return true;
}

// the mirror image of a bond vector in the plane of normal m (unit)
inline Vec3 reflect(const Vec3 &v, const Vec3 &m)
{
  return v - 2.0 * v.dot(m) * m;
}

/* Strains are stored as the six Voigt-ordered tensor components
   (xx yy zz xy xz yz); the off-diagonal ones are tensor, not engineering,
   components.                                                            */

static constexpr int NVOIGT = 6;

inline void strain_to_voigt(const Mat3 &e, double *v)
{
  v[0] = e(0, 0);
  v[1] = e(1, 1);
  v[2] = e(2, 2);
  v[3] = e(0, 1);
  v[4] = e(0, 2);
  v[5] = e(1, 2);
}

inline Mat3 voigt_to_strain(const double *v)
{
  Mat3 e;
  e << v[0], v[3], v[4], v[3], v[1], v[5], v[4], v[5], v[2];
  return e;
}

/* least-squares particle strain: accumulate A = sum dX (x) dX and
   D = sum dx (x) dX over the intact bonds (dX reference, dx current bond
   vector); the best-fit deformation gradient is F = D A^-1 (the paper's
   I + B A^-1 with B = sum (dx - dX) (x) dX = D - A, without forming the
   displacements: the same round-off, F to within a few ulps). The strain is
   the Euler-Almansi strain e = (I - F^-T F^-1) / 2 of the current
   configuration: to first order it
   is the small strain sym(F) - I of the paper, and it vanishes exactly
   under a rigid rotation of any size, so a rotating fragment keeps no
   spurious shear forces (the small strain of a rotation by theta is of
   size 1 - cos(theta)). It is the strain the current bond direction n
   sees, as shear_deformation() needs.                                    */

// the reference part of a fit: A += dX (x) dX (symmetric, Voigt order)
inline void add_reference(double *A, const double *dX)
{
  A[0] += dX[0] * dX[0];
  A[1] += dX[1] * dX[1];
  A[2] += dX[2] * dX[2];
  A[3] += dX[0] * dX[1];
  A[4] += dX[0] * dX[2];
  A[5] += dX[1] * dX[2];
}

// the current part of a fit: D += dx (x) dX (row-major)
inline void add_current(double *D, const double *dx, const double *dX)
{
  for (int r = 0; r < 3; r++)
    for (int c = 0; c < 3; c++) D[3 * r + c] += dx[r] * dX[c];
}

// a whole fit, accumulated bond by bond (the strain pass keeps A^-1 apart: DLSM::FitTable)
struct StrainFit {
  double A[NVOIGT] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};              // symmetric, Voigt order
  double D[9] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};    // row-major
  int nbond = 0;

  // a bond with reference vector dX and current vector dx
  void add(const double *dX, const double *dx)
  {
    add_reference(A, dX);
    add_current(D, dx, dX);
    ++nbond;
  }
};

// relative size of the smallest pivot below which a fit counts as singular
static constexpr double SINGULAR_TOL = 1.0e-8;
/* the largest condition number ||A||_F ||A^-1||_F of a fit that gives a strain. Beyond it the
   fit would amplify the position noise of its bonds into strain (and shear forces) more than
   FIT_COND_MAX / 3 times as much as a bulk particle's fit does (condition 3), and it counts as
   singular. No fit of a lattice comes near it: the worst subsets of the bonds of sc (18
   bonds) reach 30.2, sc with 26 bonds at least 71, bcc (14) 16.7, fcc (12) 8.9, hex (6) 4.0,
   square (8) 10.5, so lattice models are not affected. A jittered block (displace_atoms
   random 0.03 d) whose breaks left particles with nearly coplanar bonds (condition ~1e3-1e4)
   blew up without it: strains of 2 where bonds break at 0.03, the kinetic energy 7 times. */
static constexpr double FIT_COND_MAX = 1.0e3;

// the Frobenius norm of a symmetric matrix in Voigt order
inline double frobenius_norm_voigt(const double *M)
{
  return std::sqrt(M[0] * M[0] + M[1] * M[1] + M[2] * M[2] +
                   2.0 * (M[3] * M[3] + M[4] * M[4] + M[5] * M[5]));
}

/* Euler-Almansi strain e = (I - (F F^T)^-1) / 2 of a 3x3 deformation gradient F (row-major;
   a 2D one has F(2,2) = 1 and no out-of-plane terms), in Voigt order; false when det F <= 0
   (an inverted neighbourhood has no strain). b = F F^T is symmetric, and its inverse is its
   cofactor matrix over det b = det F^2, so no general inverse is needed.                */

inline bool almansi_strain(const double *F, double *eps)
{
  const double f00 = F[0], f01 = F[1], f02 = F[2], f10 = F[3], f11 = F[4], f12 = F[5], f20 = F[6],
               f21 = F[7], f22 = F[8];
  const double detF =
      f00 * (f11 * f22 - f12 * f21) - f01 * (f10 * f22 - f12 * f20) + f02 * (f10 * f21 - f11 * f20);
  if (!(detF > 0.0)) return false;
  // b = F F^T: [[a d e] [d b f] [e f c]]
  const double a = f00 * f00 + f01 * f01 + f02 * f02, b = f10 * f10 + f11 * f11 + f12 * f12,
               c = f20 * f20 + f21 * f21 + f22 * f22, d = f00 * f10 + f01 * f11 + f02 * f12,
               e = f00 * f20 + f01 * f21 + f02 * f22, f = f10 * f20 + f11 * f21 + f12 * f22;
  const double h = 0.5 / (detF * detF);    // (1/2) / det b
  eps[0] = 0.5 - (b * c - f * f) * h;
  eps[1] = 0.5 - (a * c - e * e) * h;
  eps[2] = 0.5 - (a * b - d * d) * h;
  eps[3] = -(e * f - d * c) * h;
  eps[4] = -(d * f - b * e) * h;
  eps[5] = -(d * e - a * f) * h;
  return true;
}

// A^-1 of any fit whose pivots pass SINGULAR_TOL, however ill-conditioned
inline bool invert_fit_pivots(const double *A, int nbond, int dim, double *Ainv)
{
  for (int k = 0; k < NVOIGT; k++) Ainv[k] = 0.0;
  if (nbond < dim) return false;
  if (dim == 2) {
    const double det = A[0] * A[1] - A[3] * A[3];
    const double scale = A[0] + A[1];
    if (!(det > SINGULAR_TOL * scale * scale)) return false;
    Ainv[0] = A[1] / det;
    Ainv[1] = A[0] / det;
    Ainv[3] = -A[3] / det;
    return true;
  }
  // cofactors of the symmetric matrix [[a d e] [d b f] [e f c]]
  const double a = A[0], b = A[1], c = A[2], d = A[3], e = A[4], f = A[5];
  const double c00 = b * c - f * f, c01 = e * f - d * c, c02 = d * f - b * e;
  const double det = a * c00 + d * c01 + e * c02;
  const double scale = a + b + c;
  if (!(det > SINGULAR_TOL * scale * scale * scale)) return false;
  const double r = 1.0 / det;
  Ainv[0] = c00 * r;
  Ainv[1] = (a * c - e * e) * r;
  Ainv[2] = (a * b - d * d) * r;
  Ainv[3] = c01 * r;
  Ainv[4] = c02 * r;
  Ainv[5] = (d * e - a * f) * r;
  return true;
}

/* the reference part of the fit, A^-1 (symmetric, Voigt order; zero out of plane in 2D): A
   depends only on the reference vectors of the intact bonds, so it can be kept until a bond of
   the particle breaks. false (and A^-1 zero) when the bonds do not span the space (fewer than
   3 non-coplanar bonds in 3D, 2 non-collinear in 2D, relative pivot below SINGULAR_TOL) or
   nearly do not (condition number above FIT_COND_MAX).                                   */

inline bool invert_fit_matrix(const double *A, int nbond, int dim, double *Ainv)
{
  if (!invert_fit_pivots(A, nbond, dim, Ainv)) return false;
  if (frobenius_norm_voigt(A) * frobenius_norm_voigt(Ainv) <= FIT_COND_MAX) return true;
  for (int k = 0; k < NVOIGT; k++) Ainv[k] = 0.0;
  return false;
}

/* the strain from A^-1 and D (row-major 3x3, sum dx (x) dX): F = D A^-1 and its
   Euler-Almansi strain. false (eps = 0) when the fitted neighbourhood is inverted. */

inline bool strain_from_fit(const double *Ainv, const double *D, int dim, double *eps,
                            double *Fout = nullptr)
{
  // A^-1 symmetric, Voigt order (zero out of plane in 2D)
  const double s00 = Ainv[0], s11 = Ainv[1], s22 = Ainv[2], s01 = Ainv[3], s02 = Ainv[4],
               s12 = Ainv[5];
  double F[9];
  for (int r = 0; r < 3; r++) {
    const double d0 = D[3 * r], d1 = D[3 * r + 1], d2 = D[3 * r + 2];
    F[3 * r] = d0 * s00 + d1 * s01 + d2 * s02;
    F[3 * r + 1] = d0 * s01 + d1 * s11 + d2 * s12;
    F[3 * r + 2] = d0 * s02 + d1 * s12 + d2 * s22;
  }
  if (dim == 2) {    // in-plane: F(2,2) = 1
    F[2] = F[5] = F[6] = F[7] = 0.0;
    F[8] = 1.0;
  }
  const bool ok = almansi_strain(F, eps);
  if (!ok || dim == 2) eps[2] = eps[4] = eps[5] = 0.0;
  if (!ok) eps[0] = eps[1] = eps[3] = 0.0;
  if (Fout)
    for (int k = 0; k < 9; k++) Fout[k] = F[k];
  return ok;
}

/* solve a whole fit; dim = 2 or 3. Returns false (and eps = 0) when the intact bonds do not
   span the space or the fitted neighbourhood is inverted: such a particle has no strain and
   gives no shear force. eps in Voigt order.                                             */

inline bool solve_strain(const StrainFit &fit, int dim, double *eps)
{
  double Ainv[NVOIGT];
  for (int k = 0; k < NVOIGT; k++) eps[k] = 0.0;
  if (!invert_fit_matrix(fit.A, fit.nbond, dim, Ainv)) return false;
  return strain_from_fit(Ainv, fit.D, dim, eps);
}

/* The conservative shear spring (pair_style dlsm ... shear conservative), the part through
   each particle's strain (the bond's part is in dlsm_bond_law.h): the Almansi strain of the
   fit F = D A^-1, D = sum dx (x) dX, varies as G : d(eps) = sum_k d(dx_k) . (Q dX_k) with
   Q = M F A^-1, M = B^-1 G B^-1, B^-1 = I - 2 eps, where G = dU/d(eps) is the particle's strain
   work (DLSM::bond_strain_work()). A bond in the fits of both ends thus carries the pair force
   (Q_i + Q_j) dX on i and its negative on j. Q is a general 3x3, row-major.              */

// Q = M F A^-1 with M = B^-1 G B^-1 and B^-1 = I - 2 eps (eps, G, Ainv in Voigt order, F
// row-major); the force on partner k of the fit is -Q dX_k, on the particle +Q dX_k
inline void fit_gradient_matrix(const double *eps, const double *F, const double *Ainv,
                                const double *G, double *Q)
{
  const Mat3 Binv = Mat3::Identity() - 2.0 * voigt_to_strain(eps);
  const Mat3 M = Binv * voigt_to_strain(G) * Binv;
  Mat3 Fm;
  Fm << F[0], F[1], F[2], F[3], F[4], F[5], F[6], F[7], F[8];
  const Mat3 Qm = M * Fm * voigt_to_strain(Ainv);
  for (int r = 0; r < 3; r++)
    for (int c = 0; c < 3; c++) Q[3 * r + c] = Qm(r, c);
}

/* size scaling of an ultimate deformation calibrated at particle size d0
   (a potential file's Un and d0; lengths in one unit):
   - STRAIN: Un = Un0 d / d0, a constant critical bond strain (the paper's
     Fig. 6). The fracture energy per crack area, the spring energy at
     failure k_n Un^2 / 2 (k_n ~ E d) times the bonds crossing a unit area
     (~ 1 / d^2), grows like d: a notched specimen's peak load falls with
     refinement as the paper's toughness of Table 1 does;
   - ENERGY: Un = Un0 sqrt(d / d0), which keeps that energy per area (the
     material's fracture energy) at every particle size.                  */

inline double scaled_ultimate(double Un0, double d0, double d, UnScaling law)
{
  const double ratio = d / d0;
  return Un0 * (law == SCALE_ENERGY ? std::sqrt(ratio) : ratio);
}

/* the factor on a bond's ultimate deformations Un, Us for its reference length l0 and the
   particle size dsize (lengths in one unit): 1 under ULTIMATE_DEFORMATION (every bond breaks at
   the same deformation, so under a uniform strain the longest bonds of a direction break first:
   on a random packing, whose bonds range over 0.9 to 2.5 particle sizes, a weakness of the long
   ones), l0 / dsize under ULTIMATE_STRAIN (every bond breaks at the same normal strain Un / dsize,
   whatever its length)                                                                     */

inline double ultimate_length_factor(Ultimate u, double l0, double dsize)
{
  return u == ULTIMATE_STRAIN ? l0 / dsize : 1.0;
}

/* local non-viscous damping (paper Eq. 12): the force added to a force
   component f with velocity component v, -chi |f| sgn(v), sgn(0) = 0     */

inline int velocity_sign(double v)
{
  return (v > 0.0) - (v < 0.0);
}

// the same with the sign s = sgn(v) given (-1, 0 or 1)
inline double damping_force_of_sign(double f, int s, double chi)
{
  return -chi * std::fabs(f) * s;
}

inline double damping_force(double f, double v, double chi)
{
  return damping_force_of_sign(f, velocity_sign(v), chi);
}

/* heterogeneity (paper Eqs. 17-18): the ultimate deformation of a bond is
   lambda * Un0 with lambda Weibull-distributed, f(lambda) = m lambda^(m-1)
   exp(-lambda^m): Un0 is the scale (the 63rd percentile), the mean is
   Gamma(1 + 1/m) Un0. lambda is a function of where the bond is (its
   reference midpoint on a fine grid) and a seed only, so it does not depend
   on the number of ranks, on atom IDs or on atom ordering.              */

inline std::uint64_t splitmix64(std::uint64_t z)
{
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// grid spacing of the bond midpoints, relative to rbond: fine enough to tell bonds apart,
// coarse enough that round-off in the midpoint never changes the grid point of a lattice bond
static constexpr double MIDPOINT_GRID = 1.0e-6;

// uniform in [0, 1) from a grid point and a seed
inline double point_uniform(std::int64_t qx, std::int64_t qy, std::int64_t qz, std::uint64_t seed)
{
  std::uint64_t h = splitmix64(seed);
  for (std::int64_t q : {qx, qy, qz}) h = splitmix64(h ^ static_cast<std::uint64_t>(q));
  return (h >> 11) * 0x1.0p-53;
}

// inverse of the Weibull CDF F(lambda) = 1 - exp(-lambda^m)
inline double weibull_from_uniform(double u, double m)
{
  return std::pow(-std::log1p(-u), 1.0 / m);
}

/* stable time step of a particle of mass m whose springs have stiffnesses
   kn and ks (nbond of them): the Gershgorin bound on the highest lattice
   frequency, omega_max^2 <= 2 sum_j max(kn, |ks|) / m, so
   dt_crit = 2 / omega_max >= sqrt(2 m / sum_j max(kn, |ks|))            */

inline double critical_timestep(double m, double kn, double ks, double nbond)
{
  const double ksum = nbond * std::fmax(kn, std::fabs(ks));
  return std::sqrt(2.0 * m / ksum);
}

}    // namespace DLSM

#endif
