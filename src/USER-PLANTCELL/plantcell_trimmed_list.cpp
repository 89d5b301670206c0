/* ----------------------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers
------------------------------------------------------------------------- */

#include "plantcell_trimmed_list.h"

#include "neigh_list.h"
#include "neighbor.h"

#include <algorithm>

using namespace LAMMPS_NS;

bool PlantCellTrimmedList::update(const NeighList *list, const Neighbor *neighbor,
                                  const tagint *cell_of, double **x, int nlocal, double two_h0,
                                  const double *d_ratio, int ncell, double cut)
{
  const bool at_build = neighbor->ago == 0;
  if (!at_build) {    // untrimmed: LAMMPS' list serves until its next build
    bool valid = true;
    for (int c = 1; c <= ncell && trimmed; c++) valid = valid && two_h0 * d_ratio[c] <= reach[c];
    if (!trimmed || valid) return trimmed;
  }
  trimmed = false;
  if (neighbor->every != 1 || neighbor->delay != 0 || !neighbor->dist_check || neighbor->build_once)
    return false;
  const double closing = at_build ? neighbor->skin : 2.0 * neighbor->skin;
  reach.assign(ncell + 1, 0.0);
  std::vector<double> keep_sq(ncell + 1, 0.0);
  bool any = false;
  for (int c = 1; c <= ncell; c++) {
    reach[c] = std::min(cut, two_h0 * d_ratio[c] * (1.0 + MARGIN));
    const double keep = (reach[c] + closing) * (1.0 + 1e-12);    // round-off: keep more
    keep_sq[c] = keep * keep;
    any = any || keep < cut + neighbor->skin;
  }
  if (!any) return false;

  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  std::vector<int> offset(inum + 1);
  jlist.clear();
  for (int ii = 0; ii < inum; ii++) {
    offset[ii] = (int) jlist.size();
    const int i = ilist[ii];
    const tagint cell = cell_of[i];
    if (cell < 0) continue;
    const int *js = firstneigh[i];
    for (int jj = 0; jj < numneigh[i]; jj++) {
      const int j = js[jj] & NEIGHMASK;
      if (cell_of[j] != cell) continue;
      const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
      if (dx * dx + dy * dy + dz * dz < keep_sq[cell]) jlist.push_back(js[jj]);
    }
  }
  offset[inum] = (int) jlist.size();
  // indexed like LAMMPS' list (by atom), so that the loop reads either the same way
  first.resize(nlocal);
  num.resize(nlocal);
  for (int ii = 0; ii < inum; ii++) {
    first[ilist[ii]] = jlist.data() + offset[ii];
    num[ilist[ii]] = offset[ii + 1] - offset[ii];
  }
  trimmed = true;
  return true;
}
