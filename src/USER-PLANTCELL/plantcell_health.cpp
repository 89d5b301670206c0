/* ----------------------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers
------------------------------------------------------------------------- */

#include "plantcell_health.h"

#include "atom.h"
#include "bond.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "lmptype.h"
#include "neighbor.h"
#include "plantcell_polygon.h"
#include "plantcell_registry.h"
#include "plantcell_utils.h"
#include "update.h"

#include <cmath>

using namespace LAMMPS_NS;

// dt / smallest bound up to which every case of the stability map of a drying cell ran
// (examples/sweeps/stability-cell.toml: fixed dt stable at 0.5-0.75 of the driest state's
// bound, 'dt auto 0.7' stable at 24, 48 and 96 wall particles, 0.85 not at 24)
static constexpr double STABLE_FRACTION = 0.7;

/* ---------------------------------------------------------------------- */

PlantCellHealth::PlantCellHealth(LAMMPS *_lmp, const char *_style, PlantCellWallGeometry *_geometry,
                                 double _tol, std::function<PlantCellStability::Bounds()> _bounds,
                                 std::function<double(double)> _turgor_max) :
    Pointers(_lmp),
    style(_style), geom(_geometry), density_tol(_tol), bounds(std::move(_bounds)),
    turgor_max(std::move(_turgor_max))
{
}

/* ----------------------------------------------------------------------
   what most likely made the fluid fail, judged from the numbers: the time step against its
   bounds at the current wall mass, then the wall stretch (turgor too high for the wall)
------------------------------------------------------------------------- */

std::string PlantCellHealth::likely_cause(const PlantCellRegistry &cells)
{
  const PlantCellStability::Bounds b = bounds();
  const double dt = update->dt;
  if (dt > b.smallest())
    return fmt::format("the time step {:.4g} exceeds the {:.4g} bound of the {}: reduce dt "
                       "(bounds: fluid {:.3g}, viscous {:.3g}, wall {:.3g})",
                       dt, b.smallest(), b.binding(), b.fluid, b.viscous, b.wall);
  if (dt > STABLE_FRACTION * b.smallest())
    return fmt::format("the time step {:.4g} is {:.2f} x the {:.4g} bound of the {}; drying "
                       "runs are stable up to about {} x it (the stability map, "
                       "doc/fix_plantcell_fluid.rst): reduce dt, or use 'dt auto {}' "
                       "(bounds: fluid {:.3g}, viscous {:.3g}, wall {:.3g})",
                       dt, dt / b.smallest(), b.smallest(), b.binding(), STABLE_FRACTION,
                       STABLE_FRACTION, b.fluid, b.viscous, b.wall);
  const auto &g = cells.geometry();
  double stretch = 0.0;
  int cell = 0;
  for (int c = 1; c <= cells.ncell(); c++)
    if (g.perimeter0[c] > 0.0 && g.perimeter[c] / g.perimeter0[c] > stretch) {
      stretch = g.perimeter[c] / g.perimeter0[c];
      cell = c;
    }
  for (int c = 1; c <= cells.ncell(); c++) {
    if (g.diameter0[c] <= 0.0 || (g.nfluid[c] == 0 && !cells.is_coarse(c))) continue;
    const double pmax = turgor_max(0.5 * g.diameter0[c]);
    if (cells.schedule().turgor[c] > pmax)
      return fmt::format("cell {}'s turgor P_T = {:.4g} is above {:.4g}, the largest pressure "
                         "its wall holds (hoop balance of eqns 2, 3 and 18): the turgor is too "
                         "high for the wall, the cell swells without bound",
                         c, cells.schedule().turgor[c], pmax);
  }
  if (stretch > 1.5)
    return fmt::format("cell {}'s wall is stretched {:.3g} x (perimeter / fresh perimeter): the "
                       "turgor P_T = {:.4g} is too high for the wall",
                       cell, stretch, cells.schedule().turgor[cell]);
  return fmt::format("dt = {:.4g} is within its bounds (fluid {:.3g}, viscous {:.3g}, wall "
                     "{:.3g}) and no wall is overstretched: most likely fluid crossing a wall "
                     "(a leak) or cells that start in contact (a wall resolution too coarse "
                     "for the pectin gap)",
                     dt, b.fluid, b.viscous, b.wall);
}

/* ---------------------------------------------------------------------- */

void PlantCellHealth::check_step(const PlantCellWallGeometry::Deviation &dev,
                                 const PlantCellRegistry &cells)
{
  if (dev.value >= PlantCellWallGeometry::FAILURE) {    // a style's failure, on rank dev.rank
    int blowup = cells.failure_is_blowup() ? 1 : 0;
    MPI_Allreduce(MPI_IN_PLACE, &blowup, 1, MPI_INT, MPI_MAX, world);
    const std::string cause = blowup ? likely_cause(cells) : std::string();    // collective
    const std::string &mine = cells.failure();
    const bool add_cause = !mine.empty() && cells.failure_is_blowup();
    PlantCellUtils::error_if_any(FLERR, lmp, add_cause ? mine + ": " + cause : mine);
  }
  if (dev.value >= PlantCellWallGeometry::NONFINITE) {
    const tagint at = geom->atom_tag(dev);    // collective, as likely_cause()
    PlantCellUtils::stop(FLERR, lmp,
                         fmt::format("{}: non-finite position, velocity or density at atom {} "
                                     "step {}: {}",
                                     style, at, update->ntimestep, likely_cause(cells)));
  }
  if (dev.value > density_tol) {
    const tagint at = geom->atom_tag(dev);
    PlantCellUtils::stop(FLERR, lmp,
                         fmt::format("{}: density off by {:.3g} % at atom {} step {} (limit "
                                     "{:.3g} %): {}",
                                     style, 100.0 * dev.value, at, update->ntimestep,
                                     100.0 * density_tol, likely_cause(cells)));
  }
  const auto &g = cells.geometry();
  for (int c = 1; c <= cells.ncell(); c++)
    if (g.perimeter[c] > 0.0 && g.area[c] <= 0.0)
      PlantCellUtils::stop(FLERR, lmp,
                           fmt::format("{}: cell {} wall area {} <= 0 at step {}: wall IDs must "
                                       "run counter-clockwise, or the wall folded over",
                                       style, c, g.area[c], update->ntimestep));
}

/* ----------------------------------------------------------------------
   |v| dt against the skin, every atom: at the physical speeds of drying (um/ms) a particle
   moves ~1e-12 m per step, so one that would cross the skin in a step is blowing up
------------------------------------------------------------------------- */

void PlantCellHealth::check_motion(const PlantCellRegistry &cells)
{
  double **v = atom->v;
  struct {
    double value;
    int rank;
  } fast = {0.0, comm->me}, all;
  int index = -1;
  for (int i = 0; i < atom->nlocal; i++) {
    const double v2 = v[i][0] * v[i][0] + v[i][1] * v[i][1] + v[i][2] * v[i][2];
    if (v2 > fast.value || !std::isfinite(v2)) {
      fast.value = std::isfinite(v2) ? v2 : HUGE_VAL;
      index = i;
    }
  }
  MPI_Allreduce(&fast, &all, 1, MPI_DOUBLE_INT, MPI_MAXLOC, world);
  const double skin = neighbor->skin;
  const double step = sqrt(all.value) * update->dt;
  if (update->ntimestep % BOUNDARY_EVERY == 0 && std::isfinite(step))
    check_boundary(cells, 2.0 * BOUNDARY_EVERY * step, sqrt(all.value));    // twice the travel
  if (!(step > skin) || skin <= 0.0) return;
  tagint tag = (comm->me == all.rank && index >= 0) ? atom->tag[index] : 0;
  MPI_Allreduce(MPI_IN_PLACE, &tag, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  const std::string cause = likely_cause(cells);    // collective
  PlantCellUtils::stop(FLERR, lmp,
                       fmt::format("{}: atom {} moves {:.3g} m per step at step {}, more than "
                                   "the neighbour skin {:.3g} (|v| = {:.3g} m/s): the run is "
                                   "blowing up: {}",
                                   style, tag, step, update->ntimestep, skin, sqrt(all.value),
                                   cause));
}

/* ----------------------------------------------------------------------
   an atom within `margin` of a fixed box face (boundary f), which LAMMPS loses when it
   crosses it (then "Bond atoms missing" or "Lost atoms", no cause): stop first, naming a
   drift of the whole tissue (its centre of mass at half the fastest atom's speed `vmax` or
   more) or else a run blowing up, with its likely cause
------------------------------------------------------------------------- */

void PlantCellHealth::check_boundary(const PlantCellRegistry &cells, double margin, double vmax)
{
  double **x = atom->x, **v = atom->v;
  const double *lo = domain->boxlo, *hi = domain->boxhi;
  // this rank's first such atom and its face (2 d + side), then the one of the largest tag
  tagint tag = 0;
  int face = 0;
  for (int i = 0; i < atom->nlocal && !tag; i++)
    for (int d = 0; d < domain->dimension && !tag; d++)
      for (int side = 0; side < 2 && !tag; side++)
        if (domain->boundary[d][side] == 1 &&
            (side == 0 ? x[i][d] - lo[d] : hi[d] - x[i][d]) < margin) {
          tag = atom->tag[i];
          face = 2 * d + side;
        }
  tagint first = 0;
  MPI_Allreduce(&tag, &first, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  if (first == 0) return;
  int mine = (tag == first) ? face : 0, which = 0;
  MPI_Allreduce(&mine, &which, 1, MPI_INT, MPI_SUM, world);
  double p[3] = {0.0, 0.0, 0.0};
  for (int i = 0; i < atom->nlocal; i++) {
    const double m = atom->rmass_flag ? atom->rmass[i] : atom->mass[atom->type[i]];
    p[0] += m * v[i][0];
    p[1] += m * v[i][1];
    p[2] += m;
  }
  double all[3];
  MPI_Allreduce(p, all, 3, MPI_DOUBLE, MPI_SUM, world);
  const double vx = all[0] / all[2], vy = all[1] / all[2];
  const bool drift = sqrt(vx * vx + vy * vy) >= 0.5 * vmax;
  const std::string why = drift
      ? std::string("a drift of the whole tissue: a force or mass exchange that does not "
                    "conserve momentum; make the box larger or find what moves it")
      : fmt::format("the fastest atom moves at {:.3g} m/s: the run is blowing up: {}", vmax,
                    likely_cause(cells));    // collective
  PlantCellUtils::stop(FLERR, lmp,
                       fmt::format("{}: atom {} is within {:.3g} m of the box's fixed {} {} "
                                   "face at step {}, where LAMMPS would lose it; the tissue's "
                                   "centre of mass moves at ({:.3g}, {:.3g}) m/s: {}",
                                   style, first, margin, which % 2 ? "upper" : "lower",
                                   "xyz"[which / 2], update->ntimestep, vx, vy, why));
}

/* ----------------------------------------------------------------------
   even-odd rule: is point p inside the polygon made of the given edges of `all`
------------------------------------------------------------------------- */

bool PlantCellHealth::inside_polygon(const double *p, const std::vector<double> &all,
                                     const std::vector<int> &edges)
{
  bool in = false;
  for (int e : edges) {
    const double x1 = all[e + 1], y1 = all[e + 2], x2 = all[e + 3], y2 = all[e + 4];
    if ((y1 > p[1]) != (y2 > p[1]) && p[0] < x1 + (p[1] - y1) * (x2 - x1) / (y2 - y1)) in = !in;
  }
  return in;
}

/* ----------------------------------------------------------------------
   a disc (x, y, r^2) that no edge of a cell's closed ring of edges crosses, around the mean
   of its vertices if that point is inside (r^2 = 0 where it is not): every point of the disc
   has the parity of its centre, so a fluid atom in it is inside without the edge test. r is the
   centre's distance to the nearest edge, less 1e-6 of itself: far beyond the rounding of the
   crossing test, whose answer is exact anywhere but within ~1e-15 of an edge.
------------------------------------------------------------------------- */

void PlantCellHealth::inner_disc(const std::vector<double> &all, const std::vector<int> &edges,
                                 double *disc)
{
  disc[0] = disc[1] = disc[2] = 0.0;
  if (edges.empty()) return;
  double o[2] = {0.0, 0.0};
  for (int e : edges) {
    o[0] += all[e + 1];
    o[1] += all[e + 2];
  }
  o[0] /= edges.size();
  o[1] /= edges.size();
  if (!inside_polygon(o, all, edges)) return;
  double r2 = HUGE_VAL;
  for (int e : edges) {    // distance^2 of o to segment (x1, y1)-(x2, y2)
    const double x1 = all[e + 1], y1 = all[e + 2], dx = all[e + 3] - x1, dy = all[e + 4] - y1;
    const double t = PlantCellPolygon::nearest_on_segment(o[0] - x1, o[1] - y1, 0.0, dx, dy, 0.0,
                                                          dx * dx + dy * dy);
    const double ex = x1 + t * dx - o[0], ey = y1 + t * dy - o[1];
    r2 = MIN(r2, ex * ex + ey * ey);
  }
  disc[0] = o[0];
  disc[1] = o[1];
  disc[2] = r2 * (1.0 - 2e-6);    // (r (1 - 1e-6))^2
}

/* ----------------------------------------------------------------------
   every rank gets all wall edges once (n_cells x N_w x 5 doubles) and tests its fluid; the
   atoms in a cell's inner disc need no edge test
------------------------------------------------------------------------- */

int PlantCellHealth::count_leaks(int ncell)
{
  std::vector<double> all;
  geom->gather_edges(all);
  std::vector<std::vector<int>> by_cell(ncell + 1);
  for (size_t e = 0; e < all.size(); e += 5) by_cell[(int) all[e]].push_back((int) e);
  // the disc only where the edges close the ring (one per wall particle): an open ring (a bond
  // lost) has no inside of constant parity
  std::vector<double> disc(3 * (ncell + 1), 0.0);
  for (int c = 1; c <= ncell; c++)
    if ((tagint) by_cell[c].size() == geom->last_wall(c) - geom->first_wall(c) + 1)
      inner_disc(all, by_cell[c], &disc[3 * c]);

  const int ftype = geom->fluid_type();
  int outside = 0;
  tagint first = MAXTAGINT;
  double info[4] = {0.0, 0.0, 0.0, 0.0};    // cell, x, y, other cell
  for (int i = 0; i < atom->nlocal; i++) {
    if (atom->type[i] != ftype) continue;
    const auto &list = by_cell[atom->molecule[i]];
    if (list.empty()) continue;
    double p[3];
    domain->unmap(atom->x[i], atom->image[i], p);
    const double *d = &disc[3 * atom->molecule[i]];
    const double dx = p[0] - d[0], dy = p[1] - d[1];
    if (dx * dx + dy * dy < d[2] || inside_polygon(p, all, list)) continue;
    outside++;
    keep_lowest(i, p, 0, first, info);
  }
  int total = 0;
  MPI_Allreduce(&outside, &total, 1, MPI_INT, MPI_SUM, world);
  where[0].clear();
  if (total > 0) describe_first(0, first, info);    // collective: total is the same everywhere
  return total;
}

/* ----------------------------------------------------------------------
   an offender of a count: kept if its ID is the lowest so far (info: cell, x, y, other cell)
------------------------------------------------------------------------- */

void PlantCellHealth::keep_lowest(int i, const double *p, int other, tagint &first, double *info)
{
  if (atom->tag[i] >= first) return;
  first = atom->tag[i];
  info[0] = atom->molecule[i];
  info[1] = p[0];
  info[2] = p[1];
  info[3] = other;
}

/* ----------------------------------------------------------------------
   the first offender of a count (lowest atom ID over all ranks): its rank sends cell,
   position and (wall particles) the cell it is inside
------------------------------------------------------------------------- */

void PlantCellHealth::describe_first(int k, tagint tag, const double *info)
{
  tagint lowest = MAXTAGINT;
  MPI_Allreduce(&tag, &lowest, 1, MPI_LMP_TAGINT, MPI_MIN, world);
  double mine[4] = {0.0, 0.0, 0.0, 0.0}, sum[4];
  if (tag == lowest)
    for (int j = 0; j < 4; j++) mine[j] = info[j];
  MPI_Allreduce(mine, sum, 4, MPI_DOUBLE, MPI_SUM, world);
  where[k] = (k == 0) ? fmt::format("first: fluid atom {} of cell {} at ({:.4g}, {:.4g})", lowest,
                                    (int) sum[0], sum[1], sum[2])
                      : fmt::format("first: wall atom {} of cell {} at ({:.4g}, {:.4g}), inside "
                                    "cell {}",
                                    lowest, (int) sum[0], sum[1], sum[2], (int) sum[3]);
}

/* ----------------------------------------------------------------------
   cell-cell interpenetrations: wall particles inside another cell's wall polygon
   (bounding boxes first)
------------------------------------------------------------------------- */

int PlantCellHealth::count_intrusions(int ncell)
{
  std::vector<double> all;
  geom->gather_edges(all);
  std::vector<double> box(4 * (ncell + 1), 0.0);
  std::vector<int> has(ncell + 1, 0);
  std::vector<std::vector<int>> by_cell(ncell + 1);
  for (size_t e = 0; e < all.size(); e += 5) {
    const int c = (int) all[e];
    by_cell[c].push_back((int) e);
    double *b = &box[4 * c];
    for (int k = 0; k < 2; k++) {
      const double ex = all[e + 1 + 2 * k], ey = all[e + 2 + 2 * k];
      if (!has[c]) {
        b[0] = b[1] = ex;
        b[2] = b[3] = ey;
        has[c] = 1;
      }
      b[0] = MIN(b[0], ex);
      b[1] = MAX(b[1], ex);
      b[2] = MIN(b[2], ey);
      b[3] = MAX(b[3], ey);
    }
  }
  const int wtype = geom->wall_type();
  int inside = 0;
  tagint first = MAXTAGINT;
  double info[4] = {0.0, 0.0, 0.0, 0.0};    // cell, x, y, other cell
  for (int i = 0; i < atom->nlocal; i++) {
    if (atom->type[i] != wtype) continue;
    double p[3];
    domain->unmap(atom->x[i], atom->image[i], p);
    for (int c = 1; c <= ncell; c++) {
      if (c == atom->molecule[i] || !has[c]) continue;
      const double *b = &box[4 * c];
      if (p[0] < b[0] || p[0] > b[1] || p[1] < b[2] || p[1] > b[3]) continue;
      if (!inside_polygon(p, all, by_cell[c])) continue;
      inside++;
      keep_lowest(i, p, c, first, info);
    }
  }
  int total = 0;
  MPI_Allreduce(&inside, &total, 1, MPI_INT, MPI_SUM, world);
  where[1].clear();
  if (total > 0) describe_first(1, first, info);    // collective: total is the same everywhere
  return total;
}

/* ----------------------------------------------------------------------
   at init: nf_all fluid atoms in all. A fluid type without atoms while other non-wall atoms
   exist (the real fluid left out of the model); fluid in a cell without a wall (held by
   nothing, never leak-checked)
------------------------------------------------------------------------- */

void PlantCellHealth::check_topology(bigint nf_all, int ncell)
{
  // topology: a fluid type without atoms while other non-wall atoms exist (the fluid left out
  // of the model), fluid in a cell without a wall (never held, never leak-checked)
  bigint nother = 0, nother_all = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->type[i] != geom->fluid_type() && atom->type[i] != geom->wall_type()) nother++;
  MPI_Allreduce(&nother, &nother_all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (nf_all == 0 && nother_all > 0)
    error->all(FLERR,
               "{}: no atom has the fluid type {}, but {} atoms are neither fluid nor wall "
               "(type {}): check the 'fluid' and 'wall' types",
               style, geom->fluid_type(), nother_all, geom->wall_type());
  if (geom->wall_type() > 0 && nf_all > 0) {
    std::vector<int> nw(ncell + 1, 0), nf(ncell + 1, 0);
    for (int i = 0; i < atom->nlocal; i++) {
      const tagint c = atom->molecule[i];
      if (c < 1 || c > ncell) continue;
      if (atom->type[i] == geom->wall_type()) nw[c]++;
      if (atom->type[i] == geom->fluid_type()) nf[c]++;
    }
    MPI_Allreduce(MPI_IN_PLACE, nw.data(), ncell + 1, MPI_INT, MPI_SUM, world);
    MPI_Allreduce(MPI_IN_PLACE, nf.data(), ncell + 1, MPI_INT, MPI_SUM, world);
    for (int c = 1; c <= ncell; c++)
      if (nf[c] > 0 && nw[c] == 0)
        error->all(FLERR,
                   "{}: cell {} has {} fluid particles but no wall particles (type {}): "
                   "its fluid would be held by nothing",
                   style, c, nf[c], geom->wall_type());
  }
}

/* ----------------------------------------------------------------------
   at init: the cell height law is given twice (to fix plantcell/fluid for the cell, to bond
   plantcell/wall per element): they must agree, or eqns (3) and (18) describe different cells
------------------------------------------------------------------------- */

double PlantCellHealth::height_law_beta(double z0, double beta)
{
  auto wall = force->bond_match("plantcell/wall");
  int dim = 0;
  auto z0_wall = wall ? static_cast<double *>(wall->extract("Z0", dim)) : nullptr;
  auto beta_wall = wall ? static_cast<double *>(wall->extract("beta", dim)) : nullptr;
  const bool given = beta >= 0.0;
  int first = 0;    // the first plantcell/wall type: its beta is taken when none is given
  for (int t = 1; z0_wall && beta_wall && t <= atom->nbondtypes; t++) {
    if (!wall->setflag || !wall->setflag[t]) continue;    // not a plantcell/wall type
    if (!given && !first) beta = beta_wall[t], first = t;
    if (fabs(z0_wall[t] - z0) > 1e-12 * z0)
      error->all(FLERR, "{}: height {} differs from bond plantcell/wall type {}'s Z0 {}: give the "
                 "same cell", style, z0, t, z0_wall[t]);
    if (fabs(beta_wall[t] - beta) > 1e-12 && given)
      error->all(FLERR, "{}: beta {} differs from bond plantcell/wall type {}'s {}: give the same "
                 "(or leave the fix's out: it takes the bond's)", style, beta, t, beta_wall[t]);
    if (fabs(beta_wall[t] - beta) > 1e-12)
      error->all(FLERR, "{}: bond plantcell/wall types {} and {} have beta {} and {}: the cell "
                 "height of eqn 18 takes one beta", style, first, t, beta, beta_wall[t]);
  }
  return beta >= 0.0 ? beta : 0.5;
}
