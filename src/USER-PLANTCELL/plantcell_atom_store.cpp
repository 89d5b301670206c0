/* ----------------------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers
------------------------------------------------------------------------- */

#include "plantcell_atom_store.h"

#include "atom.h"
#include "modify.h"
#include "plantcell_utils.h"

#include "fmt/format.h"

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

/* ----------------------------------------------------------------------
   done when fix plantcell/fluid is defined (so that e.g. 'velocity create' after it sees real
   masses) and again at setup, where a missing mass is an error
------------------------------------------------------------------------- */

void PlantCellAtomStore::fill_masses(LAMMPS *lmp, const char *style, bool required)
{
  Atom *atom = lmp->atom;
  if (!atom->rmass_flag) return;
  double *rmass = atom->rmass;
  int *type = atom->type;
  std::string missing;
  for (int i = 0; i < atom->nlocal; i++) {
    if (rmass[i] > 0.0) continue;
    if (atom->mass && atom->mass_setflag[type[i]] && atom->mass[type[i]] > 0.0)
      rmass[i] = atom->mass[type[i]];
    else if (required && missing.empty())
      missing = fmt::format("{}: atom {} (type {}) has no mass: set it per type ('mass') or per "
                            "atom",
                            style, atom->tag[i], type[i]);
  }
  if (required) PlantCellUtils::error_if_any(FLERR, lmp, missing);
}
