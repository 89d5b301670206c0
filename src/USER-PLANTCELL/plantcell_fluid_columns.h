/* -*- c++ -*- ----------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers

   The fluid's per-atom columns in fix PLANTCELL_ATOM (plantcell_atom_store.h): the 2-d density
   rho* = Z rho (eqn 15), its rate (eqn 16, summed by pair plantcell/sph) and the viscosity
   correction. Their lookup, the half steps of rho* (velocity Verlet:
   rho*(t+dt) = rho*(t) + dt/2 [D(t) + D(t+dt)], eqn 16), the values of atoms still unset,
   and the forward communication of rho*, mass and correction. Owned by fix plantcell/fluid.
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_FLUID_COLUMNS_H
#define LMP_PLANTCELL_FLUID_COLUMNS_H

#include "pointers.h"

namespace LAMMPS_NS {

class PlantCellFluidColumns : protected Pointers {
 public:
  static constexpr int NCOMM = 3;    // values per atom in a forward communication

  explicit PlantCellFluidColumns(class LAMMPS *lmp) : Pointers(lmp) {}

  void fetch(const char *style);    // find the columns (errors if missing)
  double *rhostar() const;
  double *drhostar() const;
  double *visc_corr() const;

  // rho* += dtf x its rate, for the local atoms of the fluid type ftype (dtf = dt/2)
  void half_step(int ftype, double dtf) const;
  // where still unset (0): rho* = rhostar0 (Z0 rho0) and no correction (1)
  void fill_unset(int ftype, double rhostar0) const;
  int pack_forward(int n, const int *list, double *buf) const;
  void unpack_forward(int n, int first, const double *buf) const;

 private:
  int irho = -1, idrho = -1, ivisc = -1;    // indices in atom->dvector
};

}    // namespace LAMMPS_NS

#endif
