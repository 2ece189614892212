// adapter_keys.h: the keys an adapter reads itself (links, joints, topics,
// the sensor's timing, the nodelet's cycle), read through the same get(path)
// callback as the engine's table and checked against their rows in the
// engine's schema (fdcc_adapter_key_*): kind, range, choices, required,
// and who reads them. No adapter keeps a list of its keys.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "fdcc_bridge/param_source.h"

namespace fdcc_bridge {

/// The adapter keys' values, each checked against its row, with the rows'
/// defaults where a key is not given.
class KeyValues {
 public:
  /// Whether the key was given (false for a key the adapter does not read).
  bool given(const std::string& path) const {
    const auto v = values_.find(path);
    return v != values_.end() && v->second.given;
  }
  /// A number key's value (its default when not given; NaN when it has
  /// none).
  double number(const std::string& path) const;
  /// A flag key's value.
  bool flag(const std::string& path) const { return number(path) != 0.0; }
  /// A text or choice key's value ("" when not given and without default).
  const std::string& text(const std::string& path) const;
  /// A text list key's value (empty when not given).
  const std::vector<std::string>& texts(const std::string& path) const;
  /// A number list key's value (empty when not given).
  const std::vector<double>& numbers(const std::string& path) const;
  /// The keys given that `adapter` does not read in `mode` (FDCC_SCOPE_*
  /// bits), for a warning: a motion controller's ft_sensor_timeout.
  std::vector<std::string> unused_in(uint32_t mode) const;

 private:
  friend KeyValues read_keys(const ParamGetter& get, uint32_t adapter);
  struct Value {
    double number = 0.0;
    std::string text;
    std::vector<std::string> texts;
    std::vector<double> numbers;
    uint32_t scope = 0;
    bool given = false;
  };
  const Value& at(const std::string& path) const;
  std::map<std::string, Value> values_;
};

/// Reads every adapter key through `get` for `adapter`
/// (FDCC_SCOPE_CONTROLLER or _NODELET). Throws ParamError naming the key:
/// a required one missing, a wrong type, a number outside its range, a
/// word that is not one of a choice's, an empty text, a list with a wrong
/// element, or a key only the other adapter reads. Not real-time safe.
KeyValues read_keys(const ParamGetter& get, uint32_t adapter);

}  // namespace fdcc_bridge
