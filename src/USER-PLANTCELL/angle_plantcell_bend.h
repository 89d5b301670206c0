/* -*- c++ -*- ----------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers
------------------------------------------------------------------------- */

#ifdef ANGLE_CLASS
// clang-format off
AngleStyle(plantcell/bend,AnglePlantCellBend);
// clang-format on
#else

#ifndef LMP_ANGLE_PLANTCELL_BEND_H
#define LMP_ANGLE_PLANTCELL_BEND_H

#include "angle.h"
#include "plantcell_topology_cache.h"
#include "plantcell_utils.h"

#include <cmath>

namespace LAMMPS_NS {

class AnglePlantCellBend : public Angle {
 public:
  AnglePlantCellBend(class LAMMPS *);
  ~AnglePlantCellBend() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double equilibrium_angle(int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_data(FILE *) override;
  double single(int, int, int, int) override;
  // the bending's time-step bound sqrt(m/k), k = 2 k_b / L^2 (plantcell_stability.h) over
  // all angles with k_b > 0, at their shorter element and lightest atom, k_contact (N/m) added
  // to k (the cell-cell contacts' share, plantcell_stability.h; collective)
  double stable_dt(double k_contact = 0.0);
  // virtual in Angle only from 2022 on (fix adapt angle): no 'override', so both versions build
  void *extract(const char *, int &);

  // signed turning (external) angle of the wall at atom 2, in the x-y plane
  static double turning_angle(const double *x1, const double *x2, const double *x3);
  // the same from the elements a = x2 - x1 and b = x3 - x2
  static double turning_angle(double ax, double ay, double bx, double by)
  {
    return atan2(ax * by - ay * bx, ax * bx + ay * by);
  }
  // an angle's reference as the direction of its half angle: (sin(phi0/2), cos(phi0/2))
  struct HalfAngle {
    double s0 = 0.0, c0 = 1.0;
    HalfAngle() = default;
    explicit HalfAngle(double phi0) : s0(sin(0.5 * phi0)), c0(cos(0.5 * phi0)) {}
  };
  // tan(dphi/2) = num / den, dphi = phi - phi0 wrapped to (-pi, pi], without an angle: the
  // elements a, b give (s, c) = (a x b, |a||b| + a.b) = 2|a||b| cos(phi/2) (sin(phi/2),
  // cos(phi/2)), and sin(dphi/2) ~ s c0 - c s0, cos(dphi/2) ~ c c0 + s s0 share that factor,
  // positive for |phi| < pi (at phi = pi: 0 / 0)
  static void half_angle_change(double ax, double ay, double bx, double by, const HalfAngle &ref,
                                double &num, double &den)
  {
    const double s = ax * by - ay * bx;
    const double c = sqrt((ax * ax + ay * ay) * (bx * bx + by * by)) + ax * bx + ay * by;
    num = s * ref.c0 - c * ref.s0;
    den = c * ref.c0 + s * ref.s0;
  }
  // eqn (7)'s energy U = -2 k_b ln cos(dphi/2) = k_b ln(1 + tan^2(dphi/2))
  static double energy(double k_b, double tan_half) { return k_b * log1p(tan_half * tan_half); }

 protected:
  enum { REF_CAPTURE, REF_FIXED };
  double *k_b;        // bending stiffness k_b (energy), eqn (7)
  int *ref_mode;      // reference external angle: captured per angle, or fixed per type
  double *phi_ref;    // the fixed reference external angle (radians), REF_FIXED only

  const class PlantCellRegistry *cells;    // bending off while settling (optional)
  PlantCellUtils::DeferredFailure failure;    // found in compute(): raised on all ranks
  class PlantCellBondStore *store;         // per angle, on the owning atom(s): captured reference
  PlantCellTopologyCache<3, HalfAngle> references;    // per angle list entry (reference())

  void allocate();
  static bool folded(double num, double den);
  static double wrapped_change(double num, double den);
  bool reference(int i1, int i2, int i3, int type, double phi, double &phi0);
  int find_angle(int i, tagint t1, tagint t2, tagint t3);
};

}    // namespace LAMMPS_NS

#endif
#endif
