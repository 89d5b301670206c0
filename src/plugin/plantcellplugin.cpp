/* ----------------------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Plugin entry point: "plugin load plantcellplugin.so" registers every PLANTCELL style with a
   LAMMPS built with the PLUGIN package. The same style sources compile into LAMMPS directly.
------------------------------------------------------------------------- */

#include "lammpsplugin.h"
#include "version.h"

#include "angle_plantcell_bend.h"
#include "bond_plantcell_pectin.h"
#include "bond_plantcell_wall.h"
#include "compute_plantcell_cell.h"
#include "compute_plantcell_rho_atom.h"
#include "fix_plantcell_coarse.h"
#include "fix_plantcell_drying.h"
#include "fix_plantcell_fluid.h"
#include "fix_plantcell_osmosis.h"
#include "pair_plantcell_lj.h"
#include "pair_plantcell_segment.h"
#include "pair_plantcell_sph.h"

using namespace LAMMPS_NS;

namespace {
template <class T, class Base> Base *create_style(LAMMPS *lmp)
{
  return new T(lmp);
}

template <class T, class Base> Base *create_fix(LAMMPS *lmp, int narg, char **arg)
{
  return new T(lmp, narg, arg);
}

// pair, bond and angle styles take (lmp): the v1 creator; fixes and computes take
// (lmp, narg, arg): the v2 creator
struct Entry {
  const char *style, *name, *info;
  lammpsplugin_factory1 *v1;
  lammpsplugin_factory2 *v2;
};
}    // namespace

extern "C" __attribute__((visibility("default"))) void lammpsplugin_init(void *lmp, void *handle,
                                                                         void *regfunc)
{
  auto reg = (lammpsplugin_regfunc) regfunc;
  const Entry entries[] = {
      {"bond", "plantcell/pectin", "PLANTCELL pectin-layer spring, eqn (22)",
       (lammpsplugin_factory1 *) &create_style<BondPlantCellPectin, Bond>, nullptr},
      {"bond", "plantcell/wall", "PLANTCELL neo-Hookean cell wall element, eqns (2)-(4), (8)",
       (lammpsplugin_factory1 *) &create_style<BondPlantCellWall, Bond>, nullptr},
      {"angle", "plantcell/bend", "PLANTCELL cell wall bending stiffness, eqn (7)",
       (lammpsplugin_factory1 *) &create_style<AnglePlantCellBend, Angle>, nullptr},
      {"pair", "plantcell/lj", "PLANTCELL LJ-type wall contacts, eqns (5)-(6), (23)",
       (lammpsplugin_factory1 *) &create_style<PairPlantCellLJ, Pair>, nullptr},
      {"pair", "plantcell/segment", "PLANTCELL cell-cell contact against wall segments, eqn (23)",
       (lammpsplugin_factory1 *) &create_style<PairPlantCellSegment, Pair>, nullptr},
      {"pair", "plantcell/sph", "PLANTCELL cell fluid SPH, eqns (10)-(16)",
       (lammpsplugin_factory1 *) &create_style<PairPlantCellSPH, Pair>, nullptr},
      {"fix", "plantcell/fluid",
       "PLANTCELL cell fluid integrator: per-cell registry, density and mass, health checks",
       nullptr, (lammpsplugin_factory2 *) &create_fix<FixPlantCellFluid, Fix>},
      {"fix", "plantcell/osmosis", "PLANTCELL osmotic mass flux through the wall, eqn (19)",
       nullptr, (lammpsplugin_factory2 *) &create_fix<FixPlantCellOsmosis, Fix>},
      {"fix", "plantcell/coarse",
       "PLANTCELL cell fluid without particles: one mass and pressure per cell, eqns (14), (19)",
       nullptr, (lammpsplugin_factory2 *) &create_fix<FixPlantCellCoarse, Fix>},
      {"fix", "plantcell/drying", "PLANTCELL moisture schedule, section 2.5", nullptr,
       (lammpsplugin_factory2 *) &create_fix<FixPlantCellDrying, Fix>},
      {"compute", "plantcell/cell",
       "PLANTCELL per-cell geometry: area, diameter, perimeter, roundness, elongation", nullptr,
       (lammpsplugin_factory2 *) &create_fix<ComputePlantCellCell, Compute>},
      {"compute", "plantcell/rho/atom", "PLANTCELL per-atom fluid density and pressure", nullptr,
       (lammpsplugin_factory2 *) &create_fix<ComputePlantCellRhoAtom, Compute>},
  };
  for (const auto &e : entries) {
    lammpsplugin_t plugin;
    plugin.version = LAMMPS_VERSION;
    plugin.style = e.style;
    plugin.name = e.name;
    plugin.info = e.info;
    plugin.author = "PLANTCELL developers";
    if (e.v1)
      plugin.creator.v1 = e.v1;
    else
      plugin.creator.v2 = e.v2;
    plugin.handle = handle;
    (*reg)(&plugin, lmp);
  }
}
