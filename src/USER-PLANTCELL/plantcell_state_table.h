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

#include "lmptype.h"

#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace LAMMPS_NS {

class PlantCellRegistry;

class PlantCellStateTable {
 public:
  enum { STATES, CELLS };
  static const char *const HEADER[2];

  // one ended state: the row of the states table (in HEADER's order); mean and sd: the
  // internal cells' means and deviations against the fresh state (PlantCellRegistry::NQ each)
  struct State {
    int state;            // 1-based
    double x, time, turgor, p_mean;
    const double *mean, *sd;
    double area_change;    // over the state's last 10 % (NaN if it ended before)
    int leaks, intrusions;
    double density_deviation, density_rms;
    bigint steps;
    bool steady;
    double window_da, window_dp;
  };

  ~PlantCellStateTable();
  // open both files at 'path' (nothing if empty); 'resume': keep the rows of states 1..done.
  // Returns why a file could not be opened, or "" (the caller raises it on all ranks)
  std::string open(const std::string &path, int done, bool resume);
  void write(int which, const std::string &row);    // one or more whole lines, flushed
  // the rows of an ended state in both files: its summary, and per cell its quantities with
  // its radial position, X/X0 and mean pressure (p_cell(c))
  void write_state(const State &s, const PlantCellRegistry &cells,
                   const std::vector<double> &radial, const std::function<double(int)> &p_cell);

 private:
  FILE *file[2] = {nullptr, nullptr};
};

}    // namespace LAMMPS_NS

#endif
