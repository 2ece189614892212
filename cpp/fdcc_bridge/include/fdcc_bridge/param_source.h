// param_source.h: the engine's parameters read from wherever a framework
// keeps them (a ROS 1 namespace, a ROS 2 node), through one callback that
// returns the value under a table path: every row of the parameter table,
// its aliases, its kind and its range, checked in one place.
#pragma once

#include <fdcc/fdcc.hpp>

#include <functional>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace fdcc_bridge {

/// A value under a path, as the framework holds it.
struct ParamValue {
  enum class Kind { kAbsent, kNumber, kFlag, kText, kList, kOther };
  Kind kind = Kind::kAbsent;
  double number = 0.0;            // kNumber (an integer too; .inf allowed)
  bool flag = false;              // kFlag
  std::string text;               // kText
  std::vector<ParamValue> items;  // kList
};

/// A parameter that cannot be taken: the path as given and why.
class ParamError : public std::invalid_argument {
 public:
  ParamError(std::string path, const std::string& why) : std::invalid_argument(why), path_(std::move(path)) {}
  const std::string& path() const noexcept { return path_; }

 private:
  std::string path_;
};

using ParamGetter = std::function<ParamValue(const std::string& path)>;

/// The engine's parameters: those of fdcc_params, and those added after ABI
/// 3, which have no field there (set on the controller by path once it
/// exists).
struct EngineParams {
  fdcc_params params = fdcc_params_default();
  std::vector<std::pair<std::string, double>> by_path;
};

/// Reads every row of the table through `get`: its aliases first, then its
/// path (the path wins). A flag row takes a flag, a number or count row a
/// number; a wrong type, or a value its row rejects, throws ParamError
/// naming the path as given. Starts from `into`. Not real-time safe.
void read_table(const ParamGetter& get, EngineParams& into);

/// The known paths of `adapter` (FDCC_SCOPE_CONTROLLER or _NODELET): the
/// table's rows and aliases and the adapter keys it reads (in any mode).
std::vector<std::string> known_paths(uint32_t adapter);

/// For each group of the known paths ("pd_gains", "pd_gains/trans_x"; ""
/// the top level), the names that may follow it.
std::map<std::string, std::set<std::string>> groups_of(const std::vector<std::string>& paths);

/// Checks the names a framework holds (full paths below its namespace):
/// a value where a group is expected, or an unknown name inside one of the
/// groups, throws ParamError (with the nearest known path); unknown
/// top-level names are left to the caller (unknown_names).
void check_names(const std::vector<std::string>& names, const std::map<std::string, std::set<std::string>>& groups);

/// The top-level names among `names` (full paths) that no known path
/// starts with, each once, in their order.
std::vector<std::string> unknown_names(const std::vector<std::string>& names,
                                       const std::map<std::string, std::set<std::string>>& groups);

/// " (did you mean 'limits/linear_velocity'?)" for a name that is no
/// known path (fdcc_param_nearest), or "" when none is near.
std::string did_you_mean(const std::string& name);

}  // namespace fdcc_bridge
