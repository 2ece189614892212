// tool_identification.h: the tool's mass and centre of mass measured by
// the running controller (docs/tool-identification.md): from where the
// tool is, the compliance frame turns (its point held) through orientations
// tilted by `angle` about the start in every horizontal direction, at
// `speed`; at rest at each the sensor's raw readings are averaged; back at
// the start the readings are fitted (fdcc::identify_tool). The caller
// applies the estimate (tool/*) and tares. Framework-neutral: a non-real-
// time thread of the adapter runs it while the real-time updates go on.
#pragma once

#include <fdcc/fdcc.hpp>

#include <array>
#include <atomic>
#include <cstddef>
#include <string>

#include "fdcc_bridge/realtime_core.h"

namespace fdcc_bridge {

/// tool_identification/* (the adapter keys).
struct ToolIdentificationSettings {
  double angle = 0.5;        ///< rad, the tilt of each orientation from the start
  double speed = 0.2;        ///< rad/s, how fast the target turns
  std::size_t poses = 7;     ///< orientations measured, the start among them
  double window_s = 0.5;     ///< s of readings averaged at rest
  /// s to come to rest at an orientation before giving up: the presets'
  /// wrist with the first-run spring torque creeps for about 15 s.
  double rest_timeout_s = 30.0;
  /// The engine's invert_sensor_wrench: the readings' sign as it takes them.
  bool invert_readings = false;
};

struct ToolIdentificationOutcome {
  bool ok = false;
  std::string why;  ///< what went wrong, when not ok
  fdcc_tool_estimate estimate{};
  std::size_t samples = 0;
  double seconds = 0.0;  ///< how long it took
};

/// Runs the whole sequence on the calling thread (it blocks: tens of
/// seconds) while `core`'s updates run elsewhere. `model` is the chain's,
/// `sensor_link` the sensor's frame; `gravity` the base's (gravity/*).
/// During the run the sensor is muted in the engine (the tool turns as a
/// motion controller's would; the readings are what is measured), the
/// target wrench is zero (and stays so) and other targets must not be
/// posted; `cancel` set, a restart of the core, a sensor that gives no
/// readings or is lost end it. The target afterwards is the start pose.
ToolIdentificationOutcome identify_tool(RealtimeCore& core, const fdcc::Model& model, const std::string& sensor_link,
                                        const std::array<double, 3>& gravity,
                                        const ToolIdentificationSettings& settings, const std::atomic<bool>& cancel);

/// The estimate as the YAML of a controller's `tool:` (and the fit's
/// figures as comments).
std::string tool_yaml(const fdcc_tool_estimate& e, std::size_t samples);

}  // namespace fdcc_bridge
