/* -*- c++ -*- ----------------------------------------------------------
   DLSM package for LAMMPS: the distinct lattice spring model.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   The instruction-set paths of the two passes' kernels. The build is
   portable (no -march): the scalar path is the code every x86-64 (or
   other) CPU runs. On x86-64 with GCC or Clang each kernel is compiled a
   second time for AVX2 with FMA (a function attribute: the kernel's body
   is inlined into a copy with that target, nothing else is), and the copy
   runs where every rank's CPU has both; the environment variable
   DLSM_KERNEL=scalar forces the scalar path (auto: the default). The
   paths differ at round-off (FMA contracts a*b+c); each is deterministic.
------------------------------------------------------------------------- */

#ifndef LMP_DLSM_KERNEL_H
#define LMP_DLSM_KERNEL_H

#include <cstring>

namespace DLSM {

enum KernelPath : int { KERNEL_SCALAR = 0, KERNEL_AVX2 = 1 };

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define DLSM_HAVE_AVX2_PATH 1
#define DLSM_TARGET_AVX2 __attribute__((target("avx2,fma")))
// whether this CPU runs the AVX2 path
inline bool cpu_has_avx2_fma()
{
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
}
#else
#define DLSM_HAVE_AVX2_PATH 0
#define DLSM_TARGET_AVX2
inline bool cpu_has_avx2_fma()
{
  return false;
}
#endif

// a kernel's body, inlined into the path's copy (a copy with another target may only inline
// a callee marked so)
#if defined(__GNUC__) || defined(__clang__)
#define DLSM_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define DLSM_ALWAYS_INLINE inline
#endif

// the environment variable that picks the path, and its values
constexpr const char *KERNEL_ENV = "DLSM_KERNEL";

// the path DLSM_KERNEL's value asks for on a CPU with (avx2) or without AVX2 and FMA: the best
// one for none or "auto", the scalar one for "scalar"; -1 for any other value
inline int kernel_for_request(const char *value, bool avx2)
{
  if (!value || std::strcmp(value, "auto") == 0) return avx2 ? KERNEL_AVX2 : KERNEL_SCALAR;
  if (std::strcmp(value, "scalar") == 0) return KERNEL_SCALAR;
  return -1;
}

inline const char *kernel_name(int path)
{
  return path == KERNEL_AVX2 ? "avx2+fma" : "scalar";
}

/* The strain pass's current sum D = sum dx (x) dX (row-major 3x3) of an atom's bonds as the
   AVX2 path forms it: a row of D per vector of four doubles, row r += dx_r (dX, l0) with the
   direction table's entry loaded whole (the fourth lane, dx_r l0, is not used; per-bond
   vectors give (dX, 0) and the same D), in two sets of
   partial sums, of the even and of the odd bonds, added at the end. The scalar path's one sum
   per entry (DLSM::add_current) makes each bond's FMAs wait for the previous bond's (4 cycles
   each); two sets halve that wait, and a row takes one FMA instead of three. GCC vector
   types, used only inside the AVX2 path's copy, where they compile to AVX2 registers (on the
   scalar path they would be SSE2 halves). Round-off differs from the scalar path's sum. */

#if defined(__GNUC__) || defined(__clang__)
#define DLSM_HAVE_VECTOR_TYPES 1
struct CurrentSumRows {
  typedef double v4d __attribute__((vector_size(32)));
  v4d even[3] = {}, odd[3] = {};
  int n = 0;    // bonds added

  // a bond's reference vector dX as a vector: WHOLE, a table entry (dX, then its length:
  // four doubles, loaded at once), else three doubles and a zero (the sums of D's entries are
  // the same either way)
  template <bool WHOLE> static DLSM_ALWAYS_INLINE void reference(const double *dX, v4d &row)
  {
    if (WHOLE)
      std::memcpy(&row, dX, sizeof(row));
    else
      row = v4d{dX[0], dX[1], dX[2], 0.0};
  }
  // a bond of current vector dx and reference vector dX (WHOLE: see reference())
  template <int ODD, bool WHOLE> DLSM_ALWAYS_INLINE void add_to(const double *dx, const double *dX)
  {
    v4d row;
    reference<WHOLE>(dX, row);
    v4d *s = ODD ? odd : even;
    for (int r = 0; r < 3; r++) s[r] += dx[r] * row;
  }
  // the same from the partner's position xj and the atom's, xi, in all four lanes of each
  // vector (xj_r - xi_r in each lane is dx_r: the same numbers as add_to(dx, dX))
  template <int ODD, bool WHOLE>
  DLSM_ALWAYS_INLINE void add_from(const double *xj, const v4d *xi, const double *dX)
  {
    v4d row;
    reference<WHOLE>(dX, row);
    v4d *s = ODD ? odd : even;
    for (int r = 0; r < 3; r++) s[r] += (xj[r] - xi[r]) * row;
  }
  // a position in all four lanes of each vector, for add_from()
  static DLSM_ALWAYS_INLINE void broadcast(const double *x, v4d *xv)
  {
    for (int r = 0; r < 3; r++) xv[r] = v4d{x[r], x[r], x[r], x[r]};
  }
  // the next bond (alternating between the sets)
  template <bool WHOLE> DLSM_ALWAYS_INLINE void add(const double *dx, const double *dX)
  {
    if (n++ & 1)
      add_to<1, WHOLE>(dx, dX);
    else
      add_to<0, WHOLE>(dx, dX);
  }
  // D, row-major
  DLSM_ALWAYS_INLINE void sum(double *D) const
  {
    for (int r = 0; r < 3; r++) {
      const v4d t = even[r] + odd[r];
      for (int c = 0; c < 3; c++) D[3 * r + c] = t[c];
    }
  }
};
#else
#define DLSM_HAVE_VECTOR_TYPES 0
struct CurrentSumRows {    // (no AVX2 path to use it: the interface only)
  typedef double v4d[4];
  template <int ODD, bool WHOLE> void add_to(const double *, const double *) {}
  template <int ODD, bool WHOLE> void add_from(const double *, const v4d *, const double *) {}
  static void broadcast(const double *, v4d *) {}
  template <bool WHOLE> void add(const double *, const double *) {}
  void sum(double *) const {}
};
#endif

}    // namespace DLSM

#endif
