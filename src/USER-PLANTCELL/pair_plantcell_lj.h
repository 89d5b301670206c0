/* -*- c++ -*- ----------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(plantcell/lj,PairPlantCellLJ);
// clang-format on
#else

#ifndef LMP_PAIR_PLANTCELL_LJ_H
#define LMP_PAIR_PLANTCELL_LJ_H

#include "pair.h"

namespace LAMMPS_NS {

class PairPlantCellLJ : public Pair {
 public:
  PairPlantCellLJ(class LAMMPS *);
  ~PairPlantCellLJ() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_data(FILE *) override;
  void write_data_all(FILE *) override;
  double single(int, int, int, int, double, double, double, double &) override;

  static constexpr int MAXTERM = 4;
  enum { REPULSIVE = 0, ATTRACTIVE = 1 };
  enum { CELLS_ANY = 0, CELLS_SAME = 1, CELLS_OTHER = 2 };

  // one LJ-type term of eqns (5)-(6): f = f0 [(r0/r)^8 - (r0/r)^4] / r^2 on the separation
  // vector, acting for r < r0 (repulsive) or r0 < r < rc (attractive), between particles of
  // the same cell, of different cells, or any
  struct Term {
    int branch, cells;
    double f0, r0, rc;
  };
  static double term_force(const Term &t, double r, double &energy);
  // the largest design slope (plantcell_stability.h) of the repulsive terms between types i
  // and j that act between cells, N/m; 0 without one
  double contact_stiffness(int i, int j) const;

 protected:
  int **nterm;     // number of terms per type pair (0 = no interaction)
  Term ***term;    // term[i][j][k]
  double **cut;
  bigint start_checked;    // the first step whose forces were checked for cells in contact
  double closest_start;    // smallest r / r0 of a cell-cell repulsion at that step
  void check_start(int i, int j, const Term &t, double r);

  void allocate();
  // one coefficient line; both_types: "I J terms" (PairIJ Coeffs), else "I terms" (Pair Coeffs)
  void write_terms(FILE *fp, int i, int j, bool both_types);
};

}    // namespace LAMMPS_NS

#endif
#endif
