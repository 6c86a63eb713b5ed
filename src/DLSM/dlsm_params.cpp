/* ----------------------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   This software is distributed under the GNU General Public License.
   DLSM package: see the package README for authors.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   The settings and the material table of pair_style dlsm: the pair_style
   keywords, pair_coeff by numbers or from a potential file (with the
   mixing of materials), and their restart record. Every value is checked
   where it enters, from a command or from a restart file.
------------------------------------------------------------------------- */

#include "dlsm_params.h"

#include "atom.h"
#include "comm.h"
#include "dlsm_checksum.h"
#include "dlsm_physics.h"
#include "domain.h"
#include "error.h"
#include "input.h"
#include "memory.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <stdexcept>
#include <vector>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

DLSMParams::DLSMParams(LAMMPS *lmp) : Pointers(lmp) {}

DLSMParams::~DLSMParams()
{
  destroy();
}

void DLSMParams::destroy()
{
  if (!allocated) return;
  for (double **p : {E, nu, Un, Us, Unref, dref, kn, ks, knsurf, kssurf}) memory->destroy(p);
  memory->destroy(Unscaling);
  memory->destroy(density);
  E = nu = Un = Us = Unref = dref = kn = ks = knsurf = kssurf = nullptr;
  Unscaling = nullptr;
  density = nullptr;
  allocated = false;
}

void DLSMParams::allocate()
{
  destroy();
  allocated = true;
  const int n = atom->ntypes + 1;
  memory->create(E, n, n, "pair/dlsm:E");
  memory->create(nu, n, n, "pair/dlsm:nu");
  memory->create(Un, n, n, "pair/dlsm:Un");
  memory->create(Us, n, n, "pair/dlsm:Us");
  memory->create(Unref, n, n, "pair/dlsm:Unref");
  memory->create(dref, n, n, "pair/dlsm:dref");
  memory->create(Unscaling, n, n, "pair/dlsm:Unscaling");
  memory->create(kn, n, n, "pair/dlsm:kn");
  memory->create(ks, n, n, "pair/dlsm:ks");
  memory->create(knsurf, n, DLSM::NSURFACE_CODES * n, "pair/dlsm:knsurf");
  memory->create(kssurf, n, DLSM::NSURFACE_CODES * n, "pair/dlsm:kssurf");
  memory->create(density, n, "pair/dlsm:density");
  for (int i = 0; i < n; i++) density[i] = 0.0;
}

/* ----------------------------------------------------------------------
   pair_style dlsm rbond keyword value ...
------------------------------------------------------------------------- */

// a pair_style value that must be > 0 (utils::numeric() refuses values out of range)
static double positive_value(const char *file, int line, const char *what, const std::string &s,
                             LAMMPS *lmp)
{
  const double v = utils::numeric(file, line, s, false, lmp);
  if (v <= 0.0) lmp->error->all(file, line, "Pair style dlsm: {} must be > 0, got {}", what, s);
  return v;
}

void DLSMParams::settings(int narg, char **arg)
{
  if (narg < 1) utils::missing_cmd_args(FLERR, "pair_style dlsm", error);
  rbond = positive_value(FLERR, "rbond", arg[0], lmp);
  const int dim = domain->dimension;
  default_settings(dim);

  int iarg = 1;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (iarg + 2 > narg) utils::missing_cmd_args(FLERR, "pair_style dlsm " + key, error);
    const std::string val = arg[iarg + 1];
    if (choice_keyword(key, val, dim)) {
      // (shear, failure, plane, ultimate, surface: set)
    } else if (key == "thickness") {
      if (dim != 2) error->all(FLERR, "Pair style dlsm: keyword thickness requires dimension 2");
      thick = positive_value(FLERR, "thickness", val, lmp);
    } else if (key == "weibull") {
      if (iarg + 3 > narg) utils::missing_cmd_args(FLERR, "pair_style dlsm weibull", error);
      weibull_m = positive_value(FLERR, "weibull shape m", val, lmp);
      weibull_seed = utils::inumeric(FLERR, arg[iarg + 2], false, lmp);
      if (weibull_seed <= 0)
        error->all(FLERR, "Pair style dlsm: weibull seed must be > 0, got {}", arg[iarg + 2]);
      iarg++;
    } else if (key == "volume") {
      vuser = positive_value(FLERR, "volume", val, lmp);
    } else if (key == "alpha") {
      auser = positive_value(FLERR, "alpha", val, lmp);
    } else if (key == "surface/exclude") {
      surface_exclude = val;    // (a group ID, found at init: groups may come later)
      if (surface_exclude.size() > MAX_GROUP_ID)
        error->all(FLERR, "Pair style dlsm: surface/exclude group ID is longer than {} characters",
                   MAX_GROUP_ID);
    } else {
      error->all(FLERR,
                 "Pair style dlsm: unknown keyword {} (allowed: shear, failure, plane, thickness, "
                 "volume, alpha, weibull, ultimate, surface, surface/exclude)",
                 key);
    }
    iarg += 2;
  }
  if (shear == DLSM::SHEAR_OFF && failure == DLSM::FAIL_NORMAL_SHEAR)
    error->all(FLERR, "Pair style dlsm: failure normal/shear requires shear yes");
  if (!surface_exclude.empty() && surface != DLSM::SURFACE_MIRROR)
    error->all(FLERR, "Pair style dlsm: keyword surface/exclude requires surface mirror");
}

// the settings a pair_style dlsm command without keywords has, in dim dimensions
void DLSMParams::default_settings(int dim)
{
  shear = DLSM::SHEAR_PAPER;
  failure = DLSM::FAIL_NORMAL;
  model = (dim == 2) ? DLSM::PLANE_STRESS : DLSM::SOLID3D;
  thick = 1.0;
  vuser = 0.0;
  auser = 0.0;
  weibull_m = 0.0;
  weibull_seed = 0;
  ultimate = DLSM::ULTIMATE_DEFORMATION;
  surface = DLSM::SURFACE_NONE;
  surface_exclude.clear();
}

// the keywords that pick one of a few choices (shear, failure, plane, ultimate, surface); false where key
// is none of them
bool DLSMParams::choice_keyword(const std::string &key, const std::string &val, int dim)
{
  if (key == "shear") {
    if (val == "conservative")
      shear = DLSM::SHEAR_CONSERVATIVE;
    else if (val == "yes" || val == "no" || val == "on" || val == "off" || val == "true" ||
             val == "false")
      shear = utils::logical(FLERR, val, false, lmp) ? DLSM::SHEAR_PAPER : DLSM::SHEAR_OFF;
    else
      error->all(FLERR,
                 "Pair style dlsm: unknown shear value {} (allowed: yes, no, "
                 "conservative)",
                 val);
  } else if (key == "failure") {
    if (val == "normal")
      failure = DLSM::FAIL_NORMAL;
    else if (val == "normal/shear")
      failure = DLSM::FAIL_NORMAL_SHEAR;
    else
      error->all(FLERR, "Pair style dlsm: unknown failure value {} (allowed: normal, normal/shear)",
                 val);
  } else if (key == "plane") {
    if (dim != 2) error->all(FLERR, "Pair style dlsm: keyword plane requires dimension 2");
    if (val == "stress")
      model = DLSM::PLANE_STRESS;
    else if (val == "strain")
      model = DLSM::PLANE_STRAIN;
    else
      error->all(FLERR, "Pair style dlsm: unknown plane value {} (allowed: stress, strain)", val);
  } else if (key == "ultimate") {
    if (val == "deformation")
      ultimate = DLSM::ULTIMATE_DEFORMATION;
    else if (val == "strain")
      ultimate = DLSM::ULTIMATE_STRAIN;
    else
      error->all(FLERR, "Pair style dlsm: unknown ultimate value {} (allowed: deformation, strain)",
                 val);
  } else if (key == "surface") {
    if (val == "none")
      surface = DLSM::SURFACE_NONE;
    else if (val == "mirror")
      surface = DLSM::SURFACE_MIRROR;
    else
      error->all(FLERR, "Pair style dlsm: unknown surface value {} (allowed: none, mirror)", val);
  } else
    return false;
  return true;
}

/* ----------------------------------------------------------------------
   pair_coeff I J E nu Un [Us]
   pair_coeff * * file.dlsm name1 ... nameN   (one material per atom type)
   Un, Us: ultimate deformations (distance) or "none" (never breaks)
------------------------------------------------------------------------- */

static double parse_ultimate(const char *file, int line, const std::string &s, const char *what,
                             LAMMPS *lmp)
{
  if (s == "none") return DLSM::UNBREAKABLE;
  const double v = utils::numeric(file, line, s, false, lmp);
  if (v <= 0.0)
    lmp->error->all(file, line, "Pair coeff dlsm: {} must be > 0 or none, got {}", what, s);
  return v;
}

// E > 0 and -1 < nu < 1/2: the range in which the lattice's bulk and shear moduli are positive

static void check_elastic(double E, double nu, const std::string &what, Error *error)
{
  if (!(E > 0.0)) error->all(FLERR, "Pair coeff dlsm: E must be > 0, got {} ({})", E, what);
  if (!(nu > -1.0 && nu < 0.5))
    error->all(FLERR, "Pair coeff dlsm: nu must lie in (-1, 0.5), got {} ({})", nu, what);
}

/* a type range of pair_coeff; utils::bounds() of LAMMPS 4 Feb 2025 lets std::stol throw on
   some malformed ranges (such as "-"), which would abort the run without a message          */

static void type_range(const char *file, int line, const char *str, int ntypes, int &lo, int &hi,
                       Error *error)
{
  try {
    utils::bounds(file, line, str, 1, ntypes, lo, hi, error);
  } catch (std::logic_error &) {
    error->all(file, line,
               "Pair coeff dlsm: invalid atom type range {} (allowed: N, *, N*, *M, N*M)", str);
  }
}

/* ----------------------------------------------------------------------
   a potential file of materials (rank 0): one per line, name E nu density
   Un d0 [scaling], every value checked; errors name the file, the line and
   the field. scaling (strain or energy, default strain) is returned as a
   DLSM::UnScaling in the sixth value
------------------------------------------------------------------------- */

static constexpr int MATERIAL_VALUES = 6;    // E nu density Un d0 scaling
// a material of a potential file, as a type uses it
struct Material {
  double E, nu, rho, Un, d0;
  DLSM::UnScaling law;
};
using MaterialValues = std::array<double, MATERIAL_VALUES>;

static std::map<std::string, MaterialValues> read_material_file(const std::string &file,
                                                                LAMMPS *lmp)
{
  static constexpr const char *FIELDS[7] = {"name", "E", "nu", "density", "Un", "d0", "scaling"};
  Error *error = lmp->error;
  FILE *fp = utils::open_potential(file, lmp, nullptr);
  if (!fp)
    error->one(FLERR, "Pair coeff dlsm: cannot open potential file {}: {}", file,
               utils::getsyserror());
  std::map<std::string, MaterialValues> materials;
  std::map<std::string, int> line_of;
  static constexpr int MAXLINE = 4096;
  char buf[MAXLINE];
  int lineno = 0;
  while (utils::fgets_trunc(buf, MAXLINE, fp)) {
    lineno++;
    const auto words = utils::split_words(utils::trim_comment(buf));
    if (words.empty()) continue;
    if (words.size() != 6 && words.size() != 7)
      error->one(FLERR,
                 "Pair coeff dlsm: potential file {} line {}: expected 6 or 7 words (name E nu "
                 "density Un d0 [scaling]), got {}",
                 file, lineno, words.size());
    MaterialValues v;
    for (int k = 0; k < 5; k++) {
      if (!utils::is_double(words[k + 1]))
        error->one(FLERR, "Pair coeff dlsm: potential file {} line {}: {} is not a number: {}",
                   file, lineno, FIELDS[k + 1], words[k + 1]);
      v[k] = std::strtod(words[k + 1].c_str(), nullptr);    // (overflow: inf, refused below)
      if (!std::isfinite(v[k]))
        error->one(FLERR, "Pair coeff dlsm: potential file {} line {}: {} is not finite: {}", file,
                   lineno, FIELDS[k + 1], words[k + 1]);
    }
    auto bad = [&](int k, const char *allowed) {
      error->one(FLERR, "Pair coeff dlsm: potential file {} line {}: {} must be {}, got {}", file,
                 lineno, FIELDS[k + 1], allowed, words[k + 1]);
    };
    if (!(v[0] > 0.0)) bad(0, "> 0");
    if (!(v[1] > -1.0 && v[1] < 0.5)) bad(1, "in (-1, 0.5)");
    if (!(v[2] > 0.0)) bad(2, "> 0");
    if (!(v[3] >= 0.0)) bad(3, ">= 0 (0: never breaks)");
    if (!(v[4] >= 0.0)) bad(4, ">= 0 (0: Un is absolute)");
    v[5] = DLSM::SCALE_STRAIN;
    if (words.size() == 7) {
      if (words[6] == "energy")
        v[5] = DLSM::SCALE_ENERGY;
      else if (words[6] != "strain")
        bad(5, "strain or energy");
      if (v[4] == 0.0)
        error->one(FLERR,
                   "Pair coeff dlsm: potential file {} line {}: scaling {} needs d0 > 0 "
                   "(d0 = 0: Un is absolute and does not scale)",
                   file, lineno, words[6]);
    }
    const auto seen = line_of.find(words[0]);
    if (seen != line_of.end())
      error->one(FLERR,
                 "Pair coeff dlsm: potential file {} line {}: material {} is already defined "
                 "on line {}",
                 file, lineno, words[0], seen->second);
    line_of[words[0]] = lineno;
    materials[words[0]] = v;
  }
  fclose(fp);
  return materials;
}

void DLSMParams::coeff(int narg, char **arg, int **setflag)
{
  if (narg < 3) utils::missing_cmd_args(FLERR, "pair_coeff dlsm", error);

  int ilo, ihi, jlo, jhi;
  type_range(FLERR, arg[0], atom->ntypes, ilo, ihi, error);
  type_range(FLERR, arg[1], atom->ntypes, jlo, jhi, error);

  int count;
  if (utils::is_double(arg[2]))
    count = coeff_numbers(narg, arg, ilo, ihi, jlo, jhi, setflag);
  else {
    // potential file: pair_coeff * * file name1 ... nameN
    if (ilo != 1 || ihi != atom->ntypes || jlo != 1 || jhi != atom->ntypes)
      error->all(FLERR, "Pair coeff dlsm: a potential file requires pair_coeff * *");
    if (narg != 3 + atom->ntypes)
      error->all(FLERR, "Pair coeff dlsm: expected {} material names after the file, got {}",
                 atom->ntypes, narg - 3);
    if (failure == DLSM::FAIL_NORMAL_SHEAR)
      error->all(FLERR, "Pair coeff dlsm: failure normal/shear needs Us: use numeric pair_coeff");

    count = coeff_file(arg, setflag);
  }
  if (count == 0)
    error->all(FLERR,
               "Pair coeff dlsm: types {} {} name no pair I <= J (give the lower type first)",
               arg[0], arg[1]);
}

// pair_coeff I J E nu Un [Us]: the pairs I <= J of the ranges; returns their number
int DLSMParams::coeff_numbers(int narg, char **arg, int ilo, int ihi, int jlo, int jhi,
                              int **setflag)
{
  int count = 0;
  if (narg < 5 || narg > 6)
    error->all(FLERR, "Pair coeff dlsm: expected I J E nu Un [Us], got {} arguments", narg);
  const double E_one = utils::numeric(FLERR, arg[2], false, lmp);
  const double nu_one = utils::numeric(FLERR, arg[3], false, lmp);
  const double Un_one = parse_ultimate(FLERR, arg[4], "Un", lmp);
  double Us_one = DLSM::UNBREAKABLE;
  if (narg == 6) {
    if (failure != DLSM::FAIL_NORMAL_SHEAR)
      error->all(FLERR,
                 "Pair coeff dlsm: Us requires pair_style dlsm keyword failure normal/shear");
    Us_one = parse_ultimate(FLERR, arg[5], "Us", lmp);
  } else if (failure == DLSM::FAIL_NORMAL_SHEAR)
    error->all(FLERR, "Pair coeff dlsm: failure normal/shear requires Us (I J E nu Un Us)");
  check_elastic(E_one, nu_one, fmt::format("types {} {}", arg[0], arg[1]), error);
  for (int i = ilo; i <= ihi; i++)
    for (int j = MAX(jlo, i); j <= jhi; j++) {
      E[i][j] = E_one;
      nu[i][j] = nu_one;
      Un[i][j] = Un_one;
      Us[i][j] = Us_one;
      Unref[i][j] = dref[i][j] = 0.0;
      Unscaling[i][j] = DLSM::SCALE_STRAIN;
      setflag[i][j] = 1;
      count++;
    }
  return count;
}

/* the material of each type of pair_coeff * * file name1 ... nameN (1..ntypes), read by rank
   0: E, nu, density, Un, d0 (d0 > 0: Un is for particles of size d0 and scales with size),
   scaling (the law it scales by); collective                                               */

static std::vector<Material> type_materials(char **arg, LAMMPS *lmp)
{
  static constexpr int NVAL = MATERIAL_VALUES;
  const int ntypes = lmp->atom->ntypes;
  Error *error = lmp->error;
  MPI_Comm world = lmp->world;
  std::vector<double> mat((ntypes + 1) * NVAL, 0.0);
  std::string missing;
  if (lmp->comm->me == 0) {
    const auto materials = read_material_file(arg[2], lmp);
    for (int i = 1; i <= ntypes; i++) {
      const auto it = materials.find(arg[2 + i]);
      if (it == materials.end())
        missing += std::string(" ") + arg[2 + i];
      else
        for (int k = 0; k < NVAL; k++) mat[i * NVAL + k] = it->second[k];
    }
  }
  int nmissing = missing.size();
  MPI_Bcast(&nmissing, 1, MPI_INT, 0, world);
  if (nmissing)
    error->all(FLERR, "Pair coeff dlsm: material(s){} not found in potential file {}", missing,
               arg[2]);
  MPI_Bcast(mat.data(), mat.size(), MPI_DOUBLE, 0, world);

  std::vector<Material> per_type(ntypes + 1);
  for (int i = 1; i <= ntypes; i++) {
    const double *v = &mat[i * NVAL];
    per_type[i] = {v[0], v[1],
                   v[2], v[3],
                   v[4], v[5] == DLSM::SCALE_ENERGY ? DLSM::SCALE_ENERGY : DLSM::SCALE_STRAIN};
    check_elastic(v[0], v[1], fmt::format("material {} in {}", arg[2 + i], arg[2]), error);
  }
  return per_type;
}

// pair_coeff * * file name1 ... nameN: every type pair, mixed from the types' materials
int DLSMParams::coeff_file(char **arg, int **setflag)
{
  const int ntypes = atom->ntypes;
  const std::vector<Material> per_type = type_materials(arg, lmp);
  for (int i = 1; i <= ntypes; i++) density[i] = per_type[i].rho;
  // a material without a strength (Un = 0, e.g. one not yet calibrated) never breaks: said
  // once per material, since a fracture run with it shows no crack
  std::vector<std::string> unbreakable;
  for (int i = 1; i <= ntypes; i++)
    if (per_type[i].Un == 0.0 &&
        std::find(unbreakable.begin(), unbreakable.end(), arg[2 + i]) == unbreakable.end()) {
      unbreakable.emplace_back(arg[2 + i]);
      if (comm->me == 0)
        error->warning(FLERR,
                       "Pair coeff dlsm: material {} in {} has Un = 0: its bonds never "
                       "break (give it a strength to model fracture)",
                       arg[2 + i], arg[2]);
    }
  // cross pairs: mean E and nu, the weaker strength
  int count = 0;
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      const Material &a = per_type[i], &b = per_type[j];
      E[i][j] = 0.5 * (a.E + b.E);
      nu[i][j] = 0.5 * (a.nu + b.nu);
      Us[i][j] = DLSM::UNBREAKABLE;
      // size-scaled: Un > 0 and d0 > 0 (Un = 0: never breaks, at any size)
      const bool scaled_a = a.Un > 0.0 && a.d0 > 0.0, scaled_b = b.Un > 0.0 && b.d0 > 0.0;
      if (a.Un > 0.0 && b.Un > 0.0 && scaled_a != scaled_b)
        error->all(FLERR,
                   "Pair coeff dlsm: materials of types {} and {} mix absolute and "
                   "size-scaled ultimate deformations",
                   i, j);
      if (scaled_a && scaled_b && a.law != b.law)
        error->all(FLERR,
                   "Pair coeff dlsm: materials of types {} and {} scale their ultimate "
                   "deformations by different laws (strain and energy)",
                   i, j);
      Unref[i][j] = dref[i][j] = 0.0;
      Unscaling[i][j] = DLSM::SCALE_STRAIN;
      if (scaled_a || scaled_b) {
        // the weaker at every size: both scale by one law (compared at a size of 1)
        const auto at_unit = [](const Material &m) {
          return m.Un > 0.0 ? DLSM::scaled_ultimate(m.Un, m.d0, 1.0, m.law) : DLSM::UNBREAKABLE;
        };
        const Material &w = at_unit(a) <= at_unit(b) ? a : b;
        Unref[i][j] = w.Un;
        dref[i][j] = w.d0;
        Unscaling[i][j] = w.law;
        Un[i][j] = DLSM::UNBREAKABLE;    // (set from the particle size in init)
      } else {
        // absolute, or Un = 0 in a file: never breaks
        const double ua = a.Un > 0.0 ? a.Un : DLSM::UNBREAKABLE;
        const double ub = b.Un > 0.0 ? b.Un : DLSM::UNBREAKABLE;
        Un[i][j] = MIN(ua, ub);
      }
      setflag[i][j] = 1;
      count++;
    }
  return count;
}

/* ----------------------------------------------------------------------
   init_one(i, j): the table's [j][i] from its [i][j] (pair_coeff sets i <= j)
------------------------------------------------------------------------- */

void DLSMParams::symmetrize(int i, int j)
{
  for (double **p : {E, nu, Un, Us, Unref, dref}) p[j][i] = p[i][j];
  Unscaling[j][i] = Unscaling[i][j];
}

/* ----------------------------------------------------------------------
   restart: a format tag, the settings, the coefficients, and the checksum
   of all of it (DLSM::fnv1a); what is read is checked like the commands'
   arguments, so a corrupted file stops with an error naming it
------------------------------------------------------------------------- */

static constexpr int RESTART_FORMAT =
    20261223;    // the format's tag (a date, raised at each change)

// per type pair: E, nu, Un, Us, Unref, dref, Unscaling
static constexpr int NRESTART_COEFFS = 7;
// (the restart record holds each choice as an int)
static_assert(sizeof(DLSM::Shear) == sizeof(int) && sizeof(DLSM::Failure) == sizeof(int) &&
                  sizeof(DLSM::Model) == sizeof(int) && sizeof(DLSM::Surface) == sizeof(int) &&
                  sizeof(DLSM::Ultimate) == sizeof(int),
              "DLSM's options are ints");

// the settings in their restart order: their addresses and sizes (one list for write and read)
std::vector<std::pair<void *, size_t>> DLSMParams::restart_settings()
{
  return {{&rbond, sizeof(double)}, {&shear, sizeof(int)},        {&failure, sizeof(int)},
          {&model, sizeof(int)},    {&thick, sizeof(double)},     {&vuser, sizeof(double)},
          {&vpart, sizeof(double)}, {&weibull_m, sizeof(double)}, {&weibull_seed, sizeof(int)},
          {&surface, sizeof(int)},  {&auser, sizeof(double)},     {&ultimate, sizeof(int)}};
}

void DLSMParams::write_restart_settings(FILE *fp, std::uint64_t &h)
{
  fwrite(&RESTART_FORMAT, sizeof(int), 1, fp);
  for (const auto &v : restart_settings()) {
    fwrite(v.first, v.second, 1, fp);
    h = DLSM::fnv1a(v.first, v.second, h);
  }
  // the surface/exclude group's ID: its length, then its characters
  const int n = surface_exclude.size();
  fwrite(&n, sizeof(int), 1, fp);
  fwrite(surface_exclude.data(), 1, n, fp);
  h = DLSM::fnv1a(&n, sizeof(int), h);
  h = DLSM::fnv1a(surface_exclude.data(), n, h);
}

// (all ranks; rank 0 reads)
void DLSMParams::read_restart_settings(FILE *fp, std::uint64_t &h)
{
  // the restart file being read, for messages (here and in the bond store's)
  if (input->command && strcmp(input->command, "read_restart") == 0 && input->narg > 0)
    restart_file = input->arg[0];
  int format = 0;
  if (comm->me == 0) utils::sfread(FLERR, &format, sizeof(int), 1, fp, nullptr, error);
  MPI_Bcast(&format, 1, MPI_INT, 0, world);
  if (format != RESTART_FORMAT)
    error->all(FLERR,
               "Pair style dlsm: restart file {} holds no dlsm settings of format {} "
               "(corrupted, or written by another version of the DLSM package)",
               restart_file, RESTART_FORMAT);
  for (const auto &v : restart_settings()) {
    if (comm->me == 0) {
      utils::sfread(FLERR, v.first, v.second, 1, fp, nullptr, error);
      h = DLSM::fnv1a(v.first, v.second, h);
    }
    MPI_Bcast(v.first, v.second, MPI_BYTE, 0, world);
  }
  int n = 0;
  if (comm->me == 0) {
    utils::sfread(FLERR, &n, sizeof(int), 1, fp, nullptr, error);
    h = DLSM::fnv1a(&n, sizeof(int), h);
  }
  MPI_Bcast(&n, 1, MPI_INT, 0, world);
  // (a group ID is shorter than this: a longer length is a corrupted file)
  if (n < 0 || (std::size_t) n > MAX_GROUP_ID)
    error->all(FLERR,
               "Pair style dlsm: restart file {} holds values no input could give (the "
               "file is corrupted)",
               restart_file);
  std::string name(n, ' ');
  if (comm->me == 0 && n > 0) {
    utils::sfread(FLERR, &name[0], 1, n, fp, nullptr, error);
    h = DLSM::fnv1a(name.data(), n, h);
  }
  MPI_Bcast(&name[0], n, MPI_CHAR, 0, world);
  surface_exclude = name;
}

// the coefficients of the type pairs, then the checksum of the settings and the coefficients
void DLSMParams::write_restart_coeffs(FILE *fp, int **setflag, std::uint64_t &h)
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      fwrite(&setflag[i][j], sizeof(int), 1, fp);
      h = DLSM::fnv1a(&setflag[i][j], sizeof(int), h);
      if (setflag[i][j]) {
        double v[NRESTART_COEFFS] = {E[i][j],
                                     nu[i][j],
                                     Un[i][j],
                                     Us[i][j],
                                     Unref[i][j],
                                     dref[i][j],
                                     (double) Unscaling[i][j]};
        fwrite(v, sizeof(double), NRESTART_COEFFS, fp);
        h = DLSM::fnv1a(v, sizeof(v), h);
      }
    }
  fwrite(&h, sizeof(h), 1, fp);
}

// (all ranks; rank 0 reads; after allocate())
void DLSMParams::read_restart_coeffs(FILE *fp, int **setflag, std::uint64_t &h)
{
  int ok = 1;    // (rank 0)
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (comm->me == 0) {
        utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
        h = DLSM::fnv1a(&setflag[i][j], sizeof(int), h);
      }
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
      if (setflag[i][j] != 0 && setflag[i][j] != 1)
        error->all(FLERR,
                   "Pair style dlsm: restart file {} is corrupted (coefficients of types "
                   "{} {})",
                   restart_file, i, j);
      if (setflag[i][j]) {
        double v[NRESTART_COEFFS];
        if (comm->me == 0) {
          utils::sfread(FLERR, v, sizeof(double), NRESTART_COEFFS, fp, nullptr, error);
          h = DLSM::fnv1a(v, sizeof(v), h);
        }
        MPI_Bcast(v, NRESTART_COEFFS, MPI_DOUBLE, 0, world);
        E[i][j] = v[0];
        nu[i][j] = v[1];
        Un[i][j] = v[2];
        Us[i][j] = v[3];
        Unref[i][j] = v[4];
        dref[i][j] = v[5];
        // (a value other than a law's is refused by check_restart_values)
        Unscaling[i][j] = v[6] == DLSM::SCALE_ENERGY ? DLSM::SCALE_ENERGY
            : v[6] == DLSM::SCALE_STRAIN             ? DLSM::SCALE_STRAIN
                                                     : DLSM::SCALE_INVALID;
      }
    }
  if (comm->me == 0) {
    std::uint64_t stored = 0;
    utils::sfread(FLERR, &stored, sizeof(stored), 1, fp, nullptr, error);
    ok = stored == h;
  }
  MPI_Bcast(&ok, 1, MPI_INT, 0, world);
  if (!ok)
    error->all(FLERR,
               "Pair style dlsm: the settings in restart file {} fail their checksum (the "
               "file is corrupted)",
               restart_file);
  check_restart_values(setflag);
}

// what a restart file gave: the values the commands would accept
void DLSMParams::check_restart_values(int **setflag) const
{
  const auto ultimate_ok = [](double u) {
    return u > 0.0;
  };    // (inf: unbreakable)
  bool ok = rbond > 0.0 && std::isfinite(rbond) &&
      (shear == DLSM::SHEAR_OFF || shear == DLSM::SHEAR_PAPER ||
       shear == DLSM::SHEAR_CONSERVATIVE) &&
      (failure == DLSM::FAIL_NORMAL || failure == DLSM::FAIL_NORMAL_SHEAR) &&
      (model == DLSM::SOLID3D || model == DLSM::PLANE_STRESS || model == DLSM::PLANE_STRAIN) &&
      thick > 0.0 && std::isfinite(thick) && vuser >= 0.0 && std::isfinite(vuser) && auser >= 0.0 &&
      std::isfinite(auser) && vpart >= 0.0 && std::isfinite(vpart) && weibull_m >= 0.0 &&
      std::isfinite(weibull_m) && weibull_seed >= 0 &&
      (surface == DLSM::SURFACE_NONE || surface == DLSM::SURFACE_MIRROR) &&
      (ultimate == DLSM::ULTIMATE_DEFORMATION || ultimate == DLSM::ULTIMATE_STRAIN) &&
      (surface_exclude.empty() || surface == DLSM::SURFACE_MIRROR);
  for (int i = 1; i <= atom->ntypes && ok; i++)
    for (int j = i; j <= atom->ntypes && ok; j++)
      if (setflag[i][j])
        ok = E[i][j] > 0.0 && std::isfinite(E[i][j]) && nu[i][j] > -1.0 && nu[i][j] < 0.5 &&
            ultimate_ok(Un[i][j]) && ultimate_ok(Us[i][j]) && Unref[i][j] >= 0.0 &&
            std::isfinite(Unref[i][j]) && dref[i][j] >= 0.0 && std::isfinite(dref[i][j]) &&
            (dref[i][j] == 0.0 || Unref[i][j] > 0.0) &&
            (Unscaling[i][j] == DLSM::SCALE_STRAIN || Unscaling[i][j] == DLSM::SCALE_ENERGY);
  if (!ok)
    error->all(FLERR,
               "Pair style dlsm: restart file {} holds values no input could give (the "
               "file is corrupted)",
               restart_file);
}
