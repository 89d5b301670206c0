/* -*- c++ -*- ----------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers

   Polygon formulas of a cell's wall, as sums over its directed edges p -> q (counter-clockwise,
   coordinates relative to a reference point), so that each rank sums the edges it owns and one
   reduction gives every cell (no ordering, no gather):
     A = 1/2 sum cr,  A x_c = sum (px + qx) cr / 6,  A y_c = sum (py + qy) cr / 6,
     int y^2 = sum (py^2 + py qy + qy^2) cr / 12, int x^2 likewise,
     int x y = sum (px qy + 2 px py + 2 qx qy + qx py) cr / 24,   cr = px qy - qx py;
   the ellipse of equal second moments (full axes 4 sqrt(eigenvalue)); and the shape
   descriptors of the paper's section 3 (doc/errata.rst, E12 for their names):
     D = sqrt(4 A / pi), R = 4 pi A / P^2, EL = major / minor axis, C = D / major axis.
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_POLYGON_H
#define LMP_PLANTCELL_POLYGON_H

#include <cmath>

namespace LAMMPS_NS {
namespace PlantCellPolygon {

  constexpr double PI = 3.14159265358979323846;

  // the sums one edge contributes to, in this order
  enum Sum { AREA, PERIMETER, CX, CY, IXX, IYY, IXY, NSUM };

  // add edge p -> q to s[k * stride] for each Sum k (coordinates relative to the reference)
  inline void add_edge(double px, double py, double qx, double qy, double length, double *s,
                       int stride)
  {
    // the sums' constant factors (as products: no division per edge)
    constexpr double SIXTH = 1.0 / 6.0, TWELFTH = 1.0 / 12.0, TWENTYFOURTH = 1.0 / 24.0;
    const double cr = px * qy - qx * py;
    s[AREA * stride] += 0.5 * cr;
    s[PERIMETER * stride] += length;
    s[CX * stride] += (px + qx) * cr * SIXTH;
    s[CY * stride] += (py + qy) * cr * SIXTH;
    s[IXX * stride] += (py * py + py * qy + qy * qy) * cr * TWELFTH;
    s[IYY * stride] += (px * px + px * qx + qx * qx) * cr * TWELFTH;
    s[IXY * stride] += (px * qy + 2.0 * px * py + 2.0 * qx * qy + qx * py) * cr * TWENTYFOURTH;
  }

  // centroid (relative to the reference) and full axis lengths of the ellipse of equal second
  // moments, from the summed values s[k * stride]; needs area = s[AREA * stride] > 0
  inline void ellipse(const double *s, int stride, double &mx, double &my, double &major,
                      double &minor)
  {
    const double a = s[AREA * stride];
    mx = s[CX * stride] / a;
    my = s[CY * stride] / a;
    const double yy = s[IXX * stride] / a - my * my;    // <y^2> about the centroid
    const double xx = s[IYY * stride] / a - mx * mx;    // <x^2>
    const double xy = s[IXY * stride] / a - mx * my;
    const double tr = 0.5 * (yy + xx);
    const double disc = std::sqrt(std::fmax(0.0, 0.25 * (xx - yy) * (xx - yy) + xy * xy));
    major = 4.0 * std::sqrt(std::fmax(0.0, tr + disc));
    minor = 4.0 * std::sqrt(std::fmax(0.0, tr - disc));
  }

  // the point of segment a -> a + ab nearest p (ap = p - a): its parameter t in [0, 1], l2 =
  // |ab|^2 (pair plantcell/segment's contact, the leak check's inner disc)
  inline double nearest_on_segment(double apx, double apy, double apz, double abx, double aby,
                                   double abz, double l2)
  {
    const double t = (l2 > 0.0) ? (apx * abx + apy * aby + apz * abz) / l2 : 0.0;
    const double upper = (1.0 < t) ? 1.0 : t;
    return (0.0 > upper) ? 0.0 : upper;
  }

  // shape descriptors; each 0 where undefined (no area, no perimeter, degenerate ellipse)
  inline double diameter(double area)
  {
    return std::sqrt(4.0 * std::fmax(area, 0.0) / PI);
  }
  inline double roundness(double area, double perimeter)
  {
    return perimeter > 0.0 ? 4.0 * PI * std::fmax(area, 0.0) / (perimeter * perimeter) : 0.0;
  }
  inline double elongation(double major, double minor)
  {
    return minor > 0.0 ? major / minor : 0.0;
  }
  inline double compactness(double area, double major)
  {
    return major > 0.0 ? diameter(area) / major : 0.0;
  }

}    // namespace PlantCellPolygon
}    // namespace LAMMPS_NS

#endif
