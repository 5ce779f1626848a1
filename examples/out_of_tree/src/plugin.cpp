// The entry point `cohort` calls when it loads libball_monitor.so.
#include "framework/core/plugin.h"
#include "ball_speed.h"

extern "C" void cohort_plugin_register(cohort::Registry& registry) {
  registry.add<ball_monitor::BallSpeedMonitor>("ball_speed",
                                               "Low-pass filtered ball speed, flagged above a limit");
}
