/* ----------------------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers
------------------------------------------------------------------------- */

#include "plantcell_registry.h"

#include "plantcell_polygon.h"

#include <algorithm>
#include <cmath>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

void PlantCellRegistry::resize(int n)
{
  if (n <= n_) return;
  const int n1 = n + 1;
  for (auto *v : {&geom_.area, &geom_.perimeter, &geom_.cx, &geom_.cy, &geom_.major, &geom_.minor,
                  &geom_.ref_x, &geom_.ref_y, &geom_.perimeter0, &geom_.diameter0, &geom_.mfluid})
    v->resize(n1, 0.0);
  geom_.z.resize(n1, z0_);
  geom_.d_ratio.resize(n1, 1.0);
  geom_.nfluid.resize(n1, 0);
  sched_.turgor.resize(n1, turgor0_);
  sched_.moisture.resize(n1, 1.0);
  sched_.target_mass.resize(n1, 0.0);
  sched_.internal.resize(n1, 1);
  coarse_.mass.resize(n1, 0.0);
  coarse_.pressure.resize(n1, 0.0);
  coarse_.inertia.resize(n1, 0.0);
  if (!sched_.fresh.empty()) sched_.fresh.resize(NQ * n1, 0.0);
  n_ = n;
}

/* ---------------------------------------------------------------------- */

void PlantCellRegistry::cell_quantities(int c, double *q) const
{
  using namespace PlantCellPolygon;
  const double a = std::fmax(geom_.area[c], 0.0);
  q[Q_AREA] = a;
  q[Q_DIAMETER] = diameter(a);
  q[Q_PERIMETER] = geom_.perimeter[c];
  q[Q_ROUNDNESS] = roundness(a, geom_.perimeter[c]);
  q[Q_ELONGATION] = elongation(geom_.major[c], geom_.minor[c]);
  q[Q_COMPACTNESS] = compactness(a, geom_.major[c]);
  q[Q_FLUID_MASS] = geom_.mfluid[c];
}

/* ---------------------------------------------------------------------- */

void PlantCellRegistry::internal_means(const std::vector<double> &ref, double *mean,
                                       double *sd) const
{
  double sum[NQ] = {0}, sq[NQ] = {0}, q[NQ];
  int n = 0;
  for (int c = 1; c <= n_; c++) {
    if (!sched_.internal[c] || geom_.perimeter[c] <= 0.0) continue;
    cell_quantities(c, q);
    for (int k = 0; k < NQ; k++) {
      const double r = ref.empty() ? 1.0 : ref[NQ * c + k];
      const double v = (r != 0.0) ? q[k] / r : 0.0;
      sum[k] += v;
      sq[k] += v * v;
    }
    n++;
  }
  for (int k = 0; k < NQ; k++) {
    mean[k] = n ? sum[k] / n : 0.0;
    sd[k] = (n > 1) ? std::sqrt(std::fmax(0.0, (sq[k] - n * mean[k] * mean[k]) / (n - 1))) : 0.0;
  }
}

/* ---------------------------------------------------------------------- */

bool PlantCellRegistry::largest_reach(double &dmax) const
{
  dmax = 0.0;
  bool drying = true;
  for (int c = 1; c <= n_; c++) {
    if (geom_.nfluid[c] <= 0) continue;
    double reach = geom_.d_ratio[c];
    const size_t k = (size_t) NQ * c + Q_DIAMETER;
    if (sched_.later_states_settle && sched_.fresh.size() > k && geom_.diameter0[c] > 0.0)
      reach = std::max(reach, sched_.fresh[k] / geom_.diameter0[c]);
    dmax = std::max(dmax, reach);
    if (!(sched_.moisture[c] < 1.0)) drying = false;
  }
  return drying;
}

/* ---------------------------------------------------------------------- */

std::vector<double> PlantCellRegistry::radial_positions() const
{
  const Geometry &g = geom_;
  std::vector<double> radial(n_ + 1, 0.0);
  double sx = 0.0, sy = 0.0, n = 0.0, rmax = 0.0;
  for (int c = 1; c <= n_; c++)
    if (g.area[c] > 0.0) {
      sx += g.cx[c];
      sy += g.cy[c];
      n += 1.0;
    }
  if (n > 0.0) {
    sx /= n;
    sy /= n;
  }
  for (int c = 1; c <= n_; c++) {
    if (g.area[c] > 0.0)
      radial[c] = std::sqrt((g.cx[c] - sx) * (g.cx[c] - sx) + (g.cy[c] - sy) * (g.cy[c] - sy));
    rmax = std::max(rmax, radial[c]);
  }
  for (int c = 1; c <= n_; c++) radial[c] = (rmax > 0.0) ? radial[c] / rmax : 0.0;
  return radial;
}
