/* -*- c++ -*- ----------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers
------------------------------------------------------------------------- */

#ifdef BOND_CLASS
// clang-format off
BondStyle(plantcell/wall,BondPlantCellWall);
// clang-format on
#else

#ifndef LMP_BOND_PLANTCELL_WALL_H
#define LMP_BOND_PLANTCELL_WALL_H

#include "bond.h"
#include "plantcell_wall_law.h"
#include "plantcell_utils.h"

#include <array>
#include <vector>

namespace LAMMPS_NS {

class BondPlantCellWall : public Bond {
 public:
  BondPlantCellWall(class LAMMPS *);
  ~BondPlantCellWall() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double equilibrium_distance(int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void write_data(FILE *) override;
  double single(int, double, int, int, double &) override;
  void *extract(const char *, int &) override;

  // the pieces of eqns (2)-(3) and (8), also used by the tests through single()
  // eqn (2): stiff force magnitude along the bond, tension > 0,
  // F^e = G Z0 T0 (lambda - 1 / (alpha^2 lambda^5))
  double stiff_force(int type, double lambda) const
  {
    return g_mod[type] * z0[type] * t0[type] *
        PlantCellWallLaw::stiff_force_ratio(lambda, beta[type]);
  }
  double stiff_energy(int type, double lambda, double l0) const;
  // the wall's time-step bound sqrt(m/k) over all wall elements at their current masses,
  // k = 4 G Z0 T0 / L0 + k_wc + k_contact (the cell-cell contacts' share, plantcell_stability.h;
  // collective; HUGE_VAL without elements)
  double stable_dt(double k_contact = 0.0);
  // the largest pressure a free cell of fresh radius r0 can hold: the hoop balance
  // F^e(lambda) = P Z R with Z = alpha lambda Z0 (eqn 18) and R = lambda r0 has a solution only
  // for P <= G T0 max_lambda [lambda - 1/(alpha^2 lambda^5)] / (alpha lambda^2 r0)
  double max_turgor(double r0) const;

 protected:
  enum { DAMP_BOND, DAMP_FULL };
  // the per-type coefficients, in the order of the restart file
  std::array<double **, 9> coefficient_arrays()
  {
    return {&g_mod, &z0, &t0, &gamma, &k_wc, &beta, &a_wc, &b_wc, &moisture};
  }
  int damping;    // DAMP_BOND: dashpot along the bond (objective); DAMP_FULL: eqn (4) as printed

  // per bond type
  double *g_mod;          // shear modulus G (pressure)
  double *z0, *t0;        // initial cell height Z0 and wall thickness T0 (distance)
  double *gamma;          // damping constant gamma (force*time/distance), eqn (4)
  double *k_wc;           // contraction coefficient k_wc (force/distance), eqn (8)
  double *beta;           // cylindrical-cell constant beta of eqn (3)
  double *a_wc, *b_wc;    // empirical factors a, b of eqn (8)
  double *moisture;       // normalized moisture content X/X0 of eqn (8)
  double *r_max;          // upper bound of the bond length, for the communication cutoff check

  // eqn (2)'s energy per type as a table, for the beta it was built with (NaN: none, the
  // quadrature), and the beta of the last build tried
  std::vector<PlantCellWallLaw::StiffEnergyTable> energy_table;
  std::vector<double> energy_table_beta, energy_table_tried;
  void energy_tables();

  const class PlantCellRegistry *cells;    // X/X0 per cell, settling (optional)
  PlantCellUtils::DeferredFailure failure;    // found in compute(): raised on all ranks
  class PlantCellBondStore *store;         // per bond: L0 (rest width) and Lt0 (turgid width L'0)

  void allocate();
  int parse_damping(const char *value);
  // inline in bond_plantcell_wall.cpp, for its loop only
  void bond_state(int i1, int i2, double r, int type, double x, double &l0, double &lt0);
  double moisture_of(int i1, int type) const;
  double contraction_target(int type, double lt0, double x) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
