#include "fdcc_bridge/live_params.h"

#include <cmath>

namespace fdcc_bridge {

std::vector<LiveParams::Entry> LiveParams::bind_group(const std::string& group, const fdcc::Controller& ctrl) {
  std::vector<Entry> entries;
  for (const fdcc::ParamRow& row : fdcc::param_table()) {
    const std::size_t slash = row.path.rfind('/');
    if (row.kind != FDCC_PARAM_NUMBER || slash == std::string::npos || row.path.substr(0, slash) != group) continue;
    double value = 0.0;
    double* edited = nullptr;
    if (fdcc_params_get(&live_, row.path.c_str(), &value) == FDCC_OK) {
      values_.push_back({row.path, value});
      edited = &values_.back().value;
    } else if (const double now = ctrl.param(row.c_path); !std::isnan(now)) {
      if (extras_.size() == kMaxExtraParams) {
        ++skipped_;
        continue;
      }
      extras_.push_back({row.path, now, row.c_path, row.min_value, row.max_value});
      edited = &extras_.back().value;
    } else {
      continue;
    }
    const std::string unit = row.unit.empty() ? "" : " (" + row.unit + ")";
    // The table's range as it is: a slider scales an infinite end (a finite
    // huge one would collapse it).
    entries.push_back({row.path.substr(slash + 1), row.doc + unit, row.min_value, row.max_value, edited});
  }
  return entries;
}

bool LiveParams::apply(RealtimeCore& core, std::string& why) {
  fdcc_params next = live_;
  for (const Value& v : values_) {
    if (fdcc_params_set(&next, v.path.c_str(), v.value) != FDCC_OK) {
      why = fdcc_last_error();
      return false;
    }
  }
  if (fdcc::validate(next) != FDCC_OK) {
    why = fdcc_last_error();
    return false;
  }
  // The rest within their rows' ranges (the engine checks the rest when it
  // takes them: a rejection is counted, RealtimeCore::take_rejected_params).
  ExtraParams extra{};
  for (const Extra& v : extras_) {
    if (!(v.value >= v.min_value && v.value <= v.max_value)) {
      why = v.path + " = " + std::to_string(v.value) + " is outside its range";
      return false;
    }
    extra.path[extra.n] = v.c_path;
    extra.value[extra.n] = v.value;
    ++extra.n;
  }
  live_ = next;
  core.post_params(live_, extra);
  return true;
}

}  // namespace fdcc_bridge
