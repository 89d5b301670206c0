/* -*- c++ -*- ----------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers

   The health checks that stop a failing run, in the order that finds the true cause first:
   non-finite values, then the fluid density, then the wall polygons (area), then leaks (fluid
   outside its cell's wall) and intrusions (wall particles inside another cell). Owned by fix
   plantcell/fluid; fix plantcell/drying asks for leaks and intrusions at the end of each state.
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_HEALTH_H
#define LMP_PLANTCELL_HEALTH_H

#include "plantcell_stability.h"
#include "plantcell_wall_geometry.h"

#include <functional>

#include <vector>

namespace LAMMPS_NS {

class PlantCellHealth : protected Pointers {
 public:
  // bounds: the time-step bounds now (collective), to judge whether dt is the cause
  // turgor_max(r0): the largest turgor a free cell of fresh radius r0 holds (HUGE_VAL: any)
  PlantCellHealth(class LAMMPS *, const char *style, PlantCellWallGeometry *geometry,
                  double density_tolerance, std::function<PlantCellStability::Bounds()> bounds,
                  std::function<double(double)> turgor_max);

  // every step, after the reduction: stop on a non-finite value, a density outside
  // rho0 (1 +- tolerance) or a wall polygon with no area
  void check_step(const PlantCellWallGeometry::Deviation &dev, const PlantCellRegistry &cells);
  // a particle that would move more than the neighbour skin in the next step: pairs would be
  // missed and particles lost (LAMMPS' "bond atoms missing"); stops with the likely cause
  void check_motion(const PlantCellRegistry &cells);
  // every BOUNDARY_EVERY steps (from check_motion): an atom within twice the fastest atom's
  // travel until the next check of a fixed box face stops the run, naming it
  static constexpr int BOUNDARY_EVERY = 100;
  void check_boundary(const PlantCellRegistry &cells, double margin, double vmax);
  // fluid particles outside their own cell's wall polygon (even-odd rule); collective
  int count_leaks(int ncell);
  // wall particles inside another cell's wall polygon; collective
  int count_intrusions(int ncell);
  // where the last count found its first offender (lowest atom ID): "fluid atom 12 of cell 3
  // at (x, y)"; empty if none
  const std::string &leak_where() const { return where[0]; }
  const std::string &intrusion_where() const { return where[1]; }
  // the cause of a failing run judged from the numbers (collective)
  std::string likely_cause(const PlantCellRegistry &cells);
  double tolerance() const { return density_tol; }
  // at init: the fluid type has atoms if others do, every cell with fluid has a wall
  void check_topology(bigint nf_all, int ncell);
  // at init: the beta of eqn (3) for the cell height (eqn 18): fix plantcell/fluid's Z0 and
  // beta (if given: beta >= 0) must equal bond plantcell/wall's; beta not given: the wall
  // bond's (every plantcell/wall type the same), 0.5 without a wall bond
  double height_law_beta(double z0, double beta);

 private:
  const char *style;
  PlantCellWallGeometry *geom;
  double density_tol;
  std::function<PlantCellStability::Bounds()> bounds;
  std::function<double(double)> turgor_max;
  std::string where[2];
  // collective: the offender with the lowest ID over all ranks, described (k: 0 leak, 1 wall)
  void describe_first(int k, tagint tag, const double *info);
  void keep_lowest(int i, const double *p, int other, tagint &first, double *info);
  static bool inside_polygon(const double *p, const std::vector<double> &all,
                             const std::vector<int> &edges);
  static void inner_disc(const std::vector<double> &all, const std::vector<int> &edges,
                         double *disc);
};

}    // namespace LAMMPS_NS

#endif
