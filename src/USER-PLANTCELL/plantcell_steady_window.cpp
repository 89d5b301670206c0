/* ----------------------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers
------------------------------------------------------------------------- */

#include "plantcell_steady_window.h"

#include "fix_plantcell_fluid.h"
#include "plantcell_registry.h"

#include <algorithm>
#include <cmath>

using namespace LAMMPS_NS;

bigint PlantCellSteadyWindow::sample_every() const
{
  return std::max((bigint) 1, std::min((bigint) SAMPLE_EVERY, window));
}

void PlantCellSteadyWindow::start_state()
{
  have_ref = 0;
  samples = 0;
  da = dp = -1.0;
}

void PlantCellSteadyWindow::reset(int ncell)
{
  sum_area.assign(ncell + 1, 0.0);
  sum_pressure.assign(ncell + 1, 0.0);
  samples = 0;
  have_ref = 0;
}

void PlantCellSteadyWindow::sample(FixPlantCellFluid *fluid)
{
  const PlantCellRegistry &cells = fluid->cells();
  const int ncell = cells.ncell();
  const auto &g = cells.geometry();
  const auto &internal = cells.schedule().internal;
  fluid->fluid_statistics();    // collective; once per step
  sum_area.resize(ncell + 1, 0.0);
  sum_pressure.resize(ncell + 1, 0.0);
  for (int c = 1; c <= ncell; c++) {
    if (!internal[c]) continue;
    sum_area[c] += g.area[c];
    sum_pressure[c] += fluid->mean_pressure(c);
  }
  samples++;
}

bool PlantCellSteadyWindow::check(FixPlantCellFluid *fluid, MPI_Comm world)
{
  const PlantCellRegistry &cells = fluid->cells();
  const int ncell = cells.ncell();
  const auto &internal = cells.schedule().internal;
  const double floor = PRESSURE_FLOOR * cells.turgor0();
  area.resize(ncell + 1, 0.0);
  pressure.resize(ncell + 1, 0.0);
  sum_area.resize(ncell + 1, 0.0);
  sum_pressure.resize(ncell + 1, 0.0);
  double change[2] = {0.0, 0.0};    // largest |dA|/A, |dP|/max(|P|, floor)
  const double inv = samples > 0 ? 1.0 / samples : 0.0;
  for (int c = 1; c <= ncell; c++) {
    if (!internal[c]) continue;
    const double a = sum_area[c] * inv, p = sum_pressure[c] * inv;
    const double a0 = area[c], p0 = pressure[c];
    change[0] = std::max(change[0], a0 > 0.0 ? std::fabs(a - a0) / a0 : 1.0);
    change[1] = std::max(change[1], std::fabs(p - p0) / std::max(std::fabs(p0), floor));
    area[c] = a;
    pressure[c] = p;
    sum_area[c] = sum_pressure[c] = 0.0;
  }
  samples = 0;
  const bool compared = have_ref != 0;
  have_ref = 1;
  if (!compared) return false;
  MPI_Bcast(change, 2, MPI_DOUBLE, 0, world);    // every rank decides alike
  da = change[0];
  dp = change[1];
  return da < tol && dp < PRESSURE_TOL_FACTOR * tol;
}

void PlantCellSteadyWindow::pack(std::vector<double> &buf, int ncell) const
{
  buf.push_back((double) have_ref);
  buf.push_back(da);
  buf.push_back(dp);
  buf.push_back((double) samples);
  auto at = [](const std::vector<double> &v, int c) { return c < (int) v.size() ? v[c] : 0.0; };
  for (int c = 1; c <= ncell; c++) {
    buf.push_back(at(area, c));
    buf.push_back(at(pressure, c));
    buf.push_back(at(sum_area, c));
    buf.push_back(at(sum_pressure, c));
  }
}

int PlantCellSteadyWindow::unpack(const double *list, int m, int ncell)
{
  have_ref = (int) list[m++];
  da = list[m++];
  dp = list[m++];
  samples = (bigint) list[m++];
  for (auto *v : {&area, &pressure, &sum_area, &sum_pressure}) v->assign(ncell + 1, 0.0);
  for (int c = 1; c <= ncell; c++) {
    area[c] = list[m++];
    pressure[c] = list[m++];
    sum_area[c] = list[m++];
    sum_pressure[c] = list[m++];
  }
  return m;
}
