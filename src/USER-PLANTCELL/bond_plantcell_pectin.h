/* -*- c++ -*- ----------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers
------------------------------------------------------------------------- */

#ifdef BOND_CLASS
// clang-format off
BondStyle(plantcell/pectin,BondPlantCellPectin);
// clang-format on
#else

#ifndef LMP_BOND_PLANTCELL_PECTIN_H
#define LMP_BOND_PLANTCELL_PECTIN_H

#include "bond.h"

namespace LAMMPS_NS {

class BondPlantCellPectin : public Bond {
 public:
  BondPlantCellPectin(class LAMMPS *);
  ~BondPlantCellPectin() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double equilibrium_distance(int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_data(FILE *) override;
  double single(int, double, int, int, double &) override;
  void *extract(const char *, int &) override;

 protected:
  double *k_pectin;    // pectin layer stiffness k_pectin (force/distance), per bond type
  double *t_p;         // pectin layer thickness T_p = rest length (distance), per bond type

  void allocate();
};

}    // namespace LAMMPS_NS

#endif
#endif
