/* ----------------------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers
------------------------------------------------------------------------- */

#include "plantcell_sph_loop.h"

#include "atom.h"
#include "comm.h"
#include "fix_plantcell_fluid.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair_plantcell_sph.h"
#include "plantcell_compat.h"
#include "plantcell_registry.h"
#include "plantcell_sph_kernel.h"

#include <cmath>

using namespace LAMMPS_NS;

namespace {
// a row of atom->x, v or f (each a contiguous n x 3 block): one base pointer for the pair loop
struct XYZ {
  double x, y, z;
};
}    // namespace

/* ---------------------------------------------------------------------- */

PlantCellSPHLoop::~PlantCellSPHLoop()
{
  memory->destroy(fatom);
  memory->destroy(rate);
  memory->destroy(cell_of);
}

/* ---------------------------------------------------------------------- */

void PlantCellSPHLoop::compute(PairPlantCellSPH *pair, FixPlantCellFluid *fluid,
                               const Coeffs &coeffs)
{
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    memory->grow(fatom, nmax, "pair:fatom");
    memory->grow(rate, nmax, "pair:rate");
    memory->grow(cell_of, nmax, "pair:cell_of");
  }
  const PlantCellRegistry &cells = fluid->cells();
  const bool planar = precompute(fluid, coeffs);
  // the neighbours to visit (plantcell_trimmed_list.h)
  trimmed = trim.update(pair->list, neighbor, cell_of, atom->x, atom->nlocal, 2.0 * coeffs.h0,
                        cells.geometry().d_ratio.data(), cells.ncell(), coeffs.cut);
  // one loop per combination of the per-pair switches, so that none is tested per pair; the
  // planar loop leaves out z, whose terms are exact zeros there (see precompute())
  const int key = (force->newton_pair ? 8 : 0) + (pair->evflag ? 4 : 0) +
                  (coeffs.corrected ? 2 : 0) + (planar ? 1 : 0);
  // clang-format off
  switch (key) {
    case 0: eval<0, 0, 0, 0>(pair, fluid, coeffs); break;
    case 1: eval<0, 0, 0, 1>(pair, fluid, coeffs); break;
    case 2: eval<0, 0, 1, 0>(pair, fluid, coeffs); break;
    case 3: eval<0, 0, 1, 1>(pair, fluid, coeffs); break;
    case 4: eval<0, 1, 0, 0>(pair, fluid, coeffs); break;
    case 5: eval<0, 1, 0, 1>(pair, fluid, coeffs); break;
    case 6: eval<0, 1, 1, 0>(pair, fluid, coeffs); break;
    case 7: eval<0, 1, 1, 1>(pair, fluid, coeffs); break;
    case 8: eval<1, 0, 0, 0>(pair, fluid, coeffs); break;
    case 9: eval<1, 0, 0, 1>(pair, fluid, coeffs); break;
    case 10: eval<1, 0, 1, 0>(pair, fluid, coeffs); break;
    case 11: eval<1, 0, 1, 1>(pair, fluid, coeffs); break;
    case 12: eval<1, 1, 0, 0>(pair, fluid, coeffs); break;
    case 13: eval<1, 1, 0, 1>(pair, fluid, coeffs); break;
    case 14: eval<1, 1, 1, 0>(pair, fluid, coeffs); break;
    default: eval<1, 1, 1, 1>(pair, fluid, coeffs); break;
  }
  // clang-format on
  if (force->newton_pair) PlantCellCompat::reverse_comm(comm, pair);

  // the rates to the fix, and the correction for the next step (forward-communicated by the
  // fix), bounded to [0.5, 2]
  double *drho = fluid->drhostar();
  double *c = fluid->visc_corr();
  const int *type = atom->type;
  const int ftype = fluid->fluid_type();
  const int nall = atom->nlocal + atom->nghost;
  for (int i = 0; i < nall; i++) drho[i] = rate[i].drho;
  for (int i = 0; i < atom->nlocal; i++) {
    const double trm = rate[i].trace_m;
    if (type[i] == ftype) c[i] = (trm < 0.0) ? MAX(0.5, MIN(2.0, -2.0 / trm)) : 1.0;
  }
}

/* ----------------------------------------------------------------------
   per atom once (local and ghost), what the pair loop reads of atom j next to each other:
   P/rho^2 with P from eqn (14) at rho = rho* / Z (eqn 15), the 2-d volume m/rho*, the
   correction and the mass; the cell of a fluid atom (-1 for others: molecule IDs are >= 0, so
   one comparison per neighbour selects the fluid pairs of one cell); the rates zeroed.
   Returns whether the fluid is planar on this rank: every fluid atom at one z with v_z = 0
   (2-d LAMMPS: created in the plane, fix enforce2d zeroes v_z and f_z every step). Then every
   delz and dvz of a pair is an exact 0 and every z term of the loop adds an exact (signed)
   zero, so leaving them out changes no value (no FMA contraction: these sums keep their order)
------------------------------------------------------------------------- */

bool PlantCellSPHLoop::precompute(const FixPlantCellFluid *fluid, const Coeffs &coeffs)
{
  double **x = atom->x;
  double **v = atom->v;
  const double *rmass = atom->rmass;
  const int *type = atom->type;
  const tagint *molecule = atom->molecule;
  const int nall = atom->nlocal + atom->nghost;
  const int ftype = fluid->fluid_type();
  const PlantCellRegistry &cells = fluid->cells();
  const double *zc = cells.geometry().z.data();
  const double *pt = cells.schedule().turgor.data();
  const double *rhostar = fluid->rhostar();
  const double *corr = fluid->visc_corr();
  const double rho_ref = coeffs.rho0, kk = coeffs.k;

  int first = 0;
  while (first < nall && type[first] != ftype) first++;
  const double z_plane = (first < nall) ? x[first][2] : 0.0;
  bool planar = true;
  for (int i = 0; i < nall; i++) {
    rate[i].drho = rate[i].trace_m = 0.0;
    if (type[i] != ftype) {
      cell_of[i] = -1;
      continue;
    }
    cell_of[i] = molecule[i];
    planar = planar && x[i][2] == z_plane && v[i][2] == 0.0;
    const double rho = rhostar[i] / zc[molecule[i]];
    FluidAtom &a = fatom[i];
    a.pfac = PlantCellSPH::pressure(rho, rho_ref, kk, pt[molecule[i]]) / (rho * rho);
    a.vol = rmass[i] / rhostar[i];
    a.corr = corr[i];
    a.mass = rmass[i];
  }
  return planar;
}

/* ----------------------------------------------------------------------
   the pair loop over the half list: eqns (10), (11), (16) and tr(M) in one pass
------------------------------------------------------------------------- */

template <int NEWTON_PAIR, int EVFLAG, int CORRECTED, int PLANAR>
void PlantCellSPHLoop::eval(PairPlantCellSPH *pair, const FixPlantCellFluid *fluid,
                            const Coeffs &coeffs)
{
  const XYZ *_noalias const x = (const XYZ *) atom->x[0];
  const XYZ *_noalias const v = (const XYZ *) atom->v[0];
  XYZ *_noalias const f = (XYZ *) atom->f[0];
  const tagint *_noalias const cell_j = cell_of;
  const FluidAtom *_noalias const a = fatom;
  Rate *_noalias const r = rate;
  const int nlocal = atom->nlocal;
  const PlantCellRegistry &cells = fluid->cells();
  const double *zc = cells.geometry().z.data();
  const double *d_ratio = cells.geometry().d_ratio.data();
  const double h0_f = coeffs.h0, two_mu = 2.0 * coeffs.mu;

  const NeighList *list = pair->list;
  const int inum = list->inum;
  const int *const ilist = list->ilist;
  const int *const numneigh = trimmed ? trim.numneigh() : list->numneigh;
  int *const *const firstneigh = trimmed ? trim.firstneigh() : list->firstneigh;

  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const tagint cell = cell_j[i];
    if (cell < 0) continue;    // not fluid
    const double h = h0_f * d_ratio[cell];
    const double inv_h = 1.0 / h;
    const double norm4 = PlantCellSPH::kernel_norm4(h);
    const double cutsq_cell = 4.0 * h * h;
    const double zinv = 1.0 / zc[cell];
    // m_i m_j / (rho_i rho_j Z) = Z V_i V_j with V = m / rho* (rho* = Z rho)
    const double visc_i = two_mu * zc[cell] * a[i].vol;
    const double xi = x[i].x, yi = x[i].y, zi = x[i].z;
    const double vxi = v[i].x, vyi = v[i].y, vzi = v[i].z;
    const double mi = a[i].mass, pfi = a[i].pfac, voli = a[i].vol, corri = a[i].corr;
    double fxi = 0.0, fyi = 0.0, fzi = 0.0, drhoi = 0.0, trmi = 0.0;
    const int *const jlist = firstneigh[i];
    const int jnum = numneigh[i];

    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      // only fluid pairs of one cell, decided before any arithmetic
      if (cell_j[j] != cell) continue;
      const double delx = xi - x[j].x;
      const double dely = yi - x[j].y;
      const double delz = zi - x[j].z;
      double rsq = delx * delx + dely * dely;
      if (!PLANAR) rsq += delz * delz;
      if (rsq >= cutsq_cell) continue;
      const double wr = PlantCellSPH::kernel_derivative_over_r_inside(sqrt(rsq) * inv_h, norm4);
      const double mj = a[j].mass;
      const double dvx = vxi - v[j].x;
      const double dvy = vyi - v[j].y;
      const double dvz = vzi - v[j].z;

      // eqn (10): F_i = -m_i m_j (P_i/rho_i^2 + P_j/rho_j^2) (1/Z) grad_i W
      const double fp = -mi * mj * (pfi + a[j].pfac) * zinv * wr;
      // eqn (11): F_i = m_i m_j (mu_i + mu_j) v_ij / (rho_i rho_j) (1/Z) (1/r) dW/dr,
      // optionally renormalized by c_ij = (c_i + c_j)/2 with c = -2/tr(M) (see doc)
      double fv = visc_i * a[j].vol * wr;
      if (CORRECTED) fv *= 0.5 * (corri + a[j].corr);
      const double fx = fp * delx + fv * dvx;
      const double fy = fp * dely + fv * dvy;
      const double fz = PLANAR ? 0.0 : fp * delz + fv * dvz;
      fxi += fx;
      fyi += fy;
      if (!PLANAR) fzi += fz;

      // eqn (16) with the neighbour's mass (doc/errata.rst, E8): d rho*_i/dt = sum m_j v_ij.grad_i
      // W
      double vdotr = dvx * delx + dvy * dely;
      if (!PLANAR) vdotr += dvz * delz;
      const double vdotgrad = vdotr * wr;
      drhoi += mj * vdotgrad;
      // tr(M_i) = sum_j V_j r dW/dr: -2 for an exact Laplacian in 2-d
      const double rw = rsq * wr;
      trmi += a[j].vol * rw;
      if (NEWTON_PAIR || j < nlocal) {
        f[j].x -= fx;
        f[j].y -= fy;
        if (!PLANAR) f[j].z -= fz;
        r[j].drho += mi * vdotgrad;
        r[j].trace_m += voli * rw;
      }
      if (EVFLAG)
        pair->ev_tally_xyz(i, j, nlocal, NEWTON_PAIR, 0.0, 0.0, fx, fy, fz, delx, dely,
                           PLANAR ? 0.0 : delz);
    }
    f[i].x += fxi;
    f[i].y += fyi;
    if (!PLANAR) f[i].z += fzi;
    r[i].drho += drhoi;
    r[i].trace_m += trmi;
  }
}

/* ---------------------------------------------------------------------- */

int PlantCellSPHLoop::pack_reverse(int n, int first, double *buf) const
{
  int m = 0;
  for (int k = first; k < first + n; k++) {
    buf[m++] = rate[k].drho;
    buf[m++] = rate[k].trace_m;
  }
  return m;
}

void PlantCellSPHLoop::unpack_reverse(int n, const int *list, const double *buf)
{
  int m = 0;
  for (int k = 0; k < n; k++) {
    rate[list[k]].drho += buf[m++];
    rate[list[k]].trace_m += buf[m++];
  }
}

/* ---------------------------------------------------------------------- */

double PlantCellSPHLoop::memory_usage() const
{
  return (double) nmax * (sizeof(FluidAtom) + sizeof(Rate) + sizeof(tagint));
}
