/* -*- c++ -*- ----------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers

   The one per-step reduction over the cells: each rank sums the wall edges (bonds) and the
   fluid particles it owns, one MPI_Allreduce gives every cell its wall polygon (area,
   perimeter, centroid, moment ellipse: plantcell_polygon.h), fluid count and mass; then the
   cell height Z (eqn 18, plantcell_wall_law.h) and D/D0 (eqn 13). Owned by fix plantcell/fluid,
   which writes the results into the registry's geometry block.

   A cell's wall particles need consecutive atom IDs running counter-clockwise (the tissue
   builder writes them so); the wall edge i -> i+1 (and last -> first) is then directed.
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_WALL_GEOMETRY_H
#define LMP_PLANTCELL_WALL_GEOMETRY_H

#include "pointers.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {
class PlantCellRegistry;

class PlantCellWallGeometry : protected Pointers {
 public:
  PlantCellWallGeometry(class LAMMPS *, const char *style, int wall_type, int fluid_type);

  // the largest |rho/rho0 - 1| over the fluid (every rank), found on rank `rank` at its atom
  // `tag` (that rank's value: atom_tag() gives it to all); NONFINITE: a non-finite value at
  // that atom; FAILURE: a style reported a failure on rank `rank` (registry failure())
  static constexpr double NONFINITE = 1e300, FAILURE = 2e300;
  struct Deviation {
    double value;
    int rank;
    tagint tag;
  };
  // the atom of the largest deviation, on every rank (collective: only on the way to a stop)
  tagint atom_tag(const Deviation &dev);

  // at init: every cell's wall particles have consecutive IDs (error otherwise); beta: eqn
  // (3)'s, for the cell height Z of eqn (18)
  void init(int ncell, double beta);
  // the step's reduction; rhostar: per-atom Z rho (read before Z is updated, as the fluid
  // used it); returns the density deviation for the health checks
  Deviation update(PlantCellRegistry &cells, const double *rhostar, double rho0);
  // every rank gets all wall edges (cell, x1, y1, x2, y2), unwrapped, each bond once
  void gather_edges(std::vector<double> &all);
  int wall_type() const { return wtype; }
  // the first and last wall atom ID of cell c (set by init)
  tagint first_wall(int c) const { return tag_min[c]; }
  tagint last_wall(int c) const { return tag_max[c]; }
  int fluid_type() const { return ftype; }

 private:
  const char *style;
  int wtype, ftype;
  double beta = 0.5;    // eqn (3), set by init
  std::vector<tagint> tag_min, tag_max;    // wall atom ID range per cell
  std::vector<double> sums;
  // a wall edge of the bond list: entry n (atoms i0, i1) of cell `cell`, directed from i0
  // (i0_is_p) or from i1
  struct Edge {
    int n, i0, i1;
    tagint cell;
    bool i0_is_p;
  };
  std::vector<Edge> edges;    // the bond list's wall edges (wall_edges())
  bigint edges_stamp = -1;    // Neighbor::ncalls when they were found
  int edges_nbond = -1;       // the bond list's length then
  bool wall_edge(int n, tagint &c, bool &i0_is_p);
  const std::vector<Edge> &wall_edges();
  void edge_points(const Edge &e, double *pq) const;
  std::string bad_edge;    // a wall bond that does not join consecutive particles
};

}    // namespace LAMMPS_NS

#endif
