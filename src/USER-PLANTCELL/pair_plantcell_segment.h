/* -*- c++ -*- ----------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(plantcell/segment,PairPlantCellSegment);
// clang-format on
#else

#ifndef LMP_PAIR_PLANTCELL_SEGMENT_H
#define LMP_PAIR_PLANTCELL_SEGMENT_H

#include "pair.h"
#include "plantcell_utils.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

// Cell-cell contact between a wall particle and the wall segments of other cells: the
// repulsion of eqn (23) on the distance from the particle to the nearest point of each segment
// (k, k+1) of another cell's wall, so that no wall particle passes between two particles of
// the other wall at any wall resolution.
class PairPlantCellSegment : public Pair {
 public:
  PairPlantCellSegment(class LAMMPS *);
  ~PairPlantCellSegment() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_data(FILE *) override;
  void write_data_all(FILE *) override;
  // the design slope of the contact between types i and j (plantcell_stability.h), N/m
  double contact_stiffness(int i, int j) const;

 protected:
  double **f0, **r0, **lseg, **cut;           // per type pair: strength, range, longest segment
  class FixPlantCellFluid *fluid;             // the tissue's registry owner, or null (walls alone)
  PlantCellUtils::DeferredFailure failure;    // found in compute(): raised on all ranks
  std::vector<tagint> first_tag, last_tag;    // per cell: its wall ring's first and last IDs
  bigint start_checked;

  void allocate();
  int next_on_ring(int a);    // local index of the particle after a on its ring, -1 if none
  void fail(const std::string &why);
  void contact(int p, int a, int type_pair_i, int type_pair_j, bool first, double &closest,
               int eflag);
};

}    // namespace LAMMPS_NS

#endif
#endif
