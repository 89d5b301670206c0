/* ----------------------------------------------------------------------
   PLANTCELL package for LAMMPS - SPH-DEM plant tissue drying.
   This software is distributed under the GNU General Public License.

   Contributing authors: the PLANTCELL developers
------------------------------------------------------------------------- */

#include "plantcell_schedule.h"

#include "error.h"
#include "plantcell_utils.h"

#include <cctype>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   states X1 X2 ... steps N [settle F [first|all]] [transition T] [steady TOL WINDOW]
   [halt yes|no|state] [hardening H] [wall_mass scale|fixed] [water turgor|mass]
   [internal group-ID] [output file]
------------------------------------------------------------------------- */

void PlantCellSchedule::parse(Error *error, const char *style, int narg, char **arg, int iarg)
{
  using PlantCellUtils::numeric;
  auto value = [&](const char *key) -> const char * {
    if (iarg + 1 >= narg) error->all(FLERR, "{}: keyword '{}' needs a value", style, key);
    return arg[iarg + 1];
  };
  // a keyword with two named values: 1 for the first, 0 for the second
  auto either = [&](const char *key, const char *yes, const char *no) -> int {
    const char *v = value(key);
    if (strcmp(v, yes) == 0) return 1;
    if (strcmp(v, no) != 0)
      error->all(FLERR, "{}: {} must be {} or {}, got '{}'", style, key, yes, no, v);
    return 0;
  };
  // a count of steps: an integer in [1, 1e15] (a bigint with room to add steps to it)
  auto steps = [&](const char *name, const char *what, const char *str) -> bigint {
    const double n = numeric(FLERR, error, style, name, str);
    if (n != floor(n) || n < 1 || n > 1e15)
      error->all(FLERR, "{}: {} must be an integer in [1, 1e15], got {}", style, what, n);
    return (bigint) n;
  };
  while (iarg < narg) {
    const char *key = arg[iarg];
    if (strcmp(key, "states") == 0) {
      states.clear();
      int k = iarg + 1;
      while (k < narg && (isdigit(arg[k][0]) || arg[k][0] == '.' || arg[k][0] == '-')) {
        const double x = numeric(FLERR, error, style, "states", arg[k]);
        if (!(x > 0.0 && x <= 1.0))
          error->all(FLERR, "{}: moisture state X/X0 must be in (0, 1], got {}", style, x);
        // rewetting is not modelled: L'0 and eqn (8) describe a wall that dries
        if (!states.empty() && x > states.back())
          error->all(FLERR,
                     "{}: states must not increase, got {} after {} (rewetting is not "
                     "modelled)",
                     style, x, states.back());
        states.push_back(x);
        k++;
      }
      if (states.empty())
        error->all(FLERR, "{}: keyword 'states' needs a list of X/X0 values, got '{}'", style,
                   k < narg ? arg[k] : "nothing");
      iarg = k;
      continue;
    } else if (strcmp(key, "steps") == 0) {
      steps_per_state = steps("steps", "steps (per state)", value(key));
    } else if (strcmp(key, "settle") == 0) {
      settle_fraction = numeric(FLERR, error, style, "settle", value(key));
      if (!(settle_fraction >= 0.0 && settle_fraction < 1.0))
        error->all(FLERR, "{}: settle (fraction of a state) must be in [0, 1), got {}", style,
                   settle_fraction);
      // optional: which states settle (all, the default, or the first only)
      if (iarg + 2 < narg &&
          (strcmp(arg[iarg + 2], "first") == 0 || strcmp(arg[iarg + 2], "all") == 0)) {
        settle_first_only = (strcmp(arg[iarg + 2], "first") == 0) ? 1 : 0;
        iarg++;
      }
    } else if (strcmp(key, "transition") == 0) {
      const double t = numeric(FLERR, error, style, "transition", value(key));
      if (t != floor(t) || t < 0 || t > 1e15)
        error->all(FLERR, "{}: transition (steps) must be an integer in [0, 1e15], got {}", style,
                   t);
      transition = (bigint) t;
    } else if (strcmp(key, "steady") == 0) {
      steady_tol = numeric(FLERR, error, style, "steady TOL", value(key));
      if (!(steady_tol > 0.0 && steady_tol < 1.0))
        error->all(FLERR, "{}: steady: tolerance TOL must be in (0, 1), got {}", style, steady_tol);
      if (iarg + 2 >= narg)
        error->all(FLERR, "{}: keyword 'steady' needs TOL and WINDOW (steps)", style);
      steady_window = steps("steady WINDOW", "steady: WINDOW (steps)", arg[iarg + 2]);
      iarg++;
    } else if (strcmp(key, "halt") == 0) {
      const char *v = value(key);
      if (strcmp(v, "state") == 0)
        halt_flag = HALT_STATE;
      else if (strcmp(v, "yes") == 0 || strcmp(v, "no") == 0)
        halt_flag = (strcmp(v, "yes") == 0) ? 1 : 0;
      else
        error->all(FLERR, "{}: halt must be yes, no or state, got '{}'", style, v);
    } else if (strcmp(key, "hardening") == 0) {
      hardening = numeric(FLERR, error, style, "hardening", value(key));
      if (!(hardening >= 0.0 && hardening <= 1.0))
        error->all(FLERR, "{}: hardening must be in [0, 1], got {}", style, hardening);
    } else if (strcmp(key, "wall_mass") == 0) {
      scale_wall_mass = either(key, "scale", "fixed");
    } else if (strcmp(key, "water") == 0) {
      water_mass = 1 - either(key, "turgor", "mass");
    } else if (strcmp(key, "internal") == 0) {
      internal_name = value(key);
    } else if (strcmp(key, "output") == 0) {
      csv_path = value(key);
    } else
      error->all(FLERR, "{}: unknown keyword '{}' (see doc/fix_plantcell_drying.rst)", style, key);
    iarg += 2;
  }
  if (states.empty()) error->all(FLERR, "{}: keyword 'states' (the X/X0 list) is required", style);
  if (steps_per_state == 0)
    error->all(FLERR, "{}: keyword 'states' needs 'steps' (steps per state)", style);
  if (transition > steps_per_state)
    error->all(FLERR, "{}: transition {} is longer than a state (steps {})", style, transition,
               steps_per_state);
  if (halt_flag < 0) halt_flag = (steady_tol > 0.0) ? 1 : 0;
  if (steady_tol > 0.0) {
    if (steady_window > steps_per_state)
      error->all(FLERR, "{}: steady: WINDOW {} is longer than a state's cap (steps {})", style,
                 steady_window, steps_per_state);
    // the first check is at the end of the settling and contraction ramp: one window must fit
    // between it and the cap, else the criterion could never end a state
    for (int i = 0; i < MIN(2, (int) states.size()); i++)
      if (ramp_end(i) + steady_window > steps_per_state)
        error->all(FLERR,
                   "{}: steady: WINDOW {} + state {}'s settling and ramp ({} steps) > cap {}",
                   style, steady_window, i + 1, ramp_end(i), steps_per_state);
  }
}

/* ---------------------------------------------------------------------- */

bigint PlantCellSchedule::settle_steps(int i) const
{
  if (settle_first_only && i > 0) return 0;
  return llround(settle_fraction * steps_per_state);
}

/* ----------------------------------------------------------------------
   water mass: the steps over which state i's target mass is ramped (2 x settle, or half the
   state without settling)
------------------------------------------------------------------------- */

double PlantCellSchedule::mass_ramp(int i) const
{
  const double f = (settle_first_only && i > 0) ? 0.0 : settle_fraction;
  return (f > 0.0) ? 2.0 * f * steps_per_state : 0.5 * steps_per_state;
}

/* ----------------------------------------------------------------------
   steps into state i after which nothing of the schedule changes any more: the end of the
   settling and contraction ramp, of the transition, and with 'water mass' of the target mass
   ramp
------------------------------------------------------------------------- */

bigint PlantCellSchedule::ramp_end(int i) const
{
  bigint k = 2 * settle_steps(i);
  if (i >= 1) k = MAX(k, transition);
  if (water_mass && i >= 1) k = MAX(k, (bigint) ceil(mass_ramp(i)));
  return k;
}

/* ----------------------------------------------------------------------
   X/X0 of a cell at radial position r (0 centre .. 1 edge) in state i:
   X_i (1 - H r (1 - X_i)), drier outside with hardening H > 0
------------------------------------------------------------------------- */

double PlantCellSchedule::moisture(int i, double radial) const
{
  const double x = states[i];
  return x * (1.0 - hardening * radial * (1.0 - x));
}

/* ----------------------------------------------------------------------
   X_c after k steps of state i: with 'transition T' (states after the first) the last
   state's X_c + min(1, k/T) of the step to this one's, else this state's
------------------------------------------------------------------------- */

double PlantCellSchedule::moisture_at(int i, double radial, bigint k) const
{
  if (i < 1 || transition <= 0 || k >= transition) return moisture(i, radial);
  const double s = (double) MAX(k, (bigint) 0) / (double) transition;
  return moisture(i - 1, radial) + s * (moisture(i, radial) - moisture(i - 1, radial));
}

/* ----------------------------------------------------------------------
   water mass: the fluid mass a cell should have at step k of state i >= 1, relative to the
   first state's final mass: ramped linearly from the last state's X to this one's over
   mass_ramp(i) steps, then held
------------------------------------------------------------------------- */

double PlantCellSchedule::target_mass_ratio(int i, double radial, bigint k) const
{
  const double ramp = mass_ramp(i);
  const double s = MIN(1.0, (double) k / MAX(1.0, ramp));
  const double x_prev = moisture(i - 1, radial), x_now = moisture(i, radial);
  return (x_prev + s * (x_now - x_prev)) / moisture(0, radial);
}
