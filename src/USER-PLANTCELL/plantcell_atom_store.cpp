/* ----------------------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers
------------------------------------------------------------------------- */

#include "plantcell_atom_store.h"

#include "atom.h"
#include "modify.h"

#include <string>

using namespace LAMMPS_NS;

static const char MASS_FIX_ID[] = "PLANTCELL_MASS";

void PlantCellAtomStore::ensure(LAMMPS *lmp, bool with_mass)
{
  const bool need_mass = with_mass && !lmp->atom->rmass_flag;
  if (lmp->modify->find_fix(FIX_ID) >= 0) {
    // created without masses (a wall style came first): masses in a fix of their own
    if (need_mass && lmp->modify->find_fix(MASS_FIX_ID) < 0)
      lmp->modify->add_fix(std::string(MASS_FIX_ID) + " all property/atom rmass ghost yes");
    return;
  }
  std::string cmd = std::string(FIX_ID) + " all property/atom";
  if (need_mass) cmd += " rmass";
  cmd += " d_pc_rhostar d_pc_drhostar d_pc_visc d2_pc_forcestate 6";
  cmd += " i2_pcwall_key 2 d2_pcwall_L0 2 d2_pcwall_Lt0 2";
  cmd += " i2_pcbend_key 3 d2_pcbend_phi0 3 d2_pcbend_tag1 3 d2_pcbend_tag3 3";
  lmp->modify->add_fix(cmd + " ghost yes");
}
