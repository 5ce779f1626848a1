// The formation metrics of the paper's figures, one robot at one instant; the same definitions
// as components/metrics/formation_metrics.cpp (which `cohort metrics` and `cohort plot` use).

/** An angle wrapped into (-pi, pi] [rad]. */
export function wrap(a) {
  const twoPi = 2 * Math.PI;
  a -= twoPi * Math.round(a / twoPi); // to the nearest multiple of 2 pi
  return a <= -Math.PI ? a + twoPi : a;
}

/** ||P_t^Rn|| of eq. 10: from the robot's centre to the target [m]. */
export function distance(robot, target) {
  return Math.hypot(target.x - robot.x, target.y - robot.y);
}

/** delta(theta_Rn, theta_t^Rn) of (18c): the target's bearing minus the heading [rad]. */
export function facingError(robot, target) {
  return wrap(Math.atan2(target.y - robot.y, target.x - robot.x) - robot.theta);
}

/**
 * P~ . V~ of (18d): the unit vector to the target dotted with the target's unit velocity; 0
 * when the target moves slower than minSpeed [m/s].
 */
export function innerProduct(robot, target, velocity, minSpeed = 0.05) {
  const speed = Math.hypot(velocity.x, velocity.y);
  const d = distance(robot, target);
  if (speed < minSpeed || d <= 0) return 0;
  return ((target.x - robot.x) * velocity.x + (target.y - robot.y) * velocity.y) / (d * speed);
}
