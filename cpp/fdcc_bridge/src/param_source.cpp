#include "fdcc_bridge/param_source.h"

#include <algorithm>

namespace fdcc_bridge {

void read_table(const ParamGetter& get, EngineParams& into) {
  for (const fdcc::ParamRow& row : fdcc::param_table()) {
    std::vector<std::string> names = row.aliases;
    names.push_back(row.path);
    for (const std::string& name : names) {
      const ParamValue v = get(name);
      if (v.kind == ParamValue::Kind::kAbsent) continue;
      double value = 0.0;
      if (row.kind == FDCC_PARAM_FLAG) {
        if (v.kind != ParamValue::Kind::kFlag) throw ParamError(name, "must be true or false");
        value = v.flag ? 1.0 : 0.0;
      } else {
        if (v.kind != ParamValue::Kind::kNumber) throw ParamError(name, "must be a number");
        value = v.number;
      }
      const fdcc_status status = fdcc_params_set(&into.params, row.path.c_str(), value);
      if (status == FDCC_ERR_UNKNOWN_PARAM) {
        into.by_path.emplace_back(row.path, value);
      } else if (status != FDCC_OK) {
        throw ParamError(name, fdcc_last_error());
      }
    }
  }
}

std::vector<std::string> known_paths(uint32_t adapter) {
  std::vector<std::string> paths;
  for (const fdcc::AdapterKey& key : fdcc::adapter_keys()) {
    if (key.scope & adapter) paths.push_back(key.path);
  }
  for (const fdcc::ParamRow& row : fdcc::param_table()) {
    paths.push_back(row.path);
    paths.insert(paths.end(), row.aliases.begin(), row.aliases.end());
  }
  return paths;
}

std::map<std::string, std::set<std::string>> groups_of(const std::vector<std::string>& paths) {
  std::map<std::string, std::set<std::string>> groups;
  for (const std::string& path : paths) {
    std::string prefix;
    std::size_t start = 0;
    for (;;) {
      const std::size_t slash = path.find('/', start);
      groups[prefix].insert(path.substr(start, slash - start));
      if (slash == std::string::npos) break;
      prefix = path.substr(0, slash);
      start = slash + 1;
    }
  }
  return groups;
}

void check_names(const std::vector<std::string>& names, const std::map<std::string, std::set<std::string>>& groups) {
  for (const std::string& name : names) {
    // A value where a group is expected ("stiffness: 500").
    if (!name.empty() && groups.count(name)) throw ParamError(name, "must be a mapping");
    std::string prefix;  // "": the top level
    for (std::size_t start = 0;;) {
      const std::size_t slash = name.find('/', start);
      const std::string part = name.substr(start, slash - start);
      const auto group = groups.find(prefix);
      // Not one of our groups (an unknown top-level name is the caller's).
      if (group == groups.end() || (prefix.empty() && !group->second.count(part))) break;
      if (!group->second.count(part)) {
        std::string list;
        for (const std::string& a : group->second) list += (list.empty() ? "" : ", ") + a;
        throw ParamError(prefix + "/" + part, "unknown (expected one of " + list + ")" + did_you_mean(name));
      }
      if (slash == std::string::npos) break;
      prefix = name.substr(0, slash);
      start = slash + 1;
    }
  }
}

std::vector<std::string> unknown_names(const std::vector<std::string>& names,
                                       const std::map<std::string, std::set<std::string>>& groups) {
  std::vector<std::string> unknown;
  const std::set<std::string>& top = groups.at("");
  for (const std::string& name : names) {
    const std::string first = name.substr(0, name.find('/'));
    if (!top.count(first) && std::find(unknown.begin(), unknown.end(), first) == unknown.end()) {
      unknown.push_back(first);
    }
  }
  return unknown;
}

std::string did_you_mean(const std::string& name) {
  const char* near = fdcc_param_nearest(name.c_str());
  return near != nullptr ? std::string(" (did you mean '") + near + "'?)" : std::string();
}

}  // namespace fdcc_bridge
