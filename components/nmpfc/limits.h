// Command limits: speed, turn rate and their rates of change. The optimizer projects every
// candidate onto them, so no returned command ever exceeds them.
#pragma once

#include "components/nmpfc/cost.h"
#include "components/nmpfc/models.h"
#include "components/nmpfc/settings.h"

namespace cohort::nmpfc {

/// u with |(v, vn)| <= v_max and |w| <= w_max (radial scaling, the Euclidean projection).
BodyCmd clamp_speed(const BodyCmd& u, const Limits& l);

/// u moved at most a_max dt (translation) and alpha_max dt (turn rate) away from `from`, then
/// clamped to the speeds. If `from` is within the speeds the result is within both limits
/// (projections onto convex sets do not expand distances).
BodyCmd clamp_command(const BodyCmd& u, const BodyCmd& from, double dt, const Limits& l);

/// Makes every move of u feasible: move 0 against `previous` over dt, move c against move c-1
/// over the prediction step T.
void project(Controls& u, int nc, const BodyCmd& previous, double dt, double T, const Limits& l);

/// The safe stop: from `previous`, brake towards zero as hard as the limits allow over dt.
BodyCmd stop_command(const BodyCmd& previous, double dt, const Limits& l);

/// True when u is within the speed limits and, against `from` over dt, the acceleration limits
/// (with a relative tolerance for rounding).
bool within_limits(const BodyCmd& u, const BodyCmd& from, double dt, const Limits& l, double tol = 1e-9);

}  // namespace cohort::nmpfc
