// live_params.h: the parameters that change while the controller runs
// (rqt_reconfigure's groups in ROS 1, a parameter callback in ROS 2), bound
// from the engine's parameter table and handed to the real-time core as a
// whole once they pass the engine's checks.
#pragma once

#include <fdcc/fdcc.hpp>

#include <cstdint>
#include <deque>
#include <set>
#include <string>
#include <vector>

#include "fdcc_bridge/realtime_core.h"

namespace fdcc_bridge {

class LiveParams {
 public:
  /// One bound parameter: its name inside its group, its doc with the unit,
  /// the table's range and the live value a framework edits.
  struct Entry {
    std::string name;
    std::string description;
    double min_value;
    double max_value;
    double* value;  ///< a flag as 0 or 1, a count as a whole number
    int32_t kind;   ///< FDCC_PARAM_NUMBER, _FLAG or _COUNT
  };

  /// The groups of the table's live rows, in its order: "" for the top
  /// level, "damping", "pd_gains/trans_x". A framework serves each.
  static std::vector<std::string> live_groups();

  /// The rows the engine sets itself for a force controller
  /// (fdcc_params_force_control: its stiffness), which a force
  /// controller's user cannot change.
  static std::set<std::string> set_by_force_control();

  /// Starts from the running parameters. Not real-time safe.
  void start(const fdcc_params& running) { live_ = running; }

  /// Binds the live rows of the table directly under `group` ("" the top
  /// level, "damping", "pd_gains/trans_x"), except those in `fixed`: a row
  /// with an fdcc_params field through that struct, one without (added
  /// after ABI 3) through fdcc_controller_set_param from `ctrl`'s value, at
  /// most kMaxExtraParams of those (skipped() counts the rest). The
  /// entries' values stay valid while this lives.
  std::vector<Entry> bind_group(const std::string& group, const fdcc::Controller& ctrl,
                                const std::set<std::string>& fixed = {});

  /// Sets a bound row's value by its path (not applied until apply()):
  /// false when no bound entry has that path. The caller serialises it as
  /// apply(). Not real-time safe.
  bool set(const std::string& path, double value);

  /// The parameters last applied (or started from).
  const fdcc_params& running() const noexcept { return live_; }

  /// How many rows bind_group() left out (beyond kMaxExtraParams).
  std::size_t skipped() const noexcept { return skipped_; }

  /// Every bound value on the running parameters, accepted only as a whole:
  /// checked (the engine's validation, the table's ranges) and posted to
  /// `core`; else false and why (the running ones stay). The caller
  /// serialises it with the framework's edits of the values.
  bool apply(RealtimeCore& core, std::string& why);

 private:
  struct Value {
    std::string path;
    double value;
  };
  struct Extra {
    std::string path;
    double value;
    const char* c_path;  // static in the library
    double min_value, max_value;
  };
  fdcc_params live_{};
  std::deque<Value> values_;  // deques: the entries point into them
  std::deque<Extra> extras_;
  std::size_t skipped_ = 0;
};

}  // namespace fdcc_bridge
