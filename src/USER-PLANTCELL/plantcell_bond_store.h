/* -*- c++ -*- ----------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Per-bond (or per-angle) state kept on the atoms that own the bond: up to NSLOT entries per
   atom, each keyed by the tag of a partner atom (a wall bond: the other atom; a bending angle:
   the centre atom) and holding NVALUE doubles. The storage is columns i2_<prefix>_key NSLOT and
   d2_<prefix>_<value> NSLOT ... of the package's fix property/atom (plantcell_atom_store.h), so
   it migrates with atoms, is kept in restart files and goes to and from data files.
   A value of 0 means "not captured yet".
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_BOND_STORE_H
#define LMP_PLANTCELL_BOND_STORE_H

#include "lmptype.h"
#include "pointers.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

class PlantCellBondStore : protected Pointers {
 public:
  // fix_id: ID of the property/atom fix; prefix: name stem of its columns;
  // values: one name per stored double; nslot: entries per atom
  PlantCellBondStore(class LAMMPS *, const std::string &style, const std::string &fix_id,
                     const std::string &prefix, const std::vector<std::string> &values, int nslot);

  // create the fix property/atom if it does not exist yet (allowed before the box exists)
  void ensure_fix();
  // refresh the array pointers (atom arrays move when they grow); errors if the fix is gone
  void fetch();

  // slot of partner `key` on local atom i, or -1
  int find(int i, tagint key) const
  {
    for (int s = 0; s < nslot; s++)
      if (keys[i][s] == key) return s;
    return -1;
  }
  // the entry of the pair (i, j) on whichever of the two atoms is local and holds it (with
  // newton_bond off the bond list takes the pair in local-index order, which atom sorting
  // changes; a newton-on run keeps one copy only): its slot, and the atom in `owner`; -1 if
  // neither holds one
  int locate(int i, int j, int nlocal, const tagint *tag, int &owner) const
  {
    owner = i;
    int slot = (i < nlocal) ? find(i, tag[j]) : -1;
    if (slot < 0 && j < nlocal) {
      const int s = find(j, tag[i]);
      if (s >= 0) {
        owner = j;
        slot = s;
      }
    }
    return slot;
  }
  // find the slot of `key` on atom i, or claim a free one; -1 if all are taken (the caller
  // reports full_message(i), see PlantCellUtils::DeferredFailure)
  int claim(int i, tagint key);
  // claim a free slot for `key` even if another slot has the same key (several entries per
  // partner, told apart by their values); -1 if all are taken
  int claim_new(int i, tagint key);
  // why claim() returned -1 for atom i
  std::string full_message(int i) const;
  tagint key(int i, int slot) const { return keys[i][slot]; }

  double &value(int i, int slot, int k) { return vals[k][i][slot]; }
  const std::string &fix_id() const { return id; }
  int slots() const { return nslot; }

 private:
  std::string style, id, prefix;
  std::vector<std::string> names;
  int nslot;
  int ikey;                  // index of the key array in atom->iarray
  std::vector<int> ivals;    // indices of the value arrays in atom->darray
  int **keys;
  std::vector<double **> vals;
};

}    // namespace LAMMPS_NS

#endif
