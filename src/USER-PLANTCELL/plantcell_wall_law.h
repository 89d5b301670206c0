/* -*- c++ -*- ----------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers

   The cylindrical cell's height law, the one place it is coded:
   eqn (3)  alpha(lambda) = sqrt([beta + sqrt(beta^2 - 4 (beta - 1) / lambda^6)] / 2)
   eqn (18) Z = alpha(lambda) lambda Z0
   Karunasena et al., Soft Matter 2014. Used by bond plantcell/wall (per element stretch) and by
   fix plantcell/fluid (per cell, lambda = perimeter / fresh perimeter: doc/errata.rst, E10).
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_WALL_LAW_H
#define LMP_PLANTCELL_WALL_LAW_H

#include <cmath>

namespace LAMMPS_NS {
namespace PlantCellWallLaw {

  // eqn (3): alpha(lambda) for the constant beta in [0, 1]; alpha(1) = 1
  inline double alpha(double lambda, double beta)
  {
    const double l6 = lambda * lambda * lambda * lambda * lambda * lambda;
    return std::sqrt(0.5 * (beta + std::sqrt(beta * beta - 4.0 * (beta - 1.0) / l6)));
  }

  // eqn (18): cell height Z at the mean wall stretch lambda
  inline double cell_height(double lambda, double beta, double z0)
  {
    return alpha(lambda, beta) * lambda * z0;
  }

}    // namespace PlantCellWallLaw
}    // namespace LAMMPS_NS

#endif
