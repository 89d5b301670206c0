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

#include <string>
#include <vector>

namespace LAMMPS_NS {

// The per-cell registry of PLANTCELL and the integrator of the fluid's density and mass.
// One instance per simulation; pair plantcell/sph reads it, nothing keeps a private copy.
class FixPlantCellDrying : public Fix {
 public:
  static constexpr int NQ = 7;    // per-cell quantities: A, D, P, R, EL, C, fluid mass
  FixPlantCellDrying(class LAMMPS *, int, char **);
  void cell_quantities(int c, double *q) const;
  const std::vector<double> &fresh_reference() const { return fresh; }
  double fresh_fluid_mass(int c) const { return fresh.empty() ? 0.0 : fresh[NQ * c + 6]; }
  int internal(int c) const { return is_internal.empty() ? 1 : is_internal[c]; }
  void internal_means(const std::vector<double> &ref, double *mean, double *sd) const;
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
  std::vector<double> p_turgor;     // P_T, eqn (14)
  std::vector<double> p_osmotic;    // Pi, eqn (19)
  std::vector<double> l_p;          // wall permeability L_p, eqn (19)
  std::vector<double> z_cell;       // cell height Z, eqn (18)
  std::vector<double> d_ratio;      // D / D0, eqn (13)
  std::vector<double> area, perimeter, perimeter0, diameter0, area_c;
  std::vector<double> cx, cy, major, minor;    // centroid, second-moment ellipse axes
  std::vector<double> moisture;                // X/X0 per cell, eqn (8) (read by the wall bond)
  std::vector<int> nfluid;
  std::vector<double> mfluid, mflux_total, p_mean, p_sq, rho_mean;

  // per atom: 2-d density rho* = Z rho (eqn 15) and its rate d rho*/dt (eqn 16);
  // the viscous Laplacian correction c = -2 / tr(M) of the last step and its accumulator tr(M)
  double *rhostar, *drhostar, *visc_corr, *trace_m;
  double **rho_pressure;    // per-atom output (f_ID[1] rho, f_ID[2] P)

  double rho_of(int i) const;        // 3-d density rho = rho*/Z of atom i (local or ghost)
  double rho0, k_mod;                // EOS constants of the fluid, from pair plantcell/sph
  int bending_on, contraction_on;    // off during a state's settling phase (section 2.5)
  double contraction_scale;          // 0 -> 1: contraction ramped in after settling
  bool schedule() const { return !states.empty(); }

 protected:
  double z0, beta;
  int area_total;
  int check_every;
  double density_tol;
  double dtf;
  int leaks_last;
  double max_deviation;
  class Pair *sph;
  bigint stats_step;
  double density_rms;    // rms of rho/rho0 - 1 over all fluid, at the last statistics // step of
                         // the last fluid_statistics()

  // moisture schedule (section 2.5)
  std::vector<double> states;    // X/X0 of each state
  bigint steps_per_state;
  double settle_fraction, hardening;
  int scale_wall_mass;
  int water_mass;        // 1: eqn (19) drains cells to X/X0 of their mass, 0: to their turgor
  int state;             // index of the current state, -1 before the schedule starts
  bigint state_start;    // step at which it started
  int internal_group;
  std::string csv_path;
  FILE *csv, *csv_cells;    // per-state means; per-state per-cell values
  int intrusions_last;
  std::vector<double> ref_x, ref_y, radial;    // per cell: reference point, radial position
  std::vector<double> fresh;                   // per cell x 7: values at the end of state 0
  double area_at_90;                           // mean internal area at 90 % of the state

  std::vector<int> is_internal;
  bool wall_edge(int n, tagint &c, double *pq) const;
  void gather_wall_edges(std::vector<double> &);
  static bool inside_polygon(const double *p, const std::vector<double> &all,
                             const std::vector<int> &edges);
  double cell_moisture(int i, int c) const;
  double target_mass_ratio(int i, int c, bigint k) const;
  void start_state(int);
  void end_state();
  int count_intrusions();

  std::vector<tagint> tag_min, tag_max;
  std::vector<double> flux_local;    // mass exchanged on this rank since the last reduction

  double p_turgor0, p_osmotic0, l_p0;    // values for cells without their own

  int count_cells();
  void fill_masses(bool required);
  void resize_cells(int);
  void cell_geometry();
  void fluid_statistics();
  void check_health(bool leaks);
  int count_leaks();
  void exchange_mass();
};

}    // namespace LAMMPS_NS

#endif
#endif
