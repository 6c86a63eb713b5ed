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

}    // namespace DLSM

#endif
