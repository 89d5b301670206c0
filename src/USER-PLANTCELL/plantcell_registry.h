/* -*- c++ -*- ----------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers

   The per-cell registry: every per-cell value of the model, indexed by cell = molecule ID
   (1..ncell; index 0 unused). A plain class, owned by fix plantcell/fluid. Each block has one
   writer; everyone else reads it through the const accessors:
     geometry  (wall polygon, fluid count and mass, Z, D/D0)   fix plantcell/fluid, every step
     schedule  (P_T, X/X0, wall switches, target mass, fresh)   fix plantcell/drying
     coarse    (fluid mass and pressure of cells without fluid    fix plantcell/coarse
                particles)
   Fix plantcell/osmosis keeps its own values (L_p, Pi, A_c, mass exchanged).
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_REGISTRY_H
#define LMP_PLANTCELL_REGISTRY_H

#include <string>
#include <vector>

namespace LAMMPS_NS {

class PlantCellRegistry {
 public:
  // the per-cell shape quantities of cell_quantities(), in this order
  enum Quantity {
    Q_AREA,
    Q_DIAMETER,
    Q_PERIMETER,
    Q_ROUNDNESS,
    Q_ELONGATION,
    Q_COMPACTNESS,
    Q_FLUID_MASS,
    NQ
  };

  struct Geometry {
    std::vector<double> area, perimeter;          // wall polygon (shoelace, counter-clockwise)
    std::vector<double> cx, cy, major, minor;     // centroid, full axes of the moment ellipse
    std::vector<double> ref_x, ref_y;             // reference point of the sums (last centroid)
    std::vector<double> perimeter0, diameter0;    // fresh geometry (first step with a wall)
    std::vector<double> z;                        // cell height Z, eqn (18)
    std::vector<double> d_ratio;                  // D / D0, eqn (13): h = D/D0 h0
    std::vector<int> nfluid;                      // fluid particles
    std::vector<double> mfluid;                   // fluid mass
  };

  struct Schedule {
    std::vector<double> turgor;         // P_T, eqn (14)
    std::vector<double> moisture;       // nominal X/X0 of eqn (8)
    std::vector<double> target_mass;    // 'water mass': fluid mass to drain to, 0 = none
    std::vector<int> internal;          // 1: the cell counts in the internal means
    std::vector<double> fresh;          // NQ per cell at the end of the fresh state, or empty
    int bending_on = 1, contraction_on = 1;    // off in a state's settling phase
    double contraction_scale = 1.0;            // 0 -> 1: contraction ramped in after settling
    // 1: states after the first settle (contraction off at their start): a drying cell may
    // grow back towards its fresh size within such a state
    int later_states_settle = 1;
  };

  // cells whose fluid is one mass per cell (fix plantcell/coarse); mass 0: not coarse
  struct Coarse {
    std::vector<double> mass;        // m_c
    std::vector<double> pressure;    // P of eqn (14) at rho = m_c / (A_c Z_c)
    // 'inertia fluid': the share of m_c each of the cell's wall particles carries in its
    // per-atom mass (0: none); fix plantcell/drying adds it back when it sets the wall masses
    std::vector<double> inertia;
  };

  PlantCellRegistry(double z0, double turgor0) : z0_(z0), turgor0_(turgor0) {}

  int ncell() const { return n_; }
  void resize(int n);    // grow to n cells; new cells get the defaults (Z0, P_T0, X/X0 = 1)
  double z0() const { return z0_; }
  double turgor0() const { return turgor0_; }

  const Geometry &geometry() const { return geom_; }
  const Schedule &schedule() const { return sched_; }
  Geometry &geometry_rw() { return geom_; }     // fix plantcell/fluid only
  Schedule &schedule_rw() { return sched_; }    // fix plantcell/drying only
  const Coarse &coarse() const { return coarse_; }
  Coarse &coarse_rw() { return coarse_; }       // fix plantcell/coarse only
  bool is_coarse(int c) const { return coarse_.mass[c] > 0.0; }

  // A, D, P, R, EL, C and fluid mass of cell c (see plantcell_polygon.h)
  void cell_quantities(int c, double *q) const;
  // mean and standard deviation over the internal cells of each quantity divided by its
  // reference value (ref: NQ per cell, or empty for the absolute values)
  void internal_means(const std::vector<double> &ref, double *mean, double *sd) const;
  // per cell (index 0 unused) its distance from the centre of the tissue (the mean of the
  // centroids of the cells with a wall) over the largest such distance: 0 centre .. 1 edge
  std::vector<double> radial_positions() const;
  double fresh_fluid_mass(int c) const
  {
    return sched_.fresh.empty() ? 0.0 : sched_.fresh[NQ * c + Q_FLUID_MASS];
  }

  // A failure a style found on this rank inside its compute (a folded wall, coinciding
  // particles, ...): reported here instead of error->one, so that fix plantcell/fluid raises
  // it on all ranks at its next check, with the message in the log; the first one is kept.
  // 'blowup': the failure is a symptom (a wall element stretched far beyond any physical
  // state), and fix plantcell/fluid adds what most likely caused it.
  // the largest D/D0 a cell with fluid can reach in the coming run, into dmax (0: no geometry
  // yet); returns whether every such cell is in a drying state (X/X0 < 1). A drying cell only
  // shrinks (contraction, lower turgor; no rewetting) unless the states after the first settle
  // (contraction off at their start): then it may grow back to its fresh state's final D/D0
  bool largest_reach(double &dmax) const;
  void report_failure(const std::string &message, bool blowup = false) const
  {
    if (failure_.empty()) {
      failure_ = message;
      blowup_ = blowup;
    }
  }
  const std::string &failure() const { return failure_; }
  bool failure_is_blowup() const { return blowup_; }
  void clear_failure() const
  {
    failure_.clear();
    blowup_ = false;
  }

 private:
  int n_ = 0;
  double z0_, turgor0_;
  Geometry geom_;
  Schedule sched_;
  Coarse coarse_;
  mutable std::string failure_;
  mutable bool blowup_ = false;
};

}    // namespace LAMMPS_NS

#endif
