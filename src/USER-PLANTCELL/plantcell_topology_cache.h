/* -*- c++ -*- ----------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers

   What a style looks up for an entry of a topology list once per neighbor build instead of
   at every step (angle plantcell/bend: an angle's captured reference). An entry is reused
   only while
   (1) no neighbor build happened since it was stored (Neighbor::ncalls unchanged), and
   (2) the list row still holds the same atoms, by atom ID (so that a list rebuilt or atoms
       renumbered without a build, e.g. by rerun's per-snapshot setup, is caught), and
   (3) the run is the same (clear() from the style's init: Verlet's setup resets ncalls).
   Anything else takes the style's full look-up again, which stores the entry anew.
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_TOPOLOGY_CACHE_H
#define LMP_PLANTCELL_TOPOLOGY_CACHE_H

#include "lmptype.h"
#include "neighbor.h"

#include <vector>

namespace LAMMPS_NS {

template <int NATOM, class Value> class PlantCellTopologyCache {
 public:
  // forget everything (the style's init: a new run, new coefficients)
  void clear()
  {
    entries.clear();
    stamp = -1;
  }

  // once per compute, for a list of n entries
  void start(const Neighbor *neighbor, int n)
  {
    if (neighbor->ncalls != stamp || (int) entries.size() != n) {
      entries.assign(n, Entry());
      stamp = neighbor->ncalls;
    }
  }

  // the value stored for entry n if it holds the same atoms (ids: their atom IDs), else null
  const Value *find(int n, const tagint *ids) const
  {
    const Entry &e = entries[n];
    for (int k = 0; k < NATOM; k++)
      if (e.ids[k] != ids[k]) return nullptr;
    return &e.value;
  }

  // store the value of entry n; returns the stored copy
  const Value *store(int n, const tagint *ids, const Value &value)
  {
    Entry &e = entries[n];
    for (int k = 0; k < NATOM; k++) e.ids[k] = ids[k];
    e.value = value;
    return &e.value;
  }

 private:
  struct Entry {
    tagint ids[NATOM];
    Value value;
    Entry() : value()
    {
      for (int k = 0; k < NATOM; k++) ids[k] = -1;    // no atom has ID -1
    }
  };
  std::vector<Entry> entries;
  bigint stamp = -1;
};

}    // namespace LAMMPS_NS

#endif
