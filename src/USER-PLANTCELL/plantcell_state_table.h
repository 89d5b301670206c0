/* -*- c++ -*- ----------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers

   fix plantcell/drying's per-state table (one row per state: the internal cells' means and
   standard deviations relative to the fresh state) and its per-cell companion FILE.cells
   (one row per cell and state), written by rank 0. Continued from a restart, the rows of the
   states completed at the restart are kept, later ones (written after the restart file by
   the run that was stopped) dropped, and the files are appended to.
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_STATE_TABLE_H
#define LMP_PLANTCELL_STATE_TABLE_H

#include <cstdio>
#include <string>

namespace LAMMPS_NS {

class PlantCellStateTable {
 public:
  enum { STATES, CELLS };
  static const char *const HEADER[2];

  ~PlantCellStateTable();
  // open both files at 'path' (nothing if empty); 'resume': keep the rows of states 1..done.
  // Returns why a file could not be opened, or "" (the caller raises it on all ranks)
  std::string open(const std::string &path, int done, bool resume);
  void write(int which, const std::string &row);    // one or more whole lines, flushed

 private:
  FILE *file[2] = {nullptr, nullptr};
};

}    // namespace LAMMPS_NS

#endif
