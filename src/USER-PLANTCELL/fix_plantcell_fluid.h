/* -*- c++ -*- ----------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(plantcell/fluid,FixPlantCellFluid);
// clang-format on
#else

#ifndef LMP_FIX_PLANTCELL_FLUID_H
#define LMP_FIX_PLANTCELL_FLUID_H

#include "fix.h"
#include "plantcell_fluid_columns.h"
#include "plantcell_fluid_settings.h"
#include "plantcell_fluid_statistics.h"
#include "plantcell_stability.h"

#include <vector>

namespace LAMMPS_NS {
class PlantCellRegistry;
class PlantCellWallGeometry;
class PlantCellHealth;

// The cell fluid's integrator: owns the per-cell registry and the fluid's density and mass,
// reduces the cells' geometry once per step, runs the health checks, and calls fix
// plantcell/osmosis (if defined) for the mass exchange of eqn (19).
class FixPlantCellFluid : public Fix, protected PlantCellFluidSettings {
 public:
  FixPlantCellFluid(class LAMMPS *, int, char **);
  ~FixPlantCellFluid() override;
  void post_constructor() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void setup_pre_force(int) override;
  void initial_integrate(int) override;
  void pre_force(int) override;
  void final_integrate() override;
  void min_pre_force(int) override;
  void post_run() override;
  void end_of_step() override;
  void reset_dt() override;
  double compute_scalar() override;
  double compute_vector(int) override;
  double compute_array(int, int) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  double memory_usage() override;

  // per-atom state: a fix property/atom with these columns (created by whichever of the pair
  // style and this fix comes first, so that read_data can fill it)
  static void ensure_atom_state(class LAMMPS *);
  // the 2-d density rho* = Z rho (eqn 15), its rate (eqn 16) and the viscous Laplacian
  // correction (both written by pair plantcell/sph)
  double *rhostar() const { return columns.rhostar(); }
  double *drhostar() const { return columns.drhostar(); }
  double *visc_corr() const { return columns.visc_corr(); }

  const PlantCellRegistry &cells() const { return *registry; }
  PlantCellRegistry &cells_rw() { return *registry; }    // fix plantcell/drying: its block
  PlantCellHealth &health() { return *checks; }
  int fluid_type() const { return ftype; }
  int wall_type() const { return wtype; }
  double rho0() const { return rho_ref; }
  double k_eos() const { return k_mod; }
  // fix plantcell/coarse without pair plantcell/sph: rho0 and K of eqn (14)
  const PlantCellWallGeometry &wall_geometry() const { return *geometry; }
  bigint fluid_atoms() const { return nfluid_all; }    // at the last init
  double pressure_of(int i) const;    // P of eqn (14) of fluid atom i
  void fluid_statistics();            // per-cell mean pressure, rms density (once per step)
  double mean_pressure(int c) const { return stats.mean_pressure(c); }
  double density_rms() const { return stats.density_rms(); }
  double density_deviation() const { return max_deviation; }
  int ncell_grow();    // grow the registry to the largest molecule ID; returns the count
  struct PlantCellStability::Bounds bounds();    // time-step bounds now (collective)
  void wall_mass_changed();    // the wall masses changed (drying, coarse): dt auto (collective)
  // simulated time since the first run's setup: the sum of the steps' dt (with 'dt auto' dt
  // changes; LAMMPS 29Sep2021 keeps no elapsed time in restart files), continued by restarts
  double elapsed_time() const { return elapsed; }

  // per-cell array columns
  enum {
    COL_AREA,
    COL_PERIMETER,
    COL_DIAMETER,
    COL_Z,
    COL_DRATIO,
    COL_NFLUID,
    COL_MFLUID,
    COL_PMEAN,
    NCOL
  };
  // global vector entries (f_ID[1] ... f_ID[4] in an input)
  enum { VEC_DEVIATION, VEC_LEAKS, VEC_PRESSURE, VEC_MASS, NVEC };

 protected:
  double rho_ref, k_mod, dtf;
  int leaks_last;
  bigint nfluid_all;    // fluid atoms at init
  double max_deviation;
  PlantCellFluidColumns columns;     // the per-atom rho*, its rate, the correction
  PlantCellFluidStatistics stats;    // per-cell mean pressure, rms density
  PlantCellRegistry *registry;
  PlantCellWallGeometry *geometry;
  PlantCellHealth *checks;
  class FixPlantCellOsmosis *osmosis;
  class PlantCellForceState *force_state;
  class PlantCellTimeStep *time_step;    // 'dt auto F', else null
  double elapsed;                        // see elapsed_time()
  double restored_dt;                    // 'dt auto': the restart file's dt, until setup
};

}    // namespace LAMMPS_NS

#endif
#endif
