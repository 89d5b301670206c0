/* -*- c++ -*- ----------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers

   What a style looks up for an entry of a topology list (bond or angle list) once per
   neighbor build instead of at every step: a bond's slot in the per-bond store, an angle's
   captured reference, a wall edge's cell and direction. An entry is reused only while
   (1) no neighbor build happened since it was stored (Neighbor::ncalls unchanged: atoms keep
       their local indices and the lists their order between builds),
   (2) the list row still holds the same local atoms (a list rebuilt without a neighbor build,
       e.g. by a fix that creates bonds, is caught here), and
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

  // the value stored for entry n if it holds the same atoms (row: the list's row), else null
  const Value *find(int n, const int *row) const
  {
    const Entry &e = entries[n];
    for (int k = 0; k < NATOM; k++)
      if (e.atoms[k] != row[k]) return nullptr;
    return &e.value;
  }

  void store(int n, const int *row, const Value &value)
  {
    Entry &e = entries[n];
    for (int k = 0; k < NATOM; k++) e.atoms[k] = row[k];
    e.value = value;
  }

 private:
  struct Entry {
    int atoms[NATOM];
    Value value;
    Entry() : value()
    {
      for (int k = 0; k < NATOM; k++) atoms[k] = -1;
    }
  };
  std::vector<Entry> entries;
  bigint stamp = -1;
};

}    // namespace LAMMPS_NS

#endif
