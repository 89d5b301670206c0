/* ----------------------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers
------------------------------------------------------------------------- */

#include "plantcell_fluid_settings.h"

#include "error.h"
#include "plantcell_utils.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   fluid Tf height Z0 [wall Tw] [turgor P_T] [beta B] [check N] [density_tolerance d]
   [dt fixed|auto F]
------------------------------------------------------------------------- */

void PlantCellFluidSettings::parse(Error *error, const char *style, int ntypes, int narg,
                                   char **arg, int iarg)
{
  using namespace PlantCellUtils;
  auto value = [&](const char *key) -> const char * {
    if (iarg + 1 >= narg) error->all(FLERR, "{}: keyword '{}' needs a value", style, key);
    return arg[iarg + 1];
  };
  while (iarg < narg) {
    const char *key = arg[iarg];
    if (strcmp(key, "wall") == 0 || strcmp(key, "fluid") == 0) {
      const char *v = value(key);
      const double t = numeric(FLERR, error, style, key, v);
      if (t != floor(t) || t < 1 || t > ntypes)
        error->all(FLERR, "{}: {} type must be an atom type 1-{}, got '{}'", style, key, ntypes, v);
      (strcmp(key, "wall") == 0 ? wtype : ftype) = (int) t;
    } else if (strcmp(key, "turgor") == 0) {
      turgor = numeric(FLERR, error, style, "turgor", value(key));
      require_non_negative(FLERR, error, style, "turgor P_T", turgor);
    } else if (strcmp(key, "height") == 0) {
      z0 = numeric(FLERR, error, style, "height", value(key));
      require_positive(FLERR, error, style, "height Z0", z0);
    } else if (strcmp(key, "beta") == 0) {
      beta = numeric(FLERR, error, style, "beta", value(key));
      if (beta < 0.0 || beta > 1.0)
        error->all(FLERR, "{}: beta must be in [0, 1], got {}", style, beta);
    } else if (strcmp(key, "check") == 0) {
      const double c = numeric(FLERR, error, style, "check", value(key));
      if (c != floor(c) || c < 0 || c > 2e9)
        error->all(FLERR, "{}: check must be an integer in [0, 2e9] (steps), got {}", style, c);
      check_every = (int) c;
    } else if (strcmp(key, "density_tolerance") == 0) {
      density_tol = numeric(FLERR, error, style, "density_tolerance", value(key));
      if (!(density_tol > 0.0 && density_tol < 1.0))
        error->all(FLERR, "{}: density_tolerance must be in (0, 1), got {}", style, density_tol);
    } else if (strcmp(key, "dt") == 0) {
      const char *v = value(key);
      if (strcmp(v, "auto") == 0) {
        if (iarg + 2 >= narg)
          error->all(FLERR,
                     "{}: 'dt auto' needs a safety factor F (dt = F x the smallest "
                     "bound), e.g. 'dt auto 0.7'",
                     style);
        dt_safety = numeric(FLERR, error, style, "dt auto", arg[iarg + 2]);
        if (!(dt_safety > 0.0 && dt_safety <= 1.0))
          error->all(FLERR, "{}: dt auto safety factor must be in (0, 1], got {}", style,
                     arg[iarg + 2]);
        iarg++;
      } else if (strcmp(v, "fixed") == 0)
        dt_safety = 0.0;
      else
        error->all(FLERR, "{}: dt must be 'fixed' or 'auto F', got '{}'", style, v);
    } else
      error->all(FLERR, "{}: unknown keyword '{}' (see doc/fix_plantcell_fluid.rst)", style, key);
    iarg += 2;
  }
  if (ftype == 0) error->all(FLERR, "{}: keyword 'fluid' (fluid atom type) is required", style);
  if (wtype == ftype)
    error->all(FLERR, "{}: wall and fluid must be different atom types, got {} for both", style,
               wtype);
  if (z0 <= 0.0) error->all(FLERR, "{}: keyword 'height' (Z0) is required", style);
}
