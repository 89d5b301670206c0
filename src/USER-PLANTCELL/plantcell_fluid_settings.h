/* -*- c++ -*- ----------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers

   fix plantcell/fluid's keywords: the fluid and wall atom types, the initial cell height Z0
   and turgor P_T, the beta of eqn (3), how often leaks are counted, the density tolerance of
   the health checks and the time-step option. Parsing with the bounds of every value; no
   LAMMPS state.
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_FLUID_SETTINGS_H
#define LMP_PLANTCELL_FLUID_SETTINGS_H

namespace LAMMPS_NS {

class Error;

class PlantCellFluidSettings {
 public:
  int ftype = 0, wtype = 0;    // fluid and wall atom types (0: no wall type)
  double beta = -1.0;    // eqn (3); < 0: not given (bond plantcell/wall's, resolved at init)
  int check_every = 100;       // steps between leak counts (0: never)
  double turgor = 0.0, z0 = 0.0, density_tol = 0.05;
  double dt_safety = 0.0;    // 'dt auto F': F; 0: 'dt fixed'

  // the keywords from arg[iarg] on (ntypes: the number of atom types); bad values are refused
  // through error->all
  void parse(Error *error, const char *style, int ntypes, int narg, char **arg, int iarg);
};

}    // namespace LAMMPS_NS

#endif
