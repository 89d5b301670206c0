/* ----------------------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers

   compute plantcell/cell: per-cell geometry from the cell's wall polygon (Karunasena et al.
   2014, section 2.5 and Fig. 13): area, diameter, perimeter, roundness, elongation,
   compactness, moisture; and means over the internal cells normalized by the fresh state.
   The polygon sums are the ones fix plantcell/fluid reduces every step: no second pass.
------------------------------------------------------------------------- */

#include "compute_plantcell_cell.h"

#include "error.h"
#include "fix_plantcell_fluid.h"
#include "memory.h"
#include "modify.h"
#include "plantcell_registry.h"
#include "plantcell_utils.h"
#include "update.h"

#include <vector>

using namespace LAMMPS_NS;

static const char STYLE[] = "Compute plantcell/cell";

/* ---------------------------------------------------------------------- */

ComputePlantCellCell::ComputePlantCellCell(LAMMPS *_lmp, int narg, char **arg) :
    Compute(_lmp, narg, arg), cells(nullptr), nrows(0)
{
  if (narg != 3)
    error->all(FLERR, "{}: takes no arguments after the style, got '{}'", STYLE, arg[3]);
  if (igroup != 0)
    error->all(FLERR,
               "{}: use group 'all', got '{}' (it measures every cell; the internal ones "
               "are fix plantcell/drying's 'internal')",
               STYLE, arg[1]);
  vector_flag = 1;
  size_vector = NVEC;
  extvector = 0;
  array_flag = 1;
  size_array_cols = NCOL;
  extarray = 0;
  vector = new double[NVEC];
  find_registry();
  grow();
}

/* ---------------------------------------------------------------------- */

ComputePlantCellCell::~ComputePlantCellCell()
{
  delete[] vector;
  memory->destroy(array);
}

/* ---------------------------------------------------------------------- */

void ComputePlantCellCell::find_registry()
{
  auto fluid =
      dynamic_cast<FixPlantCellFluid *>(PlantCellUtils::find_fix_style(modify, "plantcell/fluid"));
  if (!fluid)
    error->all(FLERR, "{}: needs fix plantcell/fluid (the per-cell registry), defined first",
               STYLE);
  cells = &fluid->cells();
}

/* ---------------------------------------------------------------------- */

void ComputePlantCellCell::grow()
{
  if (cells->ncell() == nrows && array) return;
  memory->destroy(array);
  nrows = cells->ncell();
  memory->create(array, nrows, NCOL, "plantcell/cell:array");
  size_array_rows = nrows;
}

/* ---------------------------------------------------------------------- */

void ComputePlantCellCell::init()
{
  find_registry();
  grow();
}

/* ----------------------------------------------------------------------
   per cell (row = cell - 1): 0 area A, 1 diameter D = sqrt(4A/pi), 2 perimeter P,
   3 roundness R = 4 pi A / P^2, 4 elongation EL = major / minor axis, 5 compactness
   C = D / major axis, 6 nominal X/X0, 7 moisture reached (fluid mass / fresh fluid mass),
   8 internal (1/0), 9 fluid mass
------------------------------------------------------------------------- */

void ComputePlantCellCell::compute_array()
{
  invoked_array = update->ntimestep;
  grow();
  using R = PlantCellRegistry;
  double q[R::NQ];
  for (int c = 1; c <= nrows; c++) {
    double *row = array[c - 1];
    cells->cell_quantities(c, q);
    for (int k = 0; k < R::Q_FLUID_MASS; k++) row[k] = q[k];
    row[COL_X_NOMINAL] = cells->schedule().moisture[c];
    const double m0 = cells->fresh_fluid_mass(c);
    row[COL_MOISTURE] = (m0 > 0.0) ? q[R::Q_FLUID_MASS] / m0 : 1.0;
    row[COL_INTERNAL] = cells->schedule().internal[c];
    row[COL_FLUID_MASS] = q[R::Q_FLUID_MASS];
  }
}

/* ----------------------------------------------------------------------
   means over the internal cells, normalized by the fresh state (end of the schedule's first
   state; before that: by the current values): 0-5 A/A0 D/D0 P/P0 R/R0 EL/EL0 C/C0,
   6-11 their standard deviations, 12 mean moisture reached, 13 number of internal cells
------------------------------------------------------------------------- */

void ComputePlantCellCell::compute_vector()
{
  invoked_vector = update->ntimestep;
  using R = PlantCellRegistry;
  double mean[R::NQ], sd[R::NQ];
  cells->internal_means(cells->schedule().fresh, mean, sd);
  for (int k = 0; k < R::Q_FLUID_MASS; k++) {
    vector[k] = mean[k];
    vector[R::Q_FLUID_MASS + k] = sd[k];
  }
  vector[VEC_MOISTURE] = mean[R::Q_FLUID_MASS];
  int n = 0;
  for (int c = 1; c <= cells->ncell(); c++) n += cells->schedule().internal[c];
  vector[VEC_NINTERNAL] = n;
}
