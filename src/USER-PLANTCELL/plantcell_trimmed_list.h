/* -*- c++ -*- ----------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers

   The neighbours pair plantcell/sph's loop visits: LAMMPS' list, or a copy of it without the
   pairs that cannot come inside their cell's kernel (r < 2h, h = h0 D/D0) before the copy is
   made again. LAMMPS' list holds every pair within the cutoff + skin; in a fresh state (the
   cutoff at hmax) a quarter of them stays outside every kernel. The copy keeps, in the list's
   order, the pairs of one cell within R_c + s, R_c = 2h (1 + MARGIN) of the cell at the copy,
   s the distance a pair can have closed since: with LAMMPS rebuilding whenever an atom moved
   half the skin (every 1, delay 0, check yes) s = skin if copied at a rebuild, 2 skin between
   rebuilds (each atom within skin/2 of its position at the rebuild, then and later). It is
   made again at every rebuild and when a cell's 2h grows past its R_c, so every pair the loop
   would use is in it and the loop sums the same pairs in the same order. Without that rebuild
   guarantee, or with nothing to leave out, the loop reads LAMMPS' list.
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_TRIMMED_LIST_H
#define LMP_PLANTCELL_TRIMMED_LIST_H

#include "lmptype.h"

#include <vector>

namespace LAMMPS_NS {

class NeighList;
class Neighbor;

class PlantCellTrimmedList {
 public:
  static constexpr double MARGIN = 0.02;    // room for 2h to grow before the next copy

  // a new run: the next update() decides again
  void reset() { trimmed = false; }
  // before a force evaluation: the copy made again if needed (cell_of: a fluid atom's cell, -1
  // for others; cell c's kernel reach is two_h0 x d_ratio[c], c = 1..ncell; cut: the list's
  // cutoff without the skin). True when the loop is to read numneigh()/firstneigh()
  bool update(const NeighList *list, const Neighbor *neighbor, const tagint *cell_of,
              double **x, int nlocal, double two_h0, const double *d_ratio, int ncell, double cut);
  const int *numneigh() const { return num.data(); }
  int *const *firstneigh() const { return first.data(); }

 private:
  bool trimmed = false;
  std::vector<int> jlist, num;    // the copy: num[i] neighbours of atom i from first[i]
  std::vector<int *> first;
  std::vector<double> reach;      // per cell: R_c of the copy
};

}    // namespace LAMMPS_NS

#endif
