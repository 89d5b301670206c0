/* ----------------------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

#include "plantcell_utils.h"

#include "error.h"
#include "fix.h"
#include "modify.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

double PlantCellUtils::numeric(const char *file, int line, Error *error, const std::string &style,
                               const std::string &name, const char *str)
{
  if (!str || !*str) error->all(file, line, "{}: {} is missing a value", style, name);
  char *end = nullptr;
  errno = 0;
  const double value = strtod(str, &end);
  if (end == str || *end != '\0' || errno == ERANGE || !std::isfinite(value))
    error->all(file, line, "{}: {} must be a finite number, got '{}'", style, name, str);
  return value;
}

/* ---------------------------------------------------------------------- */

void PlantCellUtils::require_positive(const char *file, int line, Error *error,
                                      const std::string &style, const std::string &name,
                                      double value)
{
  if (!(value > 0.0)) error->all(file, line, "{}: {} must be > 0, got {}", style, name, value);
}

/* ---------------------------------------------------------------------- */

void PlantCellUtils::require_non_negative(const char *file, int line, Error *error,
                                          const std::string &style, const std::string &name,
                                          double value)
{
  if (!(value >= 0.0)) error->all(file, line, "{}: {} must be >= 0, got {}", style, name, value);
}

/* ---------------------------------------------------------------------- */

Fix *PlantCellUtils::find_fix_style(Modify *modify, const char *style)
{
  for (int i = 0; i < modify->nfix; i++)
    if (strcmp(modify->fix[i]->style, style) == 0) return modify->fix[i];
  return nullptr;
}
