/* ----------------------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers
------------------------------------------------------------------------- */

#include "plantcell_wall_geometry.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "neighbor.h"
#include "plantcell_polygon.h"
#include "plantcell_registry.h"
#include "plantcell_utils.h"
#include "plantcell_wall_law.h"

#include <cmath>

using namespace LAMMPS_NS;
namespace Poly = PlantCellPolygon;

enum { SUM_NFLUID = Poly::NSUM, SUM_MFLUID, NSUM };

/* ---------------------------------------------------------------------- */

PlantCellWallGeometry::PlantCellWallGeometry(LAMMPS *_lmp, const char *_style, int _wall,
                                             int _fluid) :
    Pointers(_lmp),
    style(_style), wtype(_wall), ftype(_fluid)
{
}

/* ----------------------------------------------------------------------
   wall particles of a cell must be numbered consecutively: tag range per cell
------------------------------------------------------------------------- */

void PlantCellWallGeometry::init(int ncell, double _beta)
{
  beta = _beta;
  const int n1 = ncell + 1;
  edges_stamp = -1;    // a new run (Verlet's setup restarts Neighbor::ncalls): edges found again
  tag_min.assign(n1, MAXTAGINT);
  tag_max.assign(n1, 0);
  std::vector<bigint> nwall(n1, 0), nwall_all(n1, 0);
  int bad = 0;
  tagint bad_tag = 0, bad_mol = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (atom->type[i] != wtype) continue;
    const tagint c = atom->molecule[i];
    if (c < 1 || c > ncell) {
      bad = 1;
      bad_tag = atom->tag[i];
      bad_mol = c;
      continue;
    }
    tag_min[c] = MIN(tag_min[c], atom->tag[i]);
    tag_max[c] = MAX(tag_max[c], atom->tag[i]);
    nwall[c]++;
  }
  PlantCellUtils::error_if_any(FLERR, lmp,
                               bad ? fmt::format("{}: wall atom {} has molecule ID {} outside 1-{}",
                                                 style, bad_tag, bad_mol, ncell)
                                   : std::string());
  MPI_Allreduce(MPI_IN_PLACE, tag_min.data(), n1, MPI_LMP_TAGINT, MPI_MIN, world);
  MPI_Allreduce(MPI_IN_PLACE, tag_max.data(), n1, MPI_LMP_TAGINT, MPI_MAX, world);
  MPI_Allreduce(nwall.data(), nwall_all.data(), n1, MPI_LMP_BIGINT, MPI_SUM, world);
  for (int c = 1; c <= ncell; c++)
    if (nwall_all[c] > 0 && (bigint) (tag_max[c] - tag_min[c] + 1) != nwall_all[c])
      error->all(FLERR, "{}: cell {}: its {} wall particles need consecutive atom IDs, found {}-{}",
                 style, c, nwall_all[c], tag_min[c], tag_max[c]);
}

/* ----------------------------------------------------------------------
   entry n of the bond list as a directed wall edge p -> q of the counter-clockwise polygon
   of cell c, p its first (local) atom or its second (i0_is_p); false if it is no wall bond,
   (newton_bond off) the other rank counts it, or it joins no consecutive wall particles
   (bad_edge says which). Counter-clockwise is increasing atom ID, closing from the last to
   the first.
------------------------------------------------------------------------- */

bool PlantCellWallGeometry::wall_edge(int n, tagint &c, bool &i0_is_p)
{
  int **bondlist = neighbor->bondlist;
  const int i0 = bondlist[n][0], i1 = bondlist[n][1];    // i0 is local
  int *type = atom->type;
  tagint *tag = atom->tag;
  tagint *molecule = atom->molecule;
  if (type[i0] != wtype || type[i1] != wtype) return false;
  c = molecule[i0];
  if (molecule[i1] != c) return false;    // a pectin bond between cells
  const int lo = (tag[i0] < tag[i1]) ? i0 : i1, hi = (lo == i0) ? i1 : i0;
  // newton_bond on: each bond is listed once; off: on both ranks, count it where lo is local
  if (!force->newton_bond && lo >= atom->nlocal) return false;
  const tagint ta = tag[lo], tb = tag[hi];
  bool forward = true;
  if (tb == ta + 1)
    forward = true;
  else if (ta == tag_min[c] && tb == tag_max[c])
    forward = false;
  else {
    if (bad_edge.empty())
      bad_edge = fmt::format("{}: wall bond {}-{} of cell {} does not join consecutive wall "
                             "particles (a cell's wall particles have consecutive IDs, "
                             "counter-clockwise)",
                             style, ta, tb, c);
    return false;
  }
  i0_is_p = (forward == (i0 == lo));
  return true;
}

/* ----------------------------------------------------------------------
   the wall edges of the bond list, in its order: found again after every neighbor build
   (atoms keep their local indices and the list its order in between), or when the list is
   not the one they were found in (a list rebuilt without a neighbor build)
------------------------------------------------------------------------- */

const std::vector<PlantCellWallGeometry::Edge> &PlantCellWallGeometry::wall_edges()
{
  // Neighbor keeps no bond list (and an undefined count) without a bond style
  const int nbondlist = force->bond ? neighbor->nbondlist : 0;
  int **bondlist = neighbor->bondlist;
  bool same = (edges_stamp == neighbor->ncalls && edges_nbond == nbondlist);
  for (std::size_t k = 0; same && k < edges.size(); k++) {
    const Edge &e = edges[k];
    same = bondlist[e.n][0] == e.i0 && bondlist[e.n][1] == e.i1;
  }
  if (same) return edges;
  edges.clear();
  for (int n = 0; n < nbondlist; n++) {
    Edge e;
    if (!wall_edge(n, e.cell, e.i0_is_p)) continue;
    e.n = n;
    e.i0 = bondlist[n][0];
    e.i1 = bondlist[n][1];
    edges.push_back(e);
  }
  edges_stamp = neighbor->ncalls;
  edges_nbond = nbondlist;
  return edges;
}

/* ----------------------------------------------------------------------
   edge e as p -> q, unwrapped coordinates anchored at the local atom of its bond list entry
------------------------------------------------------------------------- */

inline void PlantCellWallGeometry::edge_points(const Edge &e, double *pq) const
{
  // both ends shifted by i0's image shift (i1 is i0's closest image partner): a vertex gets the
  // same coordinates in its two edges, so that the ring is closed to the last bit and a point
  // level with a vertex is counted by the crossing test exactly once (u0 + (x1 - x0) rounds)
  double shift[2];
  double **x = atom->x;
  if (domain->triclinic) {
    double u0[3];
    domain->unmap(x[e.i0], atom->image[e.i0], u0);
    shift[0] = u0[0] - x[e.i0][0];
    shift[1] = u0[1] - x[e.i0][1];
  } else {    // Domain::unmap's orthogonal case: (image count) x (box length), 0 if not periodic
    const imageint im = atom->image[e.i0];
    shift[0] = (int) ((im & IMGMASK) - IMGMAX) * domain->xprd;
    shift[1] = (int) ((im >> IMGBITS & IMGMASK) - IMGMAX) * domain->yprd;
  }
  const double u0[2] = {x[e.i0][0] + shift[0], x[e.i0][1] + shift[1]};
  const double u1x = x[e.i1][0] + shift[0], u1y = x[e.i1][1] + shift[1];
  pq[0] = e.i0_is_p ? u0[0] : u1x;
  pq[1] = e.i0_is_p ? u0[1] : u1y;
  pq[2] = e.i0_is_p ? u1x : u0[0];
  pq[3] = e.i0_is_p ? u1y : u0[1];
}

/* ---------------------------------------------------------------------- */

tagint PlantCellWallGeometry::atom_tag(const Deviation &dev)
{
  tagint t = dev.tag;
  MPI_Bcast(&t, 1, MPI_LMP_TAGINT, dev.rank, world);
  return t;
}

/* ----------------------------------------------------------------------
   one reduction per step: wall polygon sums over the wall bonds, fluid counts and mass;
   then centroid and ellipse, Z (eqn 18) with lambda = P/P0 (doc/errata.rst, E10), D/D0 (eqn 13)
------------------------------------------------------------------------- */

PlantCellWallGeometry::Deviation PlantCellWallGeometry::update(PlantCellRegistry &cells,
                                                               const double *rhostar, double rho0)
{
  const int ncell = cells.ncell(), n1 = ncell + 1;
  PlantCellRegistry::Geometry &g = cells.geometry_rw();
  sums.assign(NSUM * n1, 0.0);
  double **x = atom->x;
  tagint *tag = atom->tag;
  tagint *molecule = atom->molecule;
  int *type = atom->type;

  double pq[4];
  for (const Edge &e : wall_edges()) {
    const tagint c = e.cell;
    edge_points(e, pq);
    const double dx = pq[2] - pq[0], dy = pq[3] - pq[1];
    // relative to the cell's reference point (last step's centroid): no cancellation
    Poly::add_edge(pq[0] - g.ref_x[c], pq[1] - g.ref_y[c], pq[2] - g.ref_x[c], pq[3] - g.ref_y[c],
                   sqrt(dx * dx + dy * dy), &sums[c], n1);
  }

  Deviation dev = {0.0, comm->me, 0};
  std::vector<double> inv_zrho0(n1);
  for (int k = 1; k <= ncell; k++) inv_zrho0[k] = 1.0 / (g.z[k] * rho0);
  for (int i = 0; i < atom->nlocal; i++) {
    if (type[i] != ftype) continue;
    const tagint m = molecule[i];
    sums[SUM_NFLUID * n1 + m] += 1.0;
    sums[SUM_MFLUID * n1 + m] += atom->rmass[i];
    double d = fabs(rhostar[i] * inv_zrho0[m] - 1.0);    // |rho/rho0 - 1|
    if (!std::isfinite(d) || !std::isfinite(x[i][0]) || !std::isfinite(atom->v[i][0]))
      d = NONFINITE;
    if (d > dev.value) {
      dev.value = d;
      dev.tag = tag[i];
    }
  }
  if (!bad_edge.empty()) cells.report_failure(bad_edge);
  if (!cells.failure().empty()) dev.value = FAILURE;    // a style's failure on this rank
  MPI_Allreduce(MPI_IN_PLACE, sums.data(), NSUM * n1, MPI_DOUBLE, MPI_SUM, world);
  struct {
    double value;
    int rank;
  } in = {dev.value, comm->me}, out;    // the rank, not the atom ID: a tagint may not fit an int
  MPI_Allreduce(&in, &out, 1, MPI_DOUBLE_INT, MPI_MAXLOC, world);
  dev.value = out.value;
  dev.rank = out.rank;

  for (int k = 1; k <= ncell; k++) {
    const double *s = &sums[k];
    g.area[k] = s[Poly::AREA * n1];
    g.perimeter[k] = s[Poly::PERIMETER * n1];
    if (g.area[k] > 0.0) {
      double mx, my;
      Poly::ellipse(s, n1, mx, my, g.major[k], g.minor[k]);
      g.cx[k] = g.ref_x[k] + mx;
      g.cy[k] = g.ref_y[k] + my;
      g.ref_x[k] = g.cx[k];
      g.ref_y[k] = g.cy[k];
    }
    g.nfluid[k] = (int) s[SUM_NFLUID * n1];
    g.mfluid[k] = s[SUM_MFLUID * n1] + cells.coarse().mass[k];    // one of them is 0
    if (g.perimeter[k] > 0.0 && g.area[k] > 0.0) {
      if (g.perimeter0[k] <= 0.0) {    // the fresh geometry, first step
        g.perimeter0[k] = g.perimeter[k];
        g.diameter0[k] = Poly::diameter(g.area[k]);
      }
      g.z[k] = PlantCellWallLaw::cell_height(g.perimeter[k] / g.perimeter0[k], beta, cells.z0());
      g.d_ratio[k] = Poly::diameter(g.area[k]) / g.diameter0[k];
    } else if (g.perimeter[k] <= 0.0) {    // no wall: a fluid box
      g.z[k] = cells.z0();
      g.d_ratio[k] = 1.0;
    }
  }
  return dev;
}

/* ---------------------------------------------------------------------- */

void PlantCellWallGeometry::gather_edges(std::vector<double> &all)
{
  std::vector<double> mine;
  double pq[4];
  for (const Edge &e : wall_edges()) {
    edge_points(e, pq);
    mine.insert(mine.end(), {(double) e.cell, pq[0], pq[1], pq[2], pq[3]});
  }
  int nmine = (int) mine.size(), nprocs = comm->nprocs;
  std::vector<int> counts(nprocs), displs(nprocs, 0);
  MPI_Allgather(&nmine, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  for (int p = 1; p < nprocs; p++) displs[p] = displs[p - 1] + counts[p - 1];
  all.assign(displs[nprocs - 1] + counts[nprocs - 1], 0.0);
  MPI_Allgatherv(mine.data(), nmine, MPI_DOUBLE, all.data(), counts.data(), displs.data(),
                 MPI_DOUBLE, world);
  PlantCellUtils::error_if_any(FLERR, lmp, bad_edge);
}
