// Unit tests of the DLSM physics functions (src/DLSM/dlsm_physics.h, dlsm_bond_law.h,
// dlsm_geometry.h) and the shared fit table (dlsm_fit_table.h), without LAMMPS.
// Each test checks a closed-form fact: Cauchy-Born energy of an isotropic lattice equals the
// continuum energy; the strain fit is exact for affine fields; rigid rotations are strain-free.

#include "dlsm_checksum.h"
#include "dlsm_fit_table.h"
#include "dlsm_geometry.h"
#include "dlsm_kernel.h"
#include "dlsm_physics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace DLSM;

static const double NUS[] = {-0.5, 0.0, 0.19, 0.25, 0.3, 0.45};

// the 18 bonds of simple cubic (spacing a) with first and second neighbours
static std::vector<Vec3> sc18(double a)
{
  std::vector<Vec3> b;
  for (int i = -1; i <= 1; i++)
    for (int j = -1; j <= 1; j++)
      for (int k = -1; k <= 1; k++) {
        const int n = std::abs(i) + std::abs(j) + std::abs(k);
        if (n == 1 || n == 2) b.emplace_back(a * i, a * j, a * k);
      }
  return b;
}

// the 6 nearest-neighbour bonds of the triangular lattice (spacing a)
static std::vector<Vec3> hex6(double a)
{
  std::vector<Vec3> b;
  for (int k = 0; k < 6; k++)
    b.emplace_back(a * std::cos(k * M_PI / 3), a * std::sin(k * M_PI / 3), 0.0);
  return b;
}

static double alpha_of(const std::vector<Vec3> &bonds, double volume)
{
  double s = 0.0;
  for (const auto &b : bonds) s += 0.5 * b.squaredNorm();    // each bond shared by two particles
  return s / volume;
}

// shear deformation for a uniform strain eps (both particles strained alike)
static Vec3 shear_of(const Mat3 &eps, const Vec3 &n, double l0)
{
  double e[NVOIGT];
  strain_to_voigt(eps, e);
  Vec3 us;
  shear_deformation(e, e, n.data(), l0, us.data());
  return us;
}

// a bond with reference vector dX displaced by du
static void add_bond(StrainFit &fit, const Vec3 &dX, const Vec3 &du)
{
  const Vec3 dx = dX + du;
  fit.add(dX.data(), dx.data());
}

static Mat3 solved(const StrainFit &fit, int dim, bool &ok)
{
  double e[NVOIGT];
  ok = solve_strain(fit, dim, e);
  return voigt_to_strain(e);
}

// spring energy per unit volume of a uniform small strain eps (linearised deformations)
static double lattice_energy_density(const std::vector<Vec3> &bonds, const Springs &k,
                                     const Mat3 &eps, double volume)
{
  double w = 0.0;
  for (const auto &b : bonds) {
    const double l0 = b.norm();
    const Vec3 n = b / l0;
    const double un = l0 * n.dot(eps * n);
    const Vec3 us = shear_of(eps, n, l0);
    w += 0.5 * (spring_energy(k.kn, un * un) + spring_energy(k.ks, us.squaredNorm()));
  }
  return w / volume;
}

static double continuum_energy_density(const Lame &l, const Mat3 &eps)
{
  const double tr = eps.trace();
  return 0.5 * l.lambda * tr * tr + l.mu * (eps.array() * eps.array()).sum();
}

static Mat3 test_strain(int dim)
{
  Mat3 e;
  e << 1.0e-3, 0.4e-3, -0.7e-3, 0.4e-3, -2.0e-3, 0.3e-3, -0.7e-3, 0.3e-3, 0.5e-3;
  if (dim == 2) e.row(2).setZero(), e.col(2).setZero();
  return e;
}

TEST(Stiffness, RoundTripLame)
{
  for (double nu : NUS)
    for (Model m : {SOLID3D, PLANE_STRESS, PLANE_STRAIN}) {
      const double E = 3.7e9, alpha = 15.0 / 2.0e-3;
      const Lame got = lame_from_springs(springs_from_elastic(E, nu, alpha, m), alpha, m);
      const Lame want = lame_from_elastic(E, nu, m);
      EXPECT_NEAR(got.lambda, want.lambda, 1e-12 * E) << "nu " << nu << " model " << m;
      EXPECT_NEAR(got.mu, want.mu, 1e-12 * E) << "nu " << nu << " model " << m;
    }
}

TEST(Stiffness, PaperEquations5And6)
{
  // Eqs. 5-6 written out independently
  const double E = 10.0, nu = 0.19, alpha = 3.0;
  const Springs k = springs_from_elastic(E, nu, alpha, SOLID3D);
  EXPECT_DOUBLE_EQ(k.kn, 3 * E / (alpha * (1 - 2 * nu)));
  EXPECT_DOUBLE_EQ(k.ks, 3 * (1 - 4 * nu) * E / (alpha * (1 + nu) * (1 - 2 * nu)));
  EXPECT_LT(springs_from_elastic(E, 0.3, alpha, SOLID3D).ks, 0.0);
  EXPECT_EQ(springs_from_elastic(E, 0.25, alpha, SOLID3D).ks, 0.0);
}

TEST(Lattice, SimpleCubicAlpha)
{
  const double a = 0.7;
  EXPECT_NEAR(alpha_of(sc18(a), a * a * a), 15.0 / a, 1e-12 / a);
  // 2D, per unit thickness: alpha = 3 a^2 / (sqrt(3)/2 a^2), dimensionless
  EXPECT_NEAR(alpha_of(hex6(a), std::sqrt(3.0) / 2 * a * a), 2 * std::sqrt(3.0), 1e-12);
}

TEST(CauchyBorn, SimpleCubic18IsIsotropic)
{
  const double a = 1.3, V = a * a * a;
  const auto bonds = sc18(a);
  const double alpha = alpha_of(bonds, V);
  for (double nu : NUS) {
    const double E = 2.0;
    const Springs k = springs_from_elastic(E, nu, alpha, SOLID3D);
    const Mat3 eps = test_strain(3);
    const double w = lattice_energy_density(bonds, k, eps, V);
    const double want = continuum_energy_density(lame_from_elastic(E, nu, SOLID3D), eps);
    EXPECT_NEAR(w, want, 1e-12 * std::fabs(want)) << "nu " << nu;
  }
}

/* surface mirror: a particle whose lacking bonds all have their opposites (a flat face, two
   faces of a thin plate, the hex lattice's edge) stores the bulk energy density times its
   volume under any uniform strain when each present bond's half counts mirror_weight() times;
   a particle lacking a bond and its opposite (an edge) does not. The energy of particle i is
   half its bonds' energies, each weighted by its own end's weight.                        */

static double weighted_particle_energy(const std::vector<Vec3> &present, const Springs &k,
                                       const Mat3 &eps)
{
  double w = 0.0;
  for (const auto &b : present) {
    bool opposite = false;
    for (const auto &c : present) opposite = opposite || (b + c).norm() < 1e-12;
    const double l0 = b.norm();
    const Vec3 n = b / l0;
    const double un = l0 * n.dot(eps * n);
    const Vec3 us = shear_of(eps, n, l0);
    w += 0.5 * mirror_weight(opposite) *
        (spring_energy(k.kn, un * un) + spring_energy(k.ks, us.squaredNorm()));
  }
  return w;
}

// the bonds of a particle of a (001) face (no bond upwards: also each particle of a two-layer
// plate), and of one on the edge of that face and a y face (no bond towards -y either)
static void face_and_edge(const std::vector<Vec3> &bulk, std::vector<Vec3> &face,
                          std::vector<Vec3> &edge)
{
  for (const auto &b : bulk) {
    if (b.z() <= 0.0) face.push_back(b);
    if (b.z() <= 0.0 && b.y() >= 0.0) edge.push_back(b);
  }
}

TEST(Surface, CodesAndFactors)
{
  EXPECT_EQ(mirror_weight(true), 1);
  EXPECT_EQ(mirror_weight(false), 2);
  // weights in halves: a free end twice its mirror weight, an end on a loaded face toward
  // another particle of the face the mirror weight (half as much), toward the body as a free end
  for (bool op : {true, false}) {
    EXPECT_EQ(end_weight(op, false, false), 2 * mirror_weight(op));
    EXPECT_EQ(end_weight(op, false, true), 2 * mirror_weight(op));
    EXPECT_EQ(end_weight(op, true, false), 2 * mirror_weight(op));
    EXPECT_EQ(end_weight(op, true, true), mirror_weight(op));
  }
  // the code of the mean of the ends' weights, 0 for an uncorrected bond, factors 1/2 to 2
  for (int hi : {1, 2, 4})
    for (int hj : {1, 2, 4}) {
      EXPECT_EQ(surface_factor(surface_code(hi, hj)), 0.25 * (hi + hj));
      EXPECT_GE(surface_code(hi, hj), 0);
      EXPECT_LT(surface_code(hi, hj), NSURFACE_CODES);
    }
  EXPECT_EQ(surface_factor(SURFACE_UNCORRECTED), 1.0);
  EXPECT_EQ(surface_code(2, 2), SURFACE_UNCORRECTED);
  EXPECT_EQ(surface_code(1, 1), 0);
  EXPECT_EQ(NSURFACE_CODES, surface_code(4, 4) + 1);
}

TEST(Surface, FaceNormalAndMirrorImage)
{
  // the in-face bonds of a (001) face of sc: normal +-z; reflect maps (1, 0, -1) to (1, 0, 1)
  Mat3 s = Mat3::Zero();
  for (const auto &b : sc18(1.0))
    if (b.z() == 0.0) s += b.normalized() * b.normalized().transpose();
  Vec3 m;
  ASSERT_TRUE(face_normal(s, 3, m));
  EXPECT_NEAR(std::fabs(m.z()), 1.0, 1e-14);
  EXPECT_NEAR((reflect(Vec3(1, 0, -1), m) - Vec3(1, 0, 1)).norm(), 0.0, 1e-14);
  EXPECT_NEAR((reflect(Vec3(0, 1, 0), m) - Vec3(0, 1, 0)).norm(), 0.0, 1e-14);
  // a line of loaded particles spans no plane in 3d, and a plane in 2d (its normal in xy)
  const Vec3 t = Vec3(1, 1, 0).normalized();
  const Mat3 line = t * t.transpose();
  EXPECT_FALSE(face_normal(line, 3, m));
  ASSERT_TRUE(face_normal(line, 2, m));
  EXPECT_NEAR(std::fabs(m.dot(Vec3(1, -1, 0).normalized())), 1.0, 1e-14);
  // bonds out of one plane (a face that bends), and none at all
  const Mat3 bent = s + Vec3(0, 0, 1) * Vec3(0, 0, 1).transpose();
  EXPECT_FALSE(face_normal(bent, 3, m));
  EXPECT_FALSE(face_normal(Mat3::Zero(), 3, m));
}

/* a particle of a loaded (001) face, its bonds on the side z <= 0: with the lattice filled by
   the body's image in the face, its end weights (end_weight, an in-face partner being on the
   face too) give it half the bulk particle's energy (half a cell in the body) under any uniform
   strain in the face's middle; at the face's edge with a free y face (face_and_edge), under the strains that
   the face's mirror leaves as they are (e_xz = e_yz = 0: a load along the face's normal, or in
   its plane): there a bond lacking for the free face is stood for by its mirror image in the
   loaded one, whose energy differs under the other shears                                   */
static double loaded_face_particle_energy(const std::vector<Vec3> &present, const Springs &k,
                                          const Mat3 &eps)
{
  const Vec3 m(0, 0, 1);
  auto filled = [&](const Vec3 &v) {
    for (const auto &c : present)
      if ((c - v).norm() < 1e-12 || (reflect(c, m) - v).norm() < 1e-12) return true;
    return false;
  };
  double w = 0.0;
  for (const auto &b : present) {
    const bool in_face = std::fabs(b.dot(m)) < 1e-12;
    const int halves = end_weight(filled(-b), true, in_face);
    const double l0 = b.norm();
    const Vec3 n = b / l0;
    const double un = l0 * n.dot(eps * n);
    w += 0.5 * 0.5 * halves *
        (spring_energy(k.kn, un * un) + spring_energy(k.ks, shear_of(eps, n, l0).squaredNorm()));
  }
  return w;
}

TEST(Surface, LoadedFaceParticleStoresHalfTheBulkEnergy)
{
  const double a = 1.3, V = a * a * a;
  const auto bulk = sc18(a);
  const double alpha = alpha_of(bulk, V);
  std::vector<Vec3> face, edge;
  face_and_edge(bulk, face, edge);
  for (double nu : NUS) {
    const Springs k = springs_from_elastic(2.0, nu, alpha, SOLID3D);
    const Mat3 eps = test_strain(3);
    const double half = 0.5 * lattice_energy_density(bulk, k, eps, V) * V;
    EXPECT_NEAR(loaded_face_particle_energy(face, k, eps), half, 1e-12 * std::fabs(half)) << nu;
    Mat3 sym = eps;
    sym(0, 2) = sym(2, 0) = sym(1, 2) = sym(2, 1) = 0.0;
    const double hsym = 0.5 * lattice_energy_density(bulk, k, sym, V) * V;
    EXPECT_NEAR(loaded_face_particle_energy(edge, k, sym), hsym, 1e-12 * std::fabs(hsym)) << nu;
    // (and not under the face-antisymmetric shears: the test sees the difference)
    EXPECT_GT(std::fabs(loaded_face_particle_energy(edge, k, eps) - half), 1e-3 * half) << nu;
  }
}

TEST(Surface, MirroredParticleStoresTheBulkEnergy)
{
  const double a = 1.3, V = a * a * a;
  const auto bulk = sc18(a);
  const double alpha = alpha_of(bulk, V);
  std::vector<Vec3> face, edge;
  face_and_edge(bulk, face, edge);
  ASSERT_EQ(face.size(), 13u);
  for (double nu : NUS) {
    const Springs k = springs_from_elastic(2.0, nu, alpha, SOLID3D);
    const Mat3 eps = test_strain(3);
    const double want = lattice_energy_density(bulk, k, eps, V) * V;
    EXPECT_NEAR(weighted_particle_energy(face, k, eps), want, 1e-12 * std::fabs(want))
        << "nu " << nu;
    // the edge lacks both (0, a, a) and its opposite (0, -a, -a): one bond's energy (two
    // halves) is missing; every other lacking bond has its opposite
    Vec3 lost(0.0, -a, -a);
    const double l0 = lost.norm();
    const Vec3 n = lost / l0;
    const double un = l0 * n.dot(eps * n);
    const double pair =
        spring_energy(k.kn, un * un) + spring_energy(k.ks, shear_of(eps, n, l0).squaredNorm());
    EXPECT_NEAR(weighted_particle_energy(edge, k, eps), want - pair, 1e-12 * std::fabs(want))
        << "nu " << nu;
  }
  // the triangular lattice's flat edge: the two upward bonds lack, their opposites are present
  const auto hex = hex6(a);
  std::vector<Vec3> hedge;
  for (const auto &b : hex)
    if (b.y() <= 1e-12) hedge.push_back(b);
  ASSERT_EQ(hedge.size(), 4u);
  const double ah = alpha_of(hex, std::sqrt(3.0) / 2 * a * a);
  const Springs kh = springs_from_elastic(2.0, 0.2, ah, PLANE_STRESS);
  const Mat3 eh = test_strain(2);
  EXPECT_NEAR(weighted_particle_energy(hedge, kh, eh), weighted_particle_energy(hex, kh, eh),
              1e-12 * weighted_particle_energy(hex, kh, eh));
}

/* shear conservative, the fit part: for a fixed symmetric G, the gradient of G : eps(x) with
   respect to each current bond vector dx_k is Q dX_k (fit_gradient_matrix), eps the Almansi
   strain of the least-squares fit. Checked by central differences (step 1e-7 of a bond,
   error ~1e-13 against values ~1e-2: bound 1e-8 relative to the largest component).     */

static double fit_work(const std::vector<Vec3> &dX, const std::vector<Vec3> &dx, const double *G)
{
  StrainFit fit;
  for (size_t k = 0; k < dX.size(); k++) fit.add(dX[k].data(), dx[k].data());
  double eps[NVOIGT];
  EXPECT_TRUE(solve_strain(fit, 3, eps));
  return G[0] * eps[0] + G[1] * eps[1] + G[2] * eps[2] +
      2.0 * (G[3] * eps[3] + G[4] * eps[4] + G[5] * eps[5]);
}

TEST(Conservative, FitGradientIsTheDerivativeOfTheStrainWork)
{
  const auto dX = sc18(1.0);
  std::vector<Vec3> dx;
  for (size_t k = 0; k < dX.size(); k++)    // a finite, non-affine deformation
    dx.push_back(
        dX[k] +
        Vec3(0.03 * std::sin(1.0 + k), 0.02 * std::cos(2.0 * k), -0.025 * std::sin(0.5 * k)) +
        0.05 * Vec3(dX[k].y(), -dX[k].x() + 0.3 * dX[k].z(), 0.1 * dX[k].x()));
  const double G[NVOIGT] = {0.7, -0.3, 0.2, 0.45, -0.15, 0.25};
  StrainFit fit;
  for (size_t k = 0; k < dX.size(); k++) fit.add(dX[k].data(), dx[k].data());
  double Ainv[NVOIGT], eps[NVOIGT], F[9], Q[9];
  ASSERT_TRUE(invert_fit_matrix(fit.A, fit.nbond, 3, Ainv));
  ASSERT_TRUE(strain_from_fit(Ainv, fit.D, 3, eps, F));
  fit_gradient_matrix(eps, F, Ainv, G, Q);
  const double h = 1.0e-7;
  for (size_t k = 0; k < dX.size(); k += 5)
    for (int c = 0; c < 3; c++) {
      auto plus = dx, minus = dx;
      plus[k][c] += h;
      minus[k][c] -= h;
      const double fd = (fit_work(dX, plus, G) - fit_work(dX, minus, G)) / (2.0 * h);
      const double an = Q[3 * c] * dX[k][0] + Q[3 * c + 1] * dX[k][1] + Q[3 * c + 2] * dX[k][2];
      EXPECT_NEAR(an, fd, 1e-8) << "bond " << k << " component " << c;
    }
}

// the part through n: the force on i is +dU/d(dx) of U = ks/2 |us|^2 at fixed strains
TEST(Conservative, ShearForceAtFixedStrainIsTheGradient)
{
  const double ei[NVOIGT] = {1.0e-2, -4.0e-3, 2.0e-3, 3.0e-3, -1.5e-3, 2.5e-3};
  const double ej[NVOIGT] = {-2.0e-3, 5.0e-3, 1.0e-3, -1.0e-3, 2.0e-3, 0.5e-3};
  const double l0 = 1.2, ks = 0.8;
  const Vec3 dx(0.9, 0.5, -0.4);
  auto energy = [&](const Vec3 &v) {
    const Vec3 n = v / v.norm();
    double us[3];
    shear_deformation(ei, ej, n.data(), l0, us);
    return spring_energy(ks, us[0] * us[0] + us[1] * us[1] + us[2] * us[2]);
  };
  const Vec3 n = dx / dx.norm();
  double T[3], F[3];
  const double Tn = bond_traction(ei, ej, n.data(), T);
  shear_force_at_fixed_strain(ei, ej, n.data(), T, Tn, dx.norm(), l0, ks, F);
  const double h = 1.0e-6;
  for (int c = 0; c < 3; c++) {
    Vec3 p = dx, m = dx;
    p[c] += h;
    m[c] -= h;
    EXPECT_NEAR(F[c], (energy(p) - energy(m)) / (2.0 * h), 1e-12) << "component " << c;
  }
}

TEST(CauchyBorn, HexPlaneStressAndStrain)
{
  const double a = 0.9, t = 0.25, V = std::sqrt(3.0) / 2 * a * a * t;
  const auto bonds = hex6(a);
  const double alpha = alpha_of(bonds, V);
  for (Model m : {PLANE_STRESS, PLANE_STRAIN})
    for (double nu : NUS) {
      const double E = 5.0;
      const Springs k = springs_from_elastic(E, nu, alpha, m);
      const Mat3 eps = test_strain(2);
      const double w = lattice_energy_density(bonds, k, eps, V);
      const double want = continuum_energy_density(lame_from_elastic(E, nu, m), eps);
      EXPECT_NEAR(w, want, 1e-12 * std::fabs(want)) << "nu " << nu << " model " << m;
    }
}

// Euler-Almansi strain of a homogeneous deformation x = F X, written from its definition
// e = (I - F^-T F^-1) / 2 (independently of almansi_strain)
static Mat3 almansi_of(const Mat3 &F)
{
  const Mat3 Finv = F.inverse();
  return 0.5 * (Mat3::Identity() - Finv.transpose() * Finv);
}

static Mat3 rotation(const Vec3 &axis, double angle)
{
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

TEST(StrainFit, ExactForAffineField)
{
  // the fit recovers the deformation gradient of an affine field exactly, so the strain is
  // the Almansi strain of F to round-off; to first order it is the small strain sym(G)
  Mat3 G;
  G << 1e-3, 2e-4, -3e-4, 5e-4, -1e-3, 7e-4, 1e-4, -2e-4, 4e-4;
  const Mat3 F = Mat3::Identity() + G;
  StrainFit fit;
  for (const auto &b : sc18(1.0)) add_bond(fit, b, G * b);
  bool ok;
  const Mat3 eps = solved(fit, 3, ok);
  ASSERT_TRUE(ok);
  EXPECT_LT((eps - almansi_of(F)).norm(), 1e-15);
  // second-order difference: |e - sym(G)| <= |G|^2 (here |G| ~ 2e-3)
  EXPECT_LT((eps - 0.5 * (G + G.transpose())).norm(), G.squaredNorm());
}

TEST(StrainFit, RotationOfAnyAngleIsStrainFree)
{
  // a rigid rotation by theta has a small strain of size 1 - cos(theta); the Almansi strain
  // is zero to round-off for every angle, and a rotated strained state gives the rotated strain
  for (double angle : {1e-4, 0.3, M_PI / 2, 2.5, M_PI}) {
    const Mat3 R = rotation(Vec3(0.3, -0.5, 0.8), angle);
    StrainFit fit;
    for (const auto &b : sc18(1.0)) add_bond(fit, b, R * b - b);
    bool ok;
    const Mat3 eps = solved(fit, 3, ok);
    ASSERT_TRUE(ok);
    EXPECT_LT(eps.norm(), 1e-14) << "angle " << angle;

    const Mat3 U = Mat3::Identity() + test_strain(3);    // stretch, then rotate
    StrainFit fit2;
    for (const auto &b : sc18(1.0)) add_bond(fit2, b, R * U * b - b);
    const Mat3 e2 = solved(fit2, 3, ok);
    const Mat3 e_unrotated = almansi_of(U);
    EXPECT_LT((e2 - R * e_unrotated * R.transpose()).norm(), 1e-14) << "angle " << angle;
  }
}

TEST(StrainFit, Exact2D)
{
  Mat3 G = Mat3::Zero();
  G.topLeftCorner<2, 2>() << 2e-3, -1e-3, 4e-4, 3e-4;
  StrainFit fit;
  for (const auto &b : hex6(1.0)) add_bond(fit, b, G * b);
  bool ok;
  Mat3 eps = solved(fit, 2, ok);
  ASSERT_TRUE(ok);
  Mat3 expect = almansi_of(Mat3::Identity() + G);
  expect(2, 2) = 0.0;    // out of plane: not fitted
  EXPECT_LT((eps - expect).norm(), 1e-15);
  // and an in-plane rotation by 100 degrees
  const Mat3 R = rotation(Vec3(0, 0, 1), 100.0 * M_PI / 180.0);
  StrainFit rot;
  for (const auto &b : hex6(1.0)) add_bond(rot, b, R * b - b);
  eps = solved(rot, 2, ok);
  ASSERT_TRUE(ok);
  EXPECT_LT(eps.norm(), 1e-14);
}

TEST(StrainFit, KeptInverseIsTheInverse)
{
  // the reference part of the fit kept between steps: A * A^-1 = I (3D and 2D, to round-off)
  StrainFit fit;
  for (const auto &b : sc18(1.0))
    add_bond(fit, Vec3(b.x() * 1.1, b.y() - 0.05 * b.z(), b.z()), Vec3::Zero());
  double Ainv[NVOIGT];
  ASSERT_TRUE(invert_fit_matrix(fit.A, fit.nbond, 3, Ainv));
  EXPECT_LT((voigt_to_strain(fit.A) * voigt_to_strain(Ainv) - Mat3::Identity()).norm(), 1e-14);
  StrainFit fit2;
  for (const auto &b : hex6(1.0))
    add_bond(fit2, Vec3(b.x(), 0.9 * b.y() + 0.1 * b.x(), 0.0), Vec3::Zero());
  ASSERT_TRUE(invert_fit_matrix(fit2.A, fit2.nbond, 2, Ainv));
  const Mat3 P = voigt_to_strain(fit2.A) * voigt_to_strain(Ainv);
  EXPECT_LT((P.topLeftCorner<2, 2>() - Eigen::Matrix2d::Identity()).norm(), 1e-14);
}

TEST(StrainFit, SingularCases)
{
  bool ok;
  StrainFit coplanar;    // all bonds in the xy plane: singular in 3D
  for (const auto &b : hex6(1.0)) add_bond(coplanar, b, Vec3(1e-3, 0, 0));
  EXPECT_EQ(solved(coplanar, 3, ok).norm(), 0.0);
  EXPECT_FALSE(ok);
  StrainFit collinear;    // bonds along x only: singular in 2D
  add_bond(collinear, Vec3(1, 0, 0), Vec3(1e-3, 0, 0));
  add_bond(collinear, Vec3(-1, 0, 0), Vec3(-1e-3, 0, 0));
  solved(collinear, 2, ok);
  EXPECT_FALSE(ok);
  solved(StrainFit(), 3, ok);
  EXPECT_FALSE(ok);
  StrainFit inverted;    // a neighbourhood mirrored through the particle: det F < 0
  for (const auto &b : sc18(1.0)) add_bond(inverted, b, -2.0 * b);
  EXPECT_EQ(solved(inverted, 3, ok).norm(), 0.0);
  EXPECT_FALSE(ok);
}

TEST(StrainFit, IllConditionedFitsAreSingularLatticeFitsAreNot)
{
  // every subset of a lattice's bonds whose fit passes the pivot test also passes the
  // condition test: lattice models are not affected by FIT_COND_MAX (sc 18 bonds: 2^18
  // subsets, the worst condition 30.2; hex 6 in 2D: 4.0)
  auto worst = [](const std::vector<Vec3> &bonds, int dim) {
    double cmax = 0.0;
    const int n = static_cast<int>(bonds.size());
    for (int mask = 1; mask < (1 << n); mask++) {
      double A[NVOIGT] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0}, Ainv[NVOIGT];
      int nb = 0;
      for (int k = 0; k < n; k++)
        if (mask >> k & 1) {
          add_reference(A, bonds[k].data());
          nb++;
        }
      if (!invert_fit_pivots(A, nb, dim, Ainv)) continue;
      EXPECT_TRUE(invert_fit_matrix(A, nb, dim, Ainv)) << "subset " << mask;
      cmax = std::max(cmax, frobenius_norm_voigt(A) * frobenius_norm_voigt(Ainv));
    }
    return cmax;
  };
  EXPECT_NEAR(worst(sc18(1.0), 3), 30.2, 0.1);
  EXPECT_NEAR(worst(hex6(1.0), 2), 4.0, 1e-9);
  // a plane of bonds lifted by 1 % out of it passes the pivot test but not the condition test
  // (condition ~1e4): its strain would be noise; 30 % stays a fit
  for (double lift : {0.01, 0.3}) {
    double A[NVOIGT] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0}, Ainv[NVOIGT];
    int nb = 0;
    for (const auto &b : hex6(1.0)) {
      const Vec3 v(b.x(), b.y(), nb % 2 ? lift : -lift);
      add_reference(A, v.data());
      nb++;
    }
    EXPECT_TRUE(invert_fit_pivots(A, nb, 3, Ainv));
    EXPECT_EQ(invert_fit_matrix(A, nb, 3, Ainv), lift > 0.1) << "lift " << lift;
  }
}

TEST(Springs, ShearDeformationIsTangential)
{
  const Mat3 eps = test_strain(3);
  const Vec3 n = Vec3(1, 2, -2).normalized();
  const Vec3 us = shear_of(eps, n, 2.0);
  EXPECT_NEAR(us.dot(n), 0.0, 1e-18);
  EXPECT_GT(us.norm(), 1e-4);
  Mat3 axial = 1e-3 * n * n.transpose();    // pure stretch along the bond: no shear
  EXPECT_LT(shear_of(axial, n, 2.0).norm(), 1e-18);
  // the bond strain is the mean of the two particles' strains
  double ei[NVOIGT], ej[NVOIGT], zero[NVOIGT] = {0, 0, 0, 0, 0, 0};
  strain_to_voigt(eps, ei);
  strain_to_voigt(2.0 * eps, ej);
  Vec3 mixed, half;
  shear_deformation(zero, ej, n.data(), 2.0, mixed.data());
  shear_deformation(ei, zero, n.data(), 2.0, half.data());
  EXPECT_LT((mixed - us).norm(), 1e-18);
  EXPECT_LT((2.0 * half - us).norm(), 1e-18);
  EXPECT_DOUBLE_EQ(normal_deformation(1.25, 1.0), 0.25);
}

TEST(Springs, BondForceIsNormalPlusShearSpring)
{
  // intact_bond_force() folds ks us into two scalars and works on the bond vector dx, not on
  // n: it must equal fn n + ks us with us of shear_deformation(), to round-off (relative
  // 1e-14), for different strains at the two ends and bond vectors of different lengths
  double ei[NVOIGT], ej[NVOIGT];
  strain_to_voigt(test_strain(3), ei);
  strain_to_voigt(-0.7 * test_strain(3).transpose() * test_strain(3) + 0.3 * test_strain(3), ej);
  for (const Vec3 &dx : {Vec3(1, 2, -2), Vec3(0, 0, 1e-3), Vec3(-0.3, 0.9, 0.1)}) {
    const Vec3 n = dx.normalized();
    const double l0 = 1.7, kn = 3.1, ks = -0.8, fn = kn * 2.5e-3;
    Vec3 us;
    shear_deformation(ei, ej, n.data(), l0, us.data());
    const Vec3 expect = fn * n + ks * us;
    const BondVector v = bond_vector(dx[0], dx[1], dx[2]);
    EXPECT_NEAR(v.r, dx.norm(), 1e-15 * dx.norm());
    EXPECT_NEAR(v.rinv * dx.norm(), 1.0, 1e-15);
    EXPECT_NEAR(v.rinv2 * dx.squaredNorm(), 1.0, 1e-15);
    double Tu[3];
    const double Tnu = bond_traction(ei, ej, v.dx, Tu);
    Vec3 F;
    intact_bond_force(fn, ks, l0, v, Tu, Tnu, F.data());
    EXPECT_LT((F - expect).norm(), 1e-14 * expect.norm());
    EXPECT_GT((ks * us).norm(), 1e-3 * expect.norm());    // the shear part is not negligible
  }
}

TEST(Springs, BondLawForceOfEachShearForm)
{
  // BondLaw::force(), as the force pass calls it, against independent forms: without shear
  // springs and with the conservative form (at fixed strains), the gradient of the bond's
  // energy BondLaw::energy() with respect to dx = x_j - x_i (central differences, h 1e-6:
  // error ~h^2 times third derivatives of order 1, so 1e-9 absolute); the paper's form
  // fn n + ks us; a broken bond only its compression contact
  const double ei[NVOIGT] = {1.0e-2, -4.0e-3, 2.0e-3, 3.0e-3, -1.5e-3, 2.5e-3};
  const double ej[NVOIGT] = {-2.0e-3, 5.0e-3, 1.0e-3, -1.0e-3, 2.0e-3, 0.5e-3};
  const BondLaw law = {3.1, 0.8, UNBREAKABLE, UNBREAKABLE, FAIL_NORMAL};
  const double l0 = 1.2;
  auto energy = [&](const Vec3 &v, bool shear, bool intact) {
    const Vec3 n = v / v.norm();
    double us[3] = {0.0, 0.0, 0.0};
    if (shear) shear_deformation(ei, ej, n.data(), l0, us);
    return law.energy(intact, normal_deformation(v.norm(), l0), length2(us));
  };
  for (const Vec3 &dx : {Vec3(0.9, 0.5, -0.4), Vec3(0.3, -0.2, 0.8)}) {    // stretched, compressed
    const Vec3 n = dx / dx.norm();
    const double r = dx.norm(), un = normal_deformation(r, l0);
    const BondVector v = bond_vector(dx[0], dx[1], dx[2]);
    double Tu[3];
    const double Tnu = bond_traction(ei, ej, v.dx, Tu);
    Vec3 Foff, Fcons, Fpaper, Fbroken;
    law.force<SHEAR_OFF>(true, un, v, l0, ei, ej, Tu, Tnu, Foff.data());
    law.force<SHEAR_CONSERVATIVE>(true, un, v, l0, ei, ej, Tu, Tnu, Fcons.data());
    law.force<SHEAR_PAPER>(true, un, v, l0, ei, ej, Tu, Tnu, Fpaper.data());
    law.force<SHEAR_PAPER>(false, un, v, l0, ei, ej, Tu, Tnu, Fbroken.data());
    const double h = 1.0e-6;
    for (int c = 0; c < 3; c++) {
      Vec3 p = dx, m = dx;
      p[c] += h;
      m[c] -= h;
      EXPECT_NEAR(Foff[c], (energy(p, false, true) - energy(m, false, true)) / (2.0 * h), 1e-9);
      EXPECT_NEAR(Fcons[c], (energy(p, true, true) - energy(m, true, true)) / (2.0 * h), 1e-9);
      EXPECT_NEAR(Fbroken[c], (energy(p, true, false) - energy(m, true, false)) / (2.0 * h), 1e-9);
    }
    Vec3 us;
    shear_deformation(ei, ej, n.data(), l0, us.data());
    EXPECT_LT((Fpaper - (law.kn * un * n + law.ks * us)).norm(), 1e-14 * Fpaper.norm());
    EXPECT_EQ(Fbroken.norm() == 0.0, un > 0.0);    // a contact only in compression
  }
}

TEST(Springs, LawRowsReadTheBondsEntries)
{
  // a particle's rows give the law of its pair with the partner's type, and with the surface
  // correction the entry of the partner's type and the bond's code
  const int ntypes = 3;
  std::vector<double> kn(ntypes), ks(ntypes), Un(ntypes), Us(ntypes);
  std::vector<double> kns(ntypes * NSURFACE_CODES), kss(ntypes * NSURFACE_CODES);
  for (int t = 0; t < ntypes; t++) {
    kn[t] = 1.0 + t, ks[t] = 10.0 + t, Un[t] = 100.0 + t, Us[t] = 1000.0 + t;
    for (int c = 0; c < NSURFACE_CODES; c++) {
      kns[NSURFACE_CODES * t + c] = -(t + 0.1 * c);
      kss[NSURFACE_CODES * t + c] = -(10 + t + 0.1 * c);
    }
  }
  const LawRows rows = {kn.data(),  ks.data(),  Un.data(),        Us.data(),
                        kns.data(), kss.data(), FAIL_NORMAL_SHEAR};
  const BondLaw plain = rows.law<true, false>(2, 5), noshear = rows.law<false, false>(2, 5),
                mirror = rows.law<true, true>(2, 5);
  EXPECT_EQ(plain.kn, 3.0);
  EXPECT_EQ(plain.ks, 12.0);
  EXPECT_EQ(noshear.ks, 0.0);
  EXPECT_EQ(mirror.kn, kns[NSURFACE_CODES * 2 + 5]);
  EXPECT_EQ(mirror.ks, kss[NSURFACE_CODES * 2 + 5]);
  EXPECT_EQ(mirror.Un, 102.0);
  EXPECT_EQ(mirror.Us, 1002.0);
  EXPECT_EQ(mirror.failure, FAIL_NORMAL_SHEAR);
}

TEST(Failure, NormalAndShearCriteria)
{
  const BondLaw normal = {2.0, 1.0, 1.0, 2.0, FAIL_NORMAL},
                both = {2.0, 1.0, 1.0, 2.0, FAIL_NORMAL_SHEAR};
  EXPECT_FALSE(normal.fails(0.9, 5.0 * 5.0, 1.0));    // shear ignored by default
  EXPECT_TRUE(normal.fails(1.1, 0.0, 1.0));
  EXPECT_TRUE(both.fails(0.9, 2.1 * 2.1, 1.0));
  EXPECT_FALSE(both.fails(0.9, 1.9 * 1.9, 1.0));
  const BondLaw never = {2.0, 1.0, UNBREAKABLE, UNBREAKABLE, FAIL_NORMAL_SHEAR};
  EXPECT_FALSE(never.fails(1.0e30, 1.0e60, 1.0));
  EXPECT_FALSE(normal.fails(-5.0, 0.0, 1.0));    // compression never breaks
  // a bond's strength factor scales both ultimate deformations
  EXPECT_FALSE(both.fails(1.4, 2.9 * 2.9, 1.5));
  EXPECT_TRUE(both.fails(1.6, 0.0, 1.5));
  EXPECT_TRUE(both.fails(1.4, 3.1 * 3.1, 1.5));
  EXPECT_EQ(normal_fails(2.1, 1.0, 1.0), normal.fails(normal_deformation(2.1, 1.0), 0.0, 1.0));
}

// the load ratio is 1 exactly where the failure test turns (the larger of the criteria's
// ratios, both scaled by the strength factor), 0 for an unbreakable bond
TEST(Failure, LoadRatioIsOneAtFailure)
{
  const BondLaw normal = {2.0, 1.0, 0.5, 2.0, FAIL_NORMAL},
                both = {2.0, 1.0, 0.5, 2.0, FAIL_NORMAL_SHEAR};
  EXPECT_DOUBLE_EQ(normal.load_ratio(0.25, 9.0, 1.0), 0.5);    // shear ignored by default
  EXPECT_DOUBLE_EQ(normal.load_ratio(0.25, 0.0, 2.0), 0.25);
  EXPECT_DOUBLE_EQ(normal.load_ratio(-0.25, 0.0, 1.0), -0.5);    // compressed
  EXPECT_DOUBLE_EQ(both.load_ratio(0.25, 3.0 * 3.0, 1.0), 1.5);
  EXPECT_DOUBLE_EQ(both.load_ratio(0.45, 1.0 * 1.0, 1.0), 0.9);
  EXPECT_DOUBLE_EQ(both.load_ratio(0.25, 3.0 * 3.0, 2.0), 0.75);
  for (double lambda : {0.5, 1.0, 1.7})
    for (double un : {0.1, 0.4, 0.9})
      for (double us : {0.5, 1.5, 3.5}) {
        const double r = both.load_ratio(un, us * us, lambda);
        EXPECT_EQ(r > 1.0, both.fails(un, us * us, lambda)) << un << " " << us << " " << lambda;
      }
  const BondLaw never = {2.0, 1.0, UNBREAKABLE, UNBREAKABLE, FAIL_NORMAL_SHEAR};
  EXPECT_EQ(never.load_ratio(1.0e3, 1.0e6, 1.0), 0.0);
}

// a break releases the springs' energy less the contact's: all of it in tension, none of the
// normal spring's in compression (the contact keeps it), the shear spring's always; the
// contact's force is the derivative of its energy, and nothing in tension
TEST(Failure, ReleasedEnergyIsIntactLessContact)
{
  const BondLaw law = {3.0, -0.7, 0.1, 0.2, FAIL_NORMAL_SHEAR};
  for (double un : {0.25, 1.0e-3, 0.0, -2.0e-3, -0.4})
    for (double us2 : {0.0, 4.0e-4}) {
      const double intact = law.intact_energy(un, us2), contact = law.contact_energy(un);
      EXPECT_NEAR(law.released_energy(un, us2), intact - contact, 1e-15 * std::fabs(intact));
      EXPECT_EQ(contact, un < 0.0 ? spring_energy(law.kn, un * un) : 0.0);
      const double h = 1.0e-7;
      const double dE = (law.contact_energy(un + h) - law.contact_energy(un - h)) / (2 * h);
      if (std::fabs(un) > h) EXPECT_NEAR(law.contact_force(un), dE, 1e-7 * law.kn);
    }
  EXPECT_DOUBLE_EQ(law.released_energy(0.25, 0.0), 0.5 * 3.0 * 0.25 * 0.25);
  EXPECT_DOUBLE_EQ(law.released_energy(-0.25, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(law.released_energy(-0.25, 0.01), 0.5 * -0.7 * 0.01);
}

// the force pass forms |us|^2 from the traction: the same number as from shear_deformation()
TEST(Springs, ShearFromTractionIsTheShearDeformation)
{
  double ei[NVOIGT], ej[NVOIGT];
  strain_to_voigt(test_strain(3), ei);
  strain_to_voigt(0.3 * test_strain(3).transpose() * test_strain(3) + 2.0 * test_strain(3), ej);
  const Vec3 n = Vec3(0.3, -0.2, 0.9).normalized();
  Vec3 us;
  shear_deformation(ei, ej, n.data(), 1.3, us.data());
  double T[3];
  const double Tn = bond_traction(ei, ej, n.data(), T);
  EXPECT_EQ(shear2_from_traction(T, Tn, n.data(), 1.3), length2(us.data()));
  EXPECT_GT(us.squaredNorm(), 1e-8);
  // and from the traction of the bond vector (the force pass's Tu, Tnu), to round-off: 1e-14
  // relative, a few operations of 1e-16 each on terms of the size of the result
  const Vec3 dx = 0.37 * n;
  const BondVector v = bond_vector(dx[0], dx[1], dx[2]);
  double Tu[3], nv[3], Tv[3];
  const double Tnu = bond_traction(ei, ej, v.dx, Tu);
  const double Tnv = traction_of_unit(v, Tu, Tnu, nv, Tv);
  EXPECT_NEAR(shear2_from_traction(Tv, Tnv, nv, 1.3), length2(us.data()),
              1e-14 * length2(us.data()));
}

// the fracture energy per crack area of the sc lattice: the energy of its springs at failure,
// k_n Un^2 / 2, times the bonds crossing a unit area of a plane (normal x: sum of b.x / V over
// the bond directions with b.x > 0); the scaling laws of a calibrated Un against it
TEST(Failure, SizeScalingOfTheUltimateDeformation)
{
  const double E = 4.1e9, nu = 0.19, Un0 = 11.708e-6, d0 = 1.0e-3;
  const auto fracture_energy = [&](double a, UnScaling law) {
    const auto bonds = sc18(a);
    const double V = a * a * a;
    double crossing = 0.0;    // bonds per area (1/m^2)
    for (const auto &b : bonds)
      if (b.x() > 0.0) crossing += b.x() / V;
    const double kn = springs_from_elastic(E, nu, alpha_of(bonds, V), SOLID3D).kn;
    const double Un = scaled_ultimate(Un0, d0, a, law);
    return crossing * 0.5 * kn * Un * Un;    // J/m^2
  };
  for (auto law : {SCALE_STRAIN, SCALE_ENERGY})
    EXPECT_DOUBLE_EQ(scaled_ultimate(Un0, d0, d0, law), Un0);
  const double G1 = fracture_energy(d0, SCALE_ENERGY), S1 = fracture_energy(d0, SCALE_STRAIN);
  for (double a : {0.5e-3, 0.25e-3, 2.0e-3}) {
    EXPECT_NEAR(fracture_energy(a, SCALE_ENERGY) / G1, 1.0, 1e-12);       // energy: constant
    EXPECT_NEAR(fracture_energy(a, SCALE_STRAIN) / S1, a / d0, 1e-12);    // strain: ~ d
    EXPECT_NEAR(scaled_ultimate(Un0, d0, a, SCALE_STRAIN) / a, Un0 / d0, 1e-12 * Un0 / d0);
  }
}

// ultimate deformation: one Un for every bond; ultimate strain: a bond of length l0 stretched
// along its axis by the strain e (un = e l0) fails at e = Un / d whatever l0
TEST(Failure, UltimateLengthFactor)
{
  const double Un = 2.0e-4, d = 1.0e-3;
  for (double l0 : {0.9e-3, 1.0e-3, 1.7e-3, 2.5e-3}) {
    EXPECT_EQ(ultimate_length_factor(ULTIMATE_DEFORMATION, l0, d), 1.0);
    const double limit = Un * ultimate_length_factor(ULTIMATE_STRAIN, l0, d);
    EXPECT_NEAR(limit / l0, Un / d, 1e-15 * Un / d);
    EXPECT_FALSE(normal_fails(l0 * (1.0 + 0.999 * Un / d), l0, limit));
    EXPECT_TRUE(normal_fails(l0 * (1.0 + 1.001 * Un / d), l0, limit));
  }
  EXPECT_EQ(ultimate_length_factor(ULTIMATE_STRAIN, d, d), 1.0);
}

TEST(Contact, CompressionOnly)
{
  EXPECT_EQ(contact_deformation(0.3), 0.0);
  EXPECT_EQ(contact_deformation(-0.3), -0.3);
}

TEST(Damping, SignConvention)
{
  EXPECT_DOUBLE_EQ(damping_force(-2.0, 1.0, 0.5), -1.0);    // opposes the motion
  EXPECT_DOUBLE_EQ(damping_force(-2.0, -1.0, 0.5), 1.0);
  EXPECT_EQ(damping_force(3.0, 0.0, 0.5), 0.0);    // sgn(0) = 0
}

TEST(TimeStep, ChainIsExact)
{
  // a 1D chain with nearest-neighbour springs k: omega_max = 2 sqrt(k/m), dt_crit = sqrt(m/k)
  const double m = 2.0, k = 8.0;
  EXPECT_DOUBLE_EQ(critical_timestep(m, k, 0.0, 2), std::sqrt(m / k));
  // the larger of kn and |ks| counts (negative ks for nu > 1/4)
  EXPECT_DOUBLE_EQ(critical_timestep(m, 1.0, -4.0, 1), std::sqrt(2.0 * m / 4.0));
}

TEST(Weibull, Seeded)
{
  EXPECT_NE(point_uniform(17, 4, 3, 99), point_uniform(17, 4, 3, 100));
  EXPECT_NE(point_uniform(17, 4, 3, 99), point_uniform(17, 3, 4, 99));
  EXPECT_EQ(point_uniform(-2, 4, 3, 99), point_uniform(-2, 4, 3, 99));
}

TEST(Weibull, KolmogorovSmirnov)
{
  // the factors of 40,000 bond midpoints of a lattice-like pattern follow F(x) = 1 - exp(-x^m):
  // the Kolmogorov-Smirnov distance stays below 1.63 / sqrt(N), the 1 % critical value
  for (double m : {1.5, 5.0, 12.0}) {
    std::vector<double> v;
    for (std::int64_t i = 0; i < 20; i++)
      for (std::int64_t j = 0; j < 20; j++)
        for (std::int64_t k = 0; k < 100; k++)
          v.push_back(
              weibull_from_uniform(point_uniform(333333 * i, 500000 * j, 666667 * k, 7), m));
    std::sort(v.begin(), v.end());
    double dmax = 0.0;
    const double n = v.size();
    for (size_t k = 0; k < v.size(); k++) {
      const double F = 1.0 - std::exp(-std::pow(v[k], m));
      dmax = std::max({dmax, std::fabs(F - k / n), std::fabs(F - (k + 1) / n)});
    }
    EXPECT_LT(dmax, 1.63 / std::sqrt(n)) << "m " << m;
  }
}

// the cell of a lattice: an orthogonal cell's volume is the product of its edges, a rotation or
// a shear of the cell (edges plus multiples of the others) keeps it; in 2D the xy area
TEST(Geometry, CellMeasureIsInvariant)
{
  const double a = 1.3, b = 0.7, c = 2.1;
  double e[3][3] = {{a, 0, 0}, {0, b, 0}, {0, 0, c}};
  EXPECT_DOUBLE_EQ(cell_measure(e, 3), a * b * c);
  EXPECT_DOUBLE_EQ(cell_measure(e, 2), a * b);
  const Mat3 R = Eigen::AngleAxisd(0.7, Vec3(1, -2, 0.5).normalized()).toRotationMatrix();
  const Mat3 Rz = Eigen::AngleAxisd(-1.1, Vec3::UnitZ()).toRotationMatrix();
  double r[3][3], rz[3][3];
  for (int k = 0; k < 3; k++) {
    const Vec3 v = Vec3(e[k][0], e[k][1], e[k][2]) + (k == 1 ? 0.4 : 0.0) * Vec3(a, 0, 0);
    const Vec3 w = R * v, wz = Rz * v;
    for (int d = 0; d < 3; d++) r[k][d] = w[d], rz[k][d] = wz[d];
  }
  EXPECT_NEAR(cell_measure(r, 3), a * b * c, 1e-14 * a * b * c);
  EXPECT_NEAR(cell_measure(rz, 2), a * b, 1e-14 * a * b);
}

TEST(Cracks, PolygonAgreesWithParallelogram)
{
  // a parallelogram given as a 4-vertex polygon cuts exactly the segments the parallelogram
  // test cuts (random segments; ties on the boundary have probability zero)
  const double c[3] = {0.2, -0.1, 0.3}, u[3] = {1.0, 0.3, -0.2}, v[3] = {-0.1, 0.8, 0.5};
  const double poly[12] = {c[0],
                           c[1],
                           c[2],
                           c[0] + u[0],
                           c[1] + u[1],
                           c[2] + u[2],
                           c[0] + u[0] + v[0],
                           c[1] + u[1] + v[1],
                           c[2] + u[2] + v[2],
                           c[0] + v[0],
                           c[1] + v[1],
                           c[2] + v[2]};
  std::uint64_t state = 12345;
  auto uniform = [&state]() {
    state = splitmix64(state);
    return (state >> 11) * 0x1.0p-53 * 3.0 - 1.0;
  };
  int ncross = 0;
  for (int k = 0; k < 20000; k++) {
    const double p[3] = {uniform(), uniform(), uniform()}, q[3] = {uniform(), uniform(), uniform()};
    const bool a = crosses_parallelogram(p, q, c, u, v);
    ASSERT_EQ(a, crosses_polygon(p, q, poly, 4, polygon_normal(poly, 4))) << "segment " << k;
    ncross += a;
  }
  EXPECT_GT(ncross, 1000);
  // a triangle: the segment through its centroid crosses, one beside it does not
  const double tri[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const double p1[3] = {0.3, 0.3, -1}, q1[3] = {0.3, 0.3, 1}, p2[3] = {0.8, 0.8, -1},
               q2[3] = {0.8, 0.8, 1};
  EXPECT_TRUE(crosses_polygon(p1, q1, tri, 3, polygon_normal(tri, 3)));
  EXPECT_FALSE(crosses_polygon(p2, q2, tri, 3, polygon_normal(tri, 3)));
}

TEST(FitTable, SharedEntriesAreEachParticlesOwnInverse)
{
  // bitwise equal fit matrices share one entry, which is exactly (bit for bit) the inverse of
  // each one's own A; different A, bond counts or dimensions get different entries
  auto fit_of = [](const std::vector<Vec3> &bonds, int skip) {
    StrainFit fit;
    for (size_t k = 0; k < bonds.size(); k++)
      if (static_cast<int>(k) != skip) fit.add(bonds[k].data(), bonds[k].data());
    return fit;
  };
  FitTable table;
  const std::vector<Vec3> b = sc18(1.0);
  const StrainFit bulk = fit_of(b, -1), face = fit_of(b, 3), face2 = fit_of(b, 4);
  const int id = table.find_or_add(bulk.A, bulk.nbond, 3);
  const int idface = table.find_or_add(face.A, face.nbond, 3);
  const int idface2 = table.find_or_add(face2.A, face2.nbond, 3);
  EXPECT_EQ(table.find_or_add(bulk.A, bulk.nbond, 3), id);    // through the hash, not the last one
  EXPECT_EQ(table.find_or_add(bulk.A, bulk.nbond, 3), id);    // the last one again
  EXPECT_NE(idface, id);
  EXPECT_NE(idface2, idface);
  EXPECT_EQ(table.size(), 3);
  EXPECT_EQ(table.nbond(id), 18);
  EXPECT_EQ(table.nbond(idface), 17);
  for (const auto &[fit, entry] : {std::make_pair(bulk, id), std::make_pair(face, idface)}) {
    double own[NVOIGT];
    ASSERT_TRUE(invert_fit_matrix(fit.A, fit.nbond, 3, own));
    for (int k = 0; k < NVOIGT; k++) EXPECT_EQ(table.inverse(entry)[k], own[k]);
  }
  // the same A with another bond count or dimension is another entry
  EXPECT_NE(table.find_or_add(bulk.A, bulk.nbond + 1, 3), id);
  const std::vector<Vec3> h = hex6(1.0);
  const StrainFit plane = fit_of(h, -1);
  const int id2d = table.find_or_add(plane.A, plane.nbond, 2);
  EXPECT_EQ(table.find_or_add(plane.A, plane.nbond, 3), FitTable::SINGULAR);    // coplanar in 3D
  EXPECT_GE(id2d, 0);
  EXPECT_EQ(table.find_or_add(plane.A, plane.nbond, 2), id2d);
  table.clear();
  EXPECT_EQ(table.size(), 0);
  EXPECT_EQ(table.find_or_add(face.A, face.nbond, 3), 0);
}

// checksums of restart records and of per-atom data (dlsm_checksum.h)

TEST(Checksum, Fnv1aReferenceValues)
{
  // the published FNV-1a 64 test vectors: "" and "a"
  EXPECT_EQ(DLSM::fnv1a("", 0), 0xcbf29ce484222325ULL);
  EXPECT_EQ(DLSM::fnv1a("a", 1), 0xaf63dc4c8601ec8cULL);
}

TEST(Checksum, EveryFlippedBitOfARecordIsSeen)
{
  std::vector<double> rec = {20261216.0, 1.0, 18.0, 0.0, 1.0, 3.0, -0.5, 0.25, 0.0};
  DLSM::seal(rec.data(), (int) rec.size());
  ASSERT_TRUE(DLSM::sealed(rec.data(), (int) rec.size()));
  auto *bytes = reinterpret_cast<unsigned char *>(rec.data());
  for (size_t b = 0; b < rec.size() * sizeof(double); b++)
    for (int bit = 0; bit < 8; bit++) {
      bytes[b] ^= 1u << bit;
      EXPECT_FALSE(DLSM::sealed(rec.data(), (int) rec.size())) << "byte " << b << " bit " << bit;
      bytes[b] ^= 1u << bit;
    }
}

TEST(Checksum, SetChecksumIgnoresOrderAndSplit)
{
  // the sum of set_term over records: the same for any order and any split into partial sums
  // (ranks); a changed record changes it
  std::vector<std::uint64_t> rec;
  for (int k = 0; k < 50; k++) {
    const double v = 0.1 * k - 2.0;
    rec.push_back(DLSM::fnv1a(&v, sizeof v));
  }
  std::uint64_t all = 0, part1 = 0, part2 = 0, reversed = 0;
  for (size_t k = 0; k < rec.size(); k++) {
    all += DLSM::set_term(rec[k]);
    (k % 3 ? part1 : part2) += DLSM::set_term(rec[k]);
    reversed += DLSM::set_term(rec[rec.size() - 1 - k]);
  }
  EXPECT_EQ(all, part1 + part2);
  EXPECT_EQ(all, reversed);
  rec[7] ^= 1;
  std::uint64_t changed = 0;
  for (auto h : rec) changed += DLSM::set_term(h);
  EXPECT_NE(all, changed);
}

// DLSM_KERNEL's values: auto (or none) picks the AVX2 path only where the CPU has it, scalar
// always the scalar one, anything else is refused
TEST(Kernel, RequestPicksAPathTheCpuRuns)
{
  EXPECT_EQ(DLSM::kernel_for_request(nullptr, true), DLSM::KERNEL_AVX2);
  EXPECT_EQ(DLSM::kernel_for_request("auto", true), DLSM::KERNEL_AVX2);
  EXPECT_EQ(DLSM::kernel_for_request(nullptr, false), DLSM::KERNEL_SCALAR);
  EXPECT_EQ(DLSM::kernel_for_request("auto", false), DLSM::KERNEL_SCALAR);
  EXPECT_EQ(DLSM::kernel_for_request("scalar", true), DLSM::KERNEL_SCALAR);
  EXPECT_EQ(DLSM::kernel_for_request("scalar", false), DLSM::KERNEL_SCALAR);
  EXPECT_EQ(DLSM::kernel_for_request("avx2", true), -1);
  EXPECT_EQ(DLSM::kernel_for_request("", true), -1);
  EXPECT_EQ(DLSM::kernel_for_request("Scalar", false), -1);
}

#if DLSM_HAVE_VECTOR_TYPES
// the AVX2 path's current sum by rows in two sets (DLSM::CurrentSumRows) is the scalar path's
// D = sum dx (x) dX (DLSM::add_current) to round-off: 18 bonds of length ~1 and displacements
// ~1e-3, each entry of D a sum of 18 products of size <= 1, so 18 roundings of ~1e-16: 1e-14
// absolute. Its three ways of adding a bond (from dx or from the positions, alternating by
// count or by the caller) give the same numbers, bit for bit
TEST(Kernel, CurrentSumByRowsIsTheFitsSum)
{
  std::vector<double> e, dx;    // table entries (dX, l0) and current vectors
  const double xi[3] = {3.25, -1.5, 0.75};
  std::vector<double> xj;
  for (int b = 0; b < 18; b++) {
    const Vec3 d(std::cos(0.7 * b), std::sin(1.3 * b), std::cos(2.1 * b + 0.4));
    const Vec3 u = 1.0e-3 * Vec3(std::sin(b + 0.3), std::cos(3.0 * b), std::sin(0.5 * b));
    for (int k = 0; k < 3; k++) e.push_back(d[k]);
    e.push_back(d.norm());
    for (int k = 0; k < 3; k++) {
      xj.push_back(xi[k] + d[k] + u[k]);
      dx.push_back(xj.back() - xi[k]);
    }
  }
  double Dscalar[9] = {0.0}, Dadd[9], Dpairs[9], Dfrom[9];
  DLSM::CurrentSumRows byadd, bypairs, byfrom;
  DLSM::CurrentSumRows::v4d xiv[3];
  DLSM::CurrentSumRows::broadcast(xi, xiv);
  for (int b = 0; b < 18; b++) {
    add_current(Dscalar, &dx[3 * b], &e[4 * b]);
    byadd.add<true>(&dx[3 * b], &e[4 * b]);
    if (b % 2)
      bypairs.add_to<1, false>(&dx[3 * b], &e[4 * b]),
          byfrom.add_from<1, true>(&xj[3 * b], xiv, &e[4 * b]);
    else
      bypairs.add_to<0, false>(&dx[3 * b], &e[4 * b]),
          byfrom.add_from<0, true>(&xj[3 * b], xiv, &e[4 * b]);
  }
  byadd.sum(Dadd);
  bypairs.sum(Dpairs);
  byfrom.sum(Dfrom);
  for (int c = 0; c < 9; c++) {
    EXPECT_NEAR(Dadd[c], Dscalar[c], 1e-14);
    EXPECT_EQ(Dpairs[c], Dadd[c]);
    EXPECT_EQ(Dfrom[c], Dadd[c]);
  }
  EXPECT_GT(std::fabs(Dscalar[0]), 1.0);    // (a sum of size ~ the bonds, not of zeros)
}
#endif
