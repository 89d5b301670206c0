/* ----------------------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers
------------------------------------------------------------------------- */

#include "plantcell_state_table.h"

#include "utils.h"

#include <cstdlib>
#include <fstream>

using namespace LAMMPS_NS;

const char *const PlantCellStateTable::HEADER[2] = {
    "state,X_nominal,time,P_T,P_mean,moisture,A,A_sd,D,D_sd,P,P_sd,R,R_sd,EL,EL_sd,C,C_sd,"
    "area_change_last10pct,leaks,intrusions,density_deviation,density_rms,steps,steady,window_dA,"
    "window_dP\n",
    "state,X_nominal,cell,internal,radial,cx,cy,A,D,P,R,EL,C,fluid_mass,X,P_mean\n"};

PlantCellStateTable::~PlantCellStateTable()
{
  for (FILE *f : file)
    if (f) fclose(f);
}

/* ---------------------------------------------------------------------- */

std::string PlantCellStateTable::open(const std::string &path, int done, bool resume)
{
  if (path.empty()) return "";
  const std::string paths[2] = {path, path + ".cells"};
  for (int f = 0; f < 2; f++) {
    std::string kept = HEADER[f];
    if (resume) {
      std::ifstream in(paths[f]);
      std::string line;
      if (in && std::getline(in, line))    // header
        while (std::getline(in, line))
          if (!line.empty() && atoi(line.c_str()) >= 1 && atoi(line.c_str()) <= done)
            kept += line + "\n";
    }
    if (file[f]) fclose(file[f]);
    file[f] = fopen(paths[f].c_str(), "w");
    if (!file[f])
      return fmt::format("cannot open output file '{}': {}", paths[f], utils::getsyserror());
    fputs(kept.c_str(), file[f]);
    fflush(file[f]);
  }
  return "";
}

/* ---------------------------------------------------------------------- */

void PlantCellStateTable::write(int which, const std::string &row)
{
  if (!file[which]) return;
  fputs(row.c_str(), file[which]);
  fflush(file[which]);
}
