/* -*- c++ -*- ----------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers

   One force evaluation of pair plantcell/sph. First, per atom (local and ghost) once, what the
   pair loop reads of a neighbour, next to each other: P/rho^2 with P from eqn (14) at
   rho = rho* / Z (eqn 15), the 2-d volume m / rho*, the viscosity correction, the mass, and
   the cell of a fluid atom. Then one pass over the half list (LAMMPS' or its trimmed copy,
   plantcell_trimmed_list.h) that sums the forces of eqns (10) and (11), the density rate of
   eqn (16) and tr(M) of the viscous Laplacian correction, one loop per combination of newton,
   energy/virial, correction and planar fluid, so that no switch is tested per pair. Last, the
   rates and the next step's correction c = -2 / tr(M) to fix plantcell/fluid. Karunasena et
   al., Soft Matter 2014; the kernel (12) and eqn (14) are in plantcell_sph_kernel.h.
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_SPH_LOOP_H
#define LMP_PLANTCELL_SPH_LOOP_H

#include "plantcell_trimmed_list.h"
#include "pointers.h"

namespace LAMMPS_NS {

class FixPlantCellFluid;
class PairPlantCellSPH;

class PlantCellSPHLoop : protected Pointers {
 public:
  // the pair's coefficients of the fluid type
  struct Coeffs {
    double rho0, k, mu, h0;
    int corrected;    // the viscous Laplacian renormalization on/off
    double cut;       // the neighbour cutoff without the skin
  };

  explicit PlantCellSPHLoop(class LAMMPS *lmp) : Pointers(lmp) {}
  ~PlantCellSPHLoop() override;

  // a new run: the next evaluation decides again whether to trim the neighbour list
  void reset() { trim.reset(); }
  // the forces, rates and corrections of one evaluation; with newton_pair on, the ghosts'
  // rates are reverse-communicated through the pair's hooks (pack_reverse/unpack_reverse)
  void compute(PairPlantCellSPH *pair, FixPlantCellFluid *fluid, const Coeffs &coeffs);
  int pack_reverse(int n, int first, double *buf) const;
  void unpack_reverse(int n, const int *list, const double *buf);
  double memory_usage() const;

 private:
  // per atom (local and ghost), what the pair loop reads of a neighbour, in one place
  struct FluidAtom {
    double pfac;    // P / rho^2
    double vol;     // 2-d volume m / rho*
    double corr;    // the viscosity correction of the previous step
    double mass;
  };
  // per atom, what it sums: the density rate (to the fix's d_pc_drhostar) and tr(M) of the
  // viscous Laplacian correction
  struct Rate {
    double drho, trace_m;
  };
  FluidAtom *fatom = nullptr;
  Rate *rate = nullptr;
  tagint *cell_of = nullptr;    // per atom: the cell of a fluid atom, -1 for the others
  int nmax = 0;

  PlantCellTrimmedList trim;    // the neighbours the loop visits, when trimmed
  bool trimmed = false;         // this evaluation reads the trimmed copy

  bool precompute(const FixPlantCellFluid *fluid, const Coeffs &coeffs);    // true: planar
  template <int NEWTON_PAIR, int EVFLAG, int CORRECTED, int PLANAR>
  void eval(PairPlantCellSPH *pair, const FixPlantCellFluid *fluid, const Coeffs &coeffs);
};

}    // namespace LAMMPS_NS

#endif
