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

#include <cstring>
#include <mpi.h>
#include <string>

using namespace LAMMPS_NS;

static const char MASS_FIX_ID[] = "PLANTCELL_MASS";

// the columns of FIX_ID after the optional rmass, and their values per atom
static const struct {
  const char *name;
  int values;
} COLUMNS[] = {{"d_pc_rhostar", 1},      {"d_pc_drhostar", 1},   {"d_pc_visc", 1},
               {"d2_pc_forcestate", 6},  {"i2_pcwall_key", 2},   {"d2_pcwall_L0", 2},
               {"d2_pcwall_Lt0", 2},     {"i2_pcbend_key", 3},   {"d2_pcbend_phi0", 3},
               {"d2_pcbend_tag1", 3},    {"d2_pcbend_tag3", 3}};

namespace {
/* ----------------------------------------------------------------------
   After read_restart, Modify holds the file's per-atom fix list until the fixes are defined
   again; the list is protected, and a pointer to the member, named in a class derived from
   Modify (never instantiated), reads it (the same members in 29Sep2021 and 4Feb2025).
------------------------------------------------------------------------- */

struct RestartPerAtom : Modify {
  // the values per atom the restart file holds for fix property/atom 'id' on any rank's first
  // atom; 0 if the file holds no such fix or no restart file is pending (collective)
  static int values(LAMMPS *lmp, const char *id)
  {
    Modify *modify = lmp->modify;
    char **Modify::*ids = &RestartPerAtom::id_restart_peratom;
    char **Modify::*styles = &RestartPerAtom::style_restart_peratom;
    int *Modify::*index = &RestartPerAtom::index_restart_peratom;
    int found = 0;
    for (int i = 0; i < modify->nfix_restart_peratom; i++) {
      if (strcmp((modify->*ids)[i], id) != 0 || strcmp((modify->*styles)[i], "property/atom") != 0)
        continue;
      if (lmp->atom->nlocal > 0 && lmp->atom->extra) {
        // the blocks of the first atom's values, each led by its length (as fixes pack them)
        const double *extra = lmp->atom->extra[0];
        int m = 0;
        for (int k = 0; k < (modify->*index)[i]; k++) m += static_cast<int>(extra[m]);
        found = static_cast<int>(extra[m]) - 1;
      }
    }
    int all = 0;
    MPI_Allreduce(&found, &all, 1, MPI_INT, MPI_MAX, lmp->world);
    return all;
  }
};
}    // namespace

/* ----------------------------------------------------------------------
   FIX_ID holds the masses too if the atom style has none and the first style to create it
   needs them; after read_restart the restart file's layout decides (the styles come back in
   another order: the wall's bond style is restored without creating its fix, and fix
   plantcell/fluid is then first to need one)
------------------------------------------------------------------------- */

void PlantCellAtomStore::ensure(LAMMPS *lmp, bool with_mass)
{
  const bool need_mass = with_mass && !lmp->atom->rmass_flag;
  if (lmp->modify->find_fix(FIX_ID) < 0) {
    int values = 0;
    std::string columns;
    for (const auto &c : COLUMNS) {
      columns += fmt::format(" {}{}", c.name, c.values > 1 ? fmt::format(" {}", c.values) : "");
      values += c.values;
    }
    const int stored = RestartPerAtom::values(lmp, FIX_ID);
    const bool mass_column = lmp->atom->rmass_flag ? false
        : stored > 0                               ? stored == values + 1
                                                   : need_mass;
    lmp->modify->add_fix(fmt::format("{} all property/atom{}{} ghost yes", FIX_ID,
                                     mass_column ? " rmass" : "", columns));
  }
  // FIX_ID without masses (a wall style came first): masses in a fix of their own
  if (need_mass && !lmp->atom->rmass_flag && lmp->modify->find_fix(MASS_FIX_ID) < 0)
    lmp->modify->add_fix(std::string(MASS_FIX_ID) + " all property/atom rmass ghost yes");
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
