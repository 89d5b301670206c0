/* ----------------------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

#include "plantcell_utils.h"

#include "plantcell_registry.h"

#include "error.h"
#include "fix.h"
#include "lammps.h"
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

/* ---------------------------------------------------------------------- */

void PlantCellUtils::error_if_any(const char *file, int line, LAMMPS *lmp,
                                  const std::string &message)
{
  MPI_Comm world = lmp->world;
  int me, nprocs;
  MPI_Comm_rank(world, &me);
  MPI_Comm_size(world, &nprocs);
  const int mine = message.empty() ? nprocs : me;
  int first = nprocs;
  MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, world);
  if (first == nprocs) return;
  int n = (me == first) ? (int) message.size() : 0;
  MPI_Bcast(&n, 1, MPI_INT, first, world);
  std::string text(n, ' ');
  if (me == first) text = message;
  MPI_Bcast(&text[0], n, MPI_CHAR, first, world);
  stop(file, line, lmp, text);
}

/* ---------------------------------------------------------------------- */

void PlantCellUtils::stop(const char *file, int line, LAMMPS *lmp, const std::string &message)
{
  int me;
  MPI_Comm_rank(lmp->world, &me);
  if (me == 0) {
    const std::string text = "PLANTCELL stops the run: " + message + "\n";
    if (lmp->logfile) {
      fputs(text.c_str(), lmp->logfile);
      fflush(lmp->logfile);
    }
    if (lmp->screen) fflush(lmp->screen);
  }
  MPI_Barrier(lmp->world);
  // 29Sep2021's error->all writes the ERROR line to the log without flushing it; under mpirun a
  // rank that exits first can get rank 0 killed before exit() flushes, losing the line
  try {
    lmp->error->all(file, line, message);
  } catch (...) {
    if (me == 0 && lmp->logfile) fflush(lmp->logfile);
    throw;
  }
  throw;    // not reached: error->all does not return
}

/* ---------------------------------------------------------------------- */

void PlantCellUtils::write_restart_record(FILE *fp, const std::vector<double> &values)
{
  const int size = (int) (values.size() * sizeof(double));
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(values.data(), sizeof(double), values.size(), fp);
}

/* ---------------------------------------------------------------------- */

void PlantCellUtils::DeferredFailure::report(const std::string &why, bool blowup)
{
  if (cells)
    cells->report_failure(why, blowup);
  else if (first.empty())
    first = why;
}

/* ---------------------------------------------------------------------- */

void PlantCellUtils::DeferredFailure::raise(const char *file, int line, LAMMPS *lmp)
{
  if (cells) return;    // the fluid's check raises it
  std::string why;
  why.swap(first);
  error_if_any(file, line, lmp, why);
}
