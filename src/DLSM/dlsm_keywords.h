/* -*- c++ -*- ----------------------------------------------------------
   DLSM package for LAMMPS: the distinct lattice spring model
   (Zhao et al. 2011).
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   The value keywords of a style that lists values (compute dlsm/bond/local,
   fix dlsm/broken): a table of names in the order of the style's values,
   the index of a word in it, and the list an error message names.
------------------------------------------------------------------------- */

#ifndef LMP_DLSM_KEYWORDS_H
#define LMP_DLSM_KEYWORDS_H

#include <cstddef>
#include <cstring>
#include <string>

namespace DLSM {

// the index of word in keys, -1 if it is none of them
template <std::size_t N> int keyword_index(const char *const (&keys)[N], const char *word)
{
  for (std::size_t k = 0; k < N; k++)
    if (std::strcmp(keys[k], word) == 0) return static_cast<int>(k);
  return -1;
}

// "a, b, c": the keys as an error message lists them
template <std::size_t N> std::string keyword_list(const char *const (&keys)[N])
{
  std::string s;
  for (const char *k : keys) s += (s.empty() ? "" : ", ") + std::string(k);
  return s;
}

}    // namespace DLSM

#endif
