/* -*- c++ -*- ----------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(plantcell/drying,FixPlantCellDrying);
// clang-format on
#else

#ifndef LMP_FIX_PLANTCELL_DRYING_H
#define LMP_FIX_PLANTCELL_DRYING_H

#include "fix.h"

#include <vector>

namespace LAMMPS_NS {

// The per-cell registry of PLANTCELL and the integrator of the fluid's density and mass.
// One instance per simulation; pair plantcell/sph reads it, nothing keeps a private copy.
class FixPlantCellDrying : public Fix {
 public:
  FixPlantCellDrying(class LAMMPS *, int, char **);
  ~FixPlantCellDrying() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void setup_pre_force(int) override;
  void initial_integrate(int) override;
  void pre_force(int) override;
  void final_integrate() override;
  void end_of_step() override;
  double compute_scalar() override;
  double compute_vector(int) override;
  double compute_array(int, int) override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  double memory_usage() override;

  // --- the registry, indexed by cell = molecule ID (1..ncell) ---
  int ncell;
  int wall_type, fluid_type;
  std::vector<double> p_turgor;  // P_T, eqn (14)
  std::vector<double> p_osmotic; // Pi, eqn (19)
  std::vector<double> l_p;       // wall permeability L_p, eqn (19)
  std::vector<double> z_cell;    // cell height Z, eqn (18)
  std::vector<double> d_ratio;   // D / D0, eqn (13)
  std::vector<double> area, perimeter, perimeter0, diameter0, area_c;
  std::vector<int> nfluid;
  std::vector<double> mfluid, mflux_total, p_mean, p_sq, rho_mean;

  // per atom: 2-d density rho* = Z rho (eqn 15) and its rate d rho*/dt (eqn 16);
  // the viscous Laplacian correction c = -2 / tr(M) of the last step and its accumulator tr(M)
  double *rhostar, *drhostar, *visc_corr, *trace_m;

  double rho_of(int i) const; // 3-d density rho = rho*/Z of atom i (local or ghost)
  double rho0, k_mod;         // EOS constants of the fluid, from pair plantcell/sph

 protected:
  double z0, beta;
  int area_total;
  int check_every;
  double density_tol;
  double dtf;
  int leaks_last;
  double max_deviation;
  int comm_mode;
  class Pair *sph;
  bigint stats_step;    // step of the last fluid_statistics()
  std::vector<tagint> tag_min, tag_max;
  std::vector<double> flux_local; // mass exchanged on this rank since the last reduction

  double p_turgor0, p_osmotic0, l_p0; // values for cells without their own

  int count_cells();
  void fill_masses(bool required);
  void resize_cells(int);
  void cell_geometry();
  void fluid_statistics();
  void check_health(bool leaks);
  int count_leaks();
  void exchange_mass();
};

} // namespace LAMMPS_NS

#endif
#endif
