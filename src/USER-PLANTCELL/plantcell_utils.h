/* -*- c++ -*- ----------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Argument parsing shared by all PLANTCELL styles: every message names the style, the argument
   and the offending value, e.g. "Bond plantcell/pectin: k_pectin must be >= 0, got -1".
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_UTILS_H
#define LMP_PLANTCELL_UTILS_H

#include "pointers.h"

#include <mpi.h>

#include <cstdio>
#include <string>
#include <vector>

namespace LAMMPS_NS {
class Fix;
class Modify;
class PlantCellRegistry;

namespace PlantCellUtils {

  // Parse a finite floating-point number; error->all naming style/argument otherwise.
  double numeric(const char *file, int line, Error *error, const std::string &style,
                 const std::string &name, const char *str);

  // Range checks: each one errors with "<style>: <name> must be <rule>, got <value>".
  void require_positive(const char *file, int line, Error *error, const std::string &style,
                        const std::string &name, double value);
  void require_non_negative(const char *file, int line, Error *error, const std::string &style,
                            const std::string &name, double value);

  // The fix whose style is exactly `style` (the first one), or nullptr. Written with the
  // members every LAMMPS version has (find_fix_by_style() is gone from newer ones).
  Fix *find_fix_style(Modify *modify, const char *style);

  // Collective: if any rank has a non-empty message, every rank stops with error->all and the
  // message of the lowest such rank (so that it reaches the log, which rank 0 writes).
  void error_if_any(const char *file, int line, class LAMMPS *lmp, const std::string &message);

  // Collective stop of a run that failed: rank 0 writes the message to the log and the screen
  // and flushes them before error->all, so that it is in log.lammps even when an MPI launcher
  // ends the ranks as soon as the first one exits (screen output redirected to a file).
  // a fix's global restart record: the size in bytes, then the doubles (rank 0 writes)
  void write_restart_record(FILE *fp, const std::vector<double> &values);

  [[noreturn]] void stop(const char *file, int line, class LAMMPS *lmp, const std::string &message);

  // A failure found inside a style's compute() (a bond, angle or contact that cannot be
  // computed), where one rank finds it. In a tissue (fix plantcell/fluid) it goes to the
  // registry and the fluid raises it on all ranks at its next check, with the likely cause;
  // without the fluid the first one is kept here and raise() (called by every rank at the end
  // of compute(): one collective) stops all ranks with it, so that it reaches the log.
  class DeferredFailure {
   public:
    void use(const PlantCellRegistry *registry) { cells = registry; }
    void report(const std::string &why, bool blowup = false);
    void raise(const char *file, int line, class LAMMPS *lmp);

   private:
    const PlantCellRegistry *cells = nullptr;
    std::string first;
  };

}    // namespace PlantCellUtils
}    // namespace LAMMPS_NS

#endif
