/* -*- c++ -*- ----------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(plantcell/sph,PairPlantCellSPH);
// clang-format on
#else

#ifndef LMP_PAIR_PLANTCELL_SPH_H
#define LMP_PAIR_PLANTCELL_SPH_H

#include "pair.h"
#include "plantcell_sph_loop.h"

namespace LAMMPS_NS {

class PairPlantCellSPH : public Pair {
 public:
  PairPlantCellSPH(class LAMMPS *);
  ~PairPlantCellSPH() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void read_restart(FILE *) override;
  void write_data(FILE *) override;
  void write_data_all(FILE *) override;
  double single(int, int, int, int, double, double, double, double &) override;
  void *extract(const char *, int &) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

  // fluid CFL and viscous bounds of the time step at the smallest current h (collective)
  void stable_dt(double &dt_fluid, double &dt_viscous) const;

 protected:
  double **rho0, **k_mod, **mu, **h0, **hmax;    // per type pair (fluid-fluid)
  // the largest D/D0 the cutoff of this run holds: 2 h0 x this (init_one)
  double h_cut_ratio;
  int cut_follow;    // 'cutoff follow' (default): in drying states 2 h0 (D/D0 + margin); 0: hmax
  // room for a cell to grow within a run above the largest D/D0 at its start (inflation to
  // turgor stretches a wall by about 4 %)
  static constexpr double CUT_MARGIN = 0.05;
  int **visc_corrected;    // Laplacian renormalization on/off
  double **cut;
  class FixPlantCellFluid *fluid;    // the integrator: per-atom rho*, the per-cell registry
  PlantCellSPHLoop loop;             // the force evaluation (plantcell_sph_loop.h)
  friend class PlantCellSPHLoop;     // it tallies its pairs' energy and virial (ev_tally_xyz)

  void allocate();
  void ensure_masses();
};

}    // namespace LAMMPS_NS

#endif
#endif
