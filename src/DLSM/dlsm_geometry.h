/* -*- c++ -*- ----------------------------------------------------------
   DLSM package for LAMMPS: the distinct lattice spring model.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Geometry without LAMMPS: which bonds a pre-existing crack cuts
   (dlsm_crack), and the size of a lattice's unit cell (the volume per
   particle). Lengths in distance units.
------------------------------------------------------------------------- */

#ifndef LMP_DLSM_GEOMETRY_H
#define LMP_DLSM_GEOMETRY_H

#include <Eigen/Dense>

#include <cmath>

namespace DLSM {

using Vec3 = Eigen::Vector3d;

/* pre-existing cracks: does the bond segment p -> q cross a crack?
   A crossing is strict: a segment that only touches the crack, or lies in
   its plane, does not cross it (place cracks between lattice planes).   */

// 2D segment a -> b (x, y; in 3D through the whole thickness: z is ignored)
inline bool crosses_segment(const double *p, const double *q, const double *a, const double *b)
{
  auto orient = [](const double *o, const double *u, const double *v) {
    return (u[0] - o[0]) * (v[1] - o[1]) - (u[1] - o[1]) * (v[0] - o[0]);
  };
  const double d1 = orient(a, b, p), d2 = orient(a, b, q);
  const double d3 = orient(p, q, a), d4 = orient(p, q, b);
  return d1 * d2 < 0.0 && d3 * d4 < 0.0;
}

// 3D planar parallelogram with corner c and edge vectors u, v
inline bool crosses_parallelogram(const double *p, const double *q, const double *c,
                                  const double *u, const double *v)
{
  const Vec3 P(p[0], p[1], p[2]), Q(q[0], q[1], q[2]), C(c[0], c[1], c[2]);
  const Vec3 U(u[0], u[1], u[2]), V(v[0], v[1], v[2]);
  const Vec3 nrm = U.cross(V);
  const double sp = (P - C).dot(nrm), sq = (Q - C).dot(nrm);
  if (!(sp * sq < 0.0)) return false;
  const Vec3 X = P + (sp / (sp - sq)) * (Q - P) - C;    // where the segment meets the plane
  // X = a U + b V with 0 < a, b < 1 (solve in the plane by the normal equations)
  const double uu = U.dot(U), uv = U.dot(V), vv = V.dot(V), xu = X.dot(U), xv = X.dot(V);
  const double det = uu * vv - uv * uv;
  const double a = (xu * vv - xv * uv) / det, b = (xv * uu - xu * uv) / det;
  return a > 0.0 && a < 1.0 && b > 0.0 && b < 1.0;
}

/* normal of a polygon with nv vertices (x y z each, in order) by Newell's method, robust for
   any simple polygon; its length is twice the area of a planar one                         */
inline Vec3 polygon_normal(const double *verts, int nv)
{
  Vec3 nrm = Vec3::Zero();
  for (int k = 0; k < nv; k++) {
    const double *a = verts + 3 * k, *b = verts + 3 * ((k + 1) % nv);
    nrm[0] += (a[1] - b[1]) * (a[2] + b[2]);
    nrm[1] += (a[2] - b[2]) * (a[0] + b[0]);
    nrm[2] += (a[0] - b[0]) * (a[1] + b[1]);
  }
  return nrm;
}

/* 3D planar polygon with nv vertices (x y z each, in order, coplanar) and normal nrm
   (polygon_normal()): the segment crosses the polygon's plane strictly between p and q at a
   point inside the polygon (even-odd rule, in the plane projected along the normal's largest
   component)                                                                               */
inline bool crosses_polygon(const double *p, const double *q, const double *verts, int nv,
                            const Vec3 &nrm)
{
  if (nv < 3) return false;
  const Vec3 P(p[0], p[1], p[2]), Q(q[0], q[1], q[2]), C(verts[0], verts[1], verts[2]);
  const double sp = (P - C).dot(nrm), sq = (Q - C).dot(nrm);
  if (!(sp * sq < 0.0)) return false;
  const Vec3 X = P + (sp / (sp - sq)) * (Q - P);
  int drop = 0;
  if (std::fabs(nrm[1]) > std::fabs(nrm[drop])) drop = 1;
  if (std::fabs(nrm[2]) > std::fabs(nrm[drop])) drop = 2;
  const int u = (drop + 1) % 3, v = (drop + 2) % 3;
  bool inside = false;
  for (int k = 0, l = nv - 1; k < nv; l = k++) {
    const double *a = verts + 3 * k, *b = verts + 3 * l;
    if ((a[v] > X[v]) != (b[v] > X[v]) &&
        X[u] < (b[u] - a[u]) * (X[v] - a[v]) / (b[v] - a[v]) + a[u])
      inside = !inside;
  }
  return inside;
}

/* the area (dim 2: of the cell's first two edges in the xy plane) or volume (dim 3) of a cell
   with edge vectors e[0], e[1], e[2] (distance^2 or distance^3)                           */
inline double cell_measure(const double e[3][3], int dim)
{
  if (dim == 2) return std::fabs(e[0][0] * e[1][1] - e[0][1] * e[1][0]);
  return std::fabs(e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
                   e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
                   e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]));
}

}    // namespace DLSM

#endif
