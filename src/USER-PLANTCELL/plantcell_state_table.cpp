/* ----------------------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers
------------------------------------------------------------------------- */

#include "plantcell_state_table.h"

#include "plantcell_registry.h"
#include "utils.h"

#include <cstdlib>
#include <fstream>

using namespace LAMMPS_NS;

const char *const PlantCellStateTable::HEADER[2] = {
    "state,X_nominal,time,P_T,P_mean,moisture,A,A_sd,D,D_sd,P,P_sd,R,R_sd,EL,EL_sd,C,C_sd,"
    "area_change_last10pct,leaks,intrusions,density_deviation,density_rms,steps,steady,window_dA,"
    "window_dP\n",
    "state,X_nominal,cell,internal,radial,cx,cy,A,D,P,R,EL,C,fluid_mass,X,P_mean,model\n"};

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

/* ---------------------------------------------------------------------- */

void PlantCellStateTable::write_state(const State &s, const PlantCellRegistry &cells,
                                      const std::vector<double> &radial,
                                      const std::function<double(int)> &p_cell)
{
  using R = PlantCellRegistry;
  std::string row = fmt::format("{},{},{},{},{},{}", s.state, s.x, s.time, s.turgor, s.p_mean,
                                s.mean[R::Q_FLUID_MASS]);
  for (int k = 0; k < R::Q_FLUID_MASS; k++) row += fmt::format(",{},{}", s.mean[k], s.sd[k]);
  row += fmt::format(",{},{},{},{},{},{},{},{},{}\n", s.area_change, s.leaks, s.intrusions,
                     s.density_deviation, s.density_rms, s.steps, s.steady ? 1 : 0, s.window_da,
                     s.window_dp);
  write(STATES, row);
  const auto &g = cells.geometry();
  const auto &internal = cells.schedule().internal;
  std::string rows;
  double q[R::NQ];
  for (int c = 1; c <= cells.ncell(); c++) {
    cells.cell_quantities(c, q);
    rows += fmt::format("{},{},{},{},{},{},{}", s.state, s.x, c, internal[c], radial[c], g.cx[c],
                        g.cy[c]);
    for (int k = 0; k < R::NQ; k++) rows += fmt::format(",{}", q[k]);
    // the cell's fluid model: one mass (fix plantcell/coarse) or SPH particles
    rows += fmt::format(",{},{},{}\n", cells.schedule().moisture[c], p_cell(c),
                        cells.is_coarse(c) ? "coarse" : "sph");
  }
  write(CELLS, rows);
}
