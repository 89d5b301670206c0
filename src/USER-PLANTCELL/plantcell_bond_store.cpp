/* ----------------------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.
------------------------------------------------------------------------- */

#include "plantcell_bond_store.h"

#include "plantcell_atom_store.h"

#include "atom.h"
#include "error.h"
#include "modify.h"

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

PlantCellBondStore::PlantCellBondStore(LAMMPS *_lmp, const std::string &_style,
                                       const std::string &_id, const std::string &_prefix,
                                       const std::vector<std::string> &_values, int _nslot) :
    Pointers(_lmp),
    style(_style), id(_id), prefix(_prefix), names(_values), nslot(_nslot), ikey(-1), keys(nullptr)
{
}

/* ---------------------------------------------------------------------- */

void PlantCellBondStore::ensure_fix()
{
  PlantCellAtomStore::ensure(lmp, false);
}

/* ---------------------------------------------------------------------- */

void PlantCellBondStore::fetch()
{
  int flag, cols;
  ikey = atom->find_custom((prefix + "_key").c_str(), flag, cols);
  if (ikey < 0 || flag != 0 || cols != nslot)
    error->all(FLERR, "{}: per-bond state i2_{}_key missing (fix {}: do not unfix it)", style,
               prefix, id);
  keys = atom->iarray[ikey];
  ivals.resize(names.size());
  vals.resize(names.size());
  for (size_t k = 0; k < names.size(); k++) {
    ivals[k] = atom->find_custom((prefix + "_" + names[k]).c_str(), flag, cols);
    if (ivals[k] < 0 || flag != 1 || cols != nslot)
      error->all(FLERR, "{}: per-bond state array d2_{}_{} is missing (fix ID {})", style, prefix,
                 names[k], id);
    vals[k] = atom->darray[ivals[k]];
  }
}

/* ---------------------------------------------------------------------- */

int PlantCellBondStore::claim(int i, tagint key)
{
  const int s = find(i, key);
  if (s >= 0) return s;
  return claim_new(i, key);
}

/* ---------------------------------------------------------------------- */

int PlantCellBondStore::claim_new(int i, tagint key)
{
  for (int s = 0; s < nslot; s++)
    if (keys[i][s] == 0) {
      keys[i][s] = key;
      for (auto &v : vals) v[i][s] = 0.0;
      return s;
    }
  return -1;
}

/* ---------------------------------------------------------------------- */

std::string PlantCellBondStore::full_message(int i) const
{
  return fmt::format("{}: atom {} (cell {}) takes part in more than {} such bonds/angles: the "
                     "ring topology of its cell is not a closed chain",
                     style, atom->tag[i], atom->molecule ? atom->molecule[i] : 0, nslot);
}
