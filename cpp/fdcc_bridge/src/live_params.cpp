#include "fdcc_bridge/live_params.h"

#include <algorithm>
#include <cmath>

namespace fdcc_bridge {

namespace {

/// The group of a path: what stands before its last slash ("" for none).
std::string group_of(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash);
}

}  // namespace

std::vector<std::string> LiveParams::live_groups() {
  std::vector<std::string> groups;
  for (const fdcc::ParamRow& row : fdcc::param_table()) {
    const std::string group = group_of(row.path);
    if (row.live && std::find(groups.begin(), groups.end(), group) == groups.end()) groups.push_back(group);
  }
  return groups;
}

std::set<std::string> LiveParams::set_by_force_control() {
  // The defaults, then the engine's force controller: what it changed is
  // the engine's (the defaults' stiffness is not zero).
  const fdcc_params p = fdcc_params_default();
  const std::vector<fdcc::ParamRow> rows = fdcc::param_table();
  fdcc_params forced = p;
  std::set<std::string> fixed;
  if (fdcc_params_force_control(&forced) != FDCC_OK) return fixed;
  for (const fdcc::ParamRow& row : rows) {
    double before = 0.0, after = 0.0;
    if (fdcc_params_get(&p, row.path.c_str(), &before) == FDCC_OK &&
        fdcc_params_get(&forced, row.path.c_str(), &after) == FDCC_OK && before != after) {
      fixed.insert(row.path);
    }
  }
  return fixed;
}

std::vector<LiveParams::Entry> LiveParams::bind_group(const std::string& group, const fdcc::Controller& ctrl,
                                                      const std::set<std::string>& fixed) {
  std::vector<Entry> entries;
  for (const fdcc::ParamRow& row : fdcc::param_table()) {
    if (!row.live || group_of(row.path) != group || fixed.count(row.path)) continue;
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
    entries.push_back({row.path.substr(group.empty() ? 0 : group.size() + 1), row.doc + unit, row.min_value,
                       row.max_value, edited, row.kind});
  }
  return entries;
}

bool LiveParams::set(const std::string& path, double value) {
  for (Value& v : values_) {
    if (v.path == path) {
      v.value = value;
      return true;
    }
  }
  for (Extra& v : extras_) {
    if (v.path == path) {
      v.value = value;
      return true;
    }
  }
  return false;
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
