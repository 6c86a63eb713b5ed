/* -*- c++ -*- ----------------------------------------------------------
   DLSM package for LAMMPS: the distinct lattice spring model.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Checksums of the package's data, without LAMMPS:
   - fnv1a(): of a record of bytes (restart data). Any change of one
     byte changes it: each step (xor a byte, multiply by an odd prime
     modulo 2^64) is a bijection of the state.
   - set_term(): a record's share of the checksum of a set of records,
     their wrapping sum modulo 2^64: independent of the order of the
     records and of how they are split among MPI ranks (an MPI sum of the
     ranks' sums), so it tells whether per-atom data changed between two
     points of a run, whatever the atom order and rank count.
------------------------------------------------------------------------- */

#ifndef LMP_DLSM_CHECKSUM_H
#define LMP_DLSM_CHECKSUM_H

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace DLSM {

static constexpr std::uint64_t FNV_OFFSET = 14695981039346656037ULL;
static constexpr std::uint64_t FNV_PRIME = 1099511628211ULL;

inline std::uint64_t fnv1a(const void *data, std::size_t nbytes, std::uint64_t h = FNV_OFFSET)
{
  const auto *p = static_cast<const unsigned char *>(data);
  for (std::size_t k = 0; k < nbytes; k++) h = (h ^ p[k]) * FNV_PRIME;
  return h;
}

// of n doubles (a restart record's values)
inline std::uint64_t checksum_of(const double *v, int n)
{
  return fnv1a(v, n * sizeof(double));
}

// splitmix64's finaliser: spreads a record's checksum over all 64 bits before it is summed
inline std::uint64_t set_term(std::uint64_t h)
{
  h ^= h >> 30;
  h *= 0xbf58476d1ce4e5b9ULL;
  h ^= h >> 27;
  h *= 0x94d049bb133111ebULL;
  h ^= h >> 31;
  return h;
}

// a 64-bit checksum stored in a double slot of a LAMMPS buffer (bit copy, like LAMMPS's ubuf)
inline double checksum_as_double(std::uint64_t h)
{
  double d;
  std::memcpy(&d, &h, sizeof d);
  return d;
}

inline std::uint64_t checksum_of_double(double d)
{
  std::uint64_t h;
  std::memcpy(&h, &d, sizeof h);
  return h;
}

// a record of n doubles whose last value is the checksum of the others: seal() sets it,
// sealed() tells whether the record is as sealed
inline void seal(double *v, int n)
{
  v[n - 1] = checksum_as_double(checksum_of(v, n - 1));
}

inline bool sealed(const double *v, int n)
{
  return checksum_of_double(v[n - 1]) == checksum_of(v, n - 1);
}

}    // namespace DLSM

#endif
