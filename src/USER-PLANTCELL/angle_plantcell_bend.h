/* -*- c++ -*- ----------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers
------------------------------------------------------------------------- */

#ifdef ANGLE_CLASS
// clang-format off
AngleStyle(plantcell/bend,AnglePlantCellBend);
// clang-format on
#else

#ifndef LMP_ANGLE_PLANTCELL_BEND_H
#define LMP_ANGLE_PLANTCELL_BEND_H

#include "angle.h"
#include "plantcell_topology_cache.h"
#include "plantcell_utils.h"

#include <cmath>

namespace LAMMPS_NS {

class AnglePlantCellBend : public Angle {
 public:
  AnglePlantCellBend(class LAMMPS *);
  ~AnglePlantCellBend() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double equilibrium_angle(int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_data(FILE *) override;
  double single(int, int, int, int) override;
  // virtual in Angle only from 2022 on (fix adapt angle): no 'override', so both versions build
  void *extract(const char *, int &);

  // signed turning (external) angle of the wall at atom 2, in the x-y plane
  static double turning_angle(const double *x1, const double *x2, const double *x3);
  // the same from the elements a = x2 - x1 and b = x3 - x2
  static double turning_angle(double ax, double ay, double bx, double by)
  {
    return atan2(ax * by - ay * bx, ax * bx + ay * by);
  }

 protected:
  enum { REF_CAPTURE, REF_FIXED };
  double *k_b;        // bending stiffness k_b (energy), eqn (7)
  int *ref_mode;      // reference external angle: captured per angle, or fixed per type
  double *phi_ref;    // the fixed reference external angle (radians), REF_FIXED only

  const class PlantCellRegistry *cells;    // bending off while settling (optional)
  PlantCellUtils::DeferredFailure failure;    // found in compute(): raised on all ranks
  class PlantCellBondStore *store;         // per angle, on the owning atom(s): captured reference
  PlantCellTopologyCache<3, double> references;    // phi0 per angle list entry (reference())

  void allocate();
  bool reference(int i1, int i2, int i3, int type, double phi, double &phi0);
  int find_angle(int i, tagint t1, tagint t2, tagint t3);
};

}    // namespace LAMMPS_NS

#endif
#endif
