/* -*- c++ -*- ----------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   The one place where PLANTCELL bridges LAMMPS API versions.
   Supported: LAMMPS 29Sep2021 (Debian bookworm) through the current API.
   LAMMPS_VERSION_NUMBER (yyyymmdd) comes from plantcell_lammps_version.h, which the build
   (CMake or the package's Install.sh) writes from the tree's version.h.
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_COMPAT_H
#define LMP_PLANTCELL_COMPAT_H

#include "plantcell_lammps_version.h"

#include "comm.h"
#include "domain.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "output.h"

#ifndef LAMMPS_VERSION_NUMBER
#error "PLANTCELL: LAMMPS_VERSION_NUMBER (yyyymmdd) is not defined; rerun the package's Install.sh"
#endif

// 24Mar2022: neighbor->add_request() and comm->forward_comm(this) replace the 2021 calls.
#define PLANTCELL_NEW_NEIGH_COMM_API (LAMMPS_VERSION_NUMBER >= 20220324)

namespace LAMMPS_NS {
namespace PlantCellCompat {

  // Full neighbour list for a pair style (a half list needs no shim: Pair::init_style()).
  // `instance` is the style's instance_me (protected, so the caller passes it).
  inline void request_full_list(Neighbor *neighbor, class Pair *pair, int instance)
  {
#if PLANTCELL_NEW_NEIGH_COMM_API
    (void) instance;
    neighbor->add_request(pair, NeighConst::REQ_FULL);
#else
    int irequest = neighbor->request(pair, instance);
    neighbor->requests[irequest]->half = 0;
    neighbor->requests[irequest]->full = 1;
#endif
  }

  // Occasional half list for a fix (built on demand by the fix).
  inline void request_occasional_list(Neighbor *neighbor, class Fix *fix, int instance)
  {
#if PLANTCELL_NEW_NEIGH_COMM_API
    (void) instance;
    neighbor->add_request(fix, NeighConst::REQ_OCCASIONAL);
#else
    int irequest = neighbor->request(fix, instance);
    neighbor->requests[irequest]->pair = 0;
    neighbor->requests[irequest]->fix = 1;
    neighbor->requests[irequest]->occasional = 1;
#endif
  }

  inline void forward_comm(Comm *comm, class Pair *pair)
  {
#if PLANTCELL_NEW_NEIGH_COMM_API
    comm->forward_comm(pair);
#else
    comm->forward_comm_pair(pair);
#endif
  }

  inline void reverse_comm(Comm *comm, class Pair *pair)
  {
#if PLANTCELL_NEW_NEIGH_COMM_API
    comm->reverse_comm(pair);
#else
    comm->reverse_comm_pair(pair);
#endif
  }

  inline void forward_comm(Comm *comm, class Fix *fix, int size = 0)
  {
#if PLANTCELL_NEW_NEIGH_COMM_API
    comm->forward_comm(fix, size);
#else
    comm->forward_comm_fix(fix, size);
#endif
  }

  inline void reverse_comm(Comm *comm, class Fix *fix, int size = 0)
  {
#if PLANTCELL_NEW_NEIGH_COMM_API
    comm->reverse_comm(fix, size);
#else
    comm->reverse_comm_fix(fix, size);
#endif
  }

  // Mid-2025 added a FLERR-taking minimum_image(); the plain form is kept where it exists.
  inline void minimum_image(Domain *domain, double &dx, double &dy, double &dz)
  {
#if LAMMPS_VERSION_NUMBER >= 20250612
    domain->minimum_image(FLERR, dx, dy, dz);
#else
    domain->minimum_image(dx, dy, dz);
#endif
  }

  // newer LAMMPS (2Aug2023 and 4Feb2025, not 29Sep2021) let output refresh its time-based
  // intervals when dt changes (fix dt/reset calls it)
  inline void output_reset_dt(Output *output)
  {
#if LAMMPS_VERSION_NUMBER >= 20230802
    output->reset_dt();
#else
    (void) output;
#endif
  }

}    // namespace PlantCellCompat
}    // namespace LAMMPS_NS

#endif
