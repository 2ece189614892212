// live_params.h: the parameters that change while the controller runs
// (rqt_reconfigure's groups in ROS 1, a parameter callback in ROS 2), bound
// from the engine's parameter table and handed to the real-time core as a
// whole once they pass the engine's checks.
#pragma once

#include <fdcc/fdcc.hpp>

#include <deque>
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
    double* value;
  };

  /// Starts from the running parameters. Not real-time safe.
  void start(const fdcc_params& running) { live_ = running; }

  /// Binds the number rows of the table directly under `group` ("damping",
  /// "pd_gains/trans_x"): a row with an fdcc_params field through that
  /// struct, one without (added after ABI 3) through
  /// fdcc_controller_set_param from `ctrl`'s value, at most
  /// kMaxExtraParams of those (skipped() counts the rest). The entries'
  /// values stay valid while this lives.
  std::vector<Entry> bind_group(const std::string& group, const fdcc::Controller& ctrl);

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
