#include "fdcc_bridge/adapter_keys.h"

#include <fdcc/fdcc.hpp>

#include <cmath>
#include <sstream>

namespace fdcc_bridge {

namespace {

std::string end_text(double x) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  std::ostringstream s;
  s << x;
  return s.str();
}

/// A number against its key's range (the interval as the docs print it).
void check_number(const fdcc::AdapterKey& key, const std::string& path, double x) {
  // No adapter key takes an infinity (none means "off" by it).
  if (!std::isfinite(x)) throw ParamError(path, "must be finite");
  const bool above_min = x > key.min_value || (x == key.min_value && !key.min_excluded);
  if (above_min && x <= key.max_value) return;
  const std::string unit = key.unit.empty() ? "" : " " + key.unit;
  // An infinite end is open (as the docs print it).
  const bool open = key.min_excluded || std::isinf(key.min_value);
  throw ParamError(path, "must be in " + std::string(open ? "(" : "[") + end_text(key.min_value) + ", " +
                             end_text(key.max_value) + (std::isinf(key.max_value) ? ")" : "]") + unit);
}

std::string text_of(const fdcc::AdapterKey& key, const std::string& path, const ParamValue& v) {
  if (v.kind != ParamValue::Kind::kText) throw ParamError(path, "must be a string");
  if (v.text.empty()) throw ParamError(path, "must not be empty");
  if (key.kind != FDCC_PARAM_CHOICE) return v.text;
  std::string words;
  for (const std::string& w : key.choices) {
    if (w == v.text) return v.text;
    words += (words.empty() ? "" : ", ") + w;
  }
  throw ParamError(path, "'" + v.text + "' is not one of " + words);
}

std::string who(uint32_t scope) {
  return scope & FDCC_SCOPE_NODELET ? "the nodelet" : "the ros_control controllers";
}

}  // namespace

const KeyValues::Value& KeyValues::at(const std::string& path) const {
  const auto v = values_.find(path);
  if (v == values_.end()) throw std::out_of_range("no adapter key '" + path + "'");
  return v->second;
}

double KeyValues::number(const std::string& path) const { return at(path).number; }
const std::string& KeyValues::text(const std::string& path) const { return at(path).text; }
const std::vector<std::string>& KeyValues::texts(const std::string& path) const { return at(path).texts; }
const std::vector<double>& KeyValues::numbers(const std::string& path) const { return at(path).numbers; }

std::vector<std::string> KeyValues::unused_in(uint32_t mode) const {
  std::vector<std::string> unused;
  for (const auto& [path, value] : values_) {
    if (value.given && !(value.scope & mode)) unused.push_back(path);
  }
  return unused;
}

KeyValues read_keys(const ParamGetter& get, uint32_t adapter) {
  using Kind = ParamValue::Kind;
  KeyValues out;
  for (const fdcc::AdapterKey& key : fdcc::adapter_keys()) {
    const ParamValue v = get(key.path);
    if (!(key.scope & adapter)) {
      if (v.kind != Kind::kAbsent) {
        throw ParamError(key.path, "is read only by " + who(key.scope) + ", not by " + who(adapter));
      }
      continue;
    }
    KeyValues::Value value;
    value.scope = key.scope;
    value.number = key.default_value;
    if (key.has_default_text) value.text = key.default_text;
    if (v.kind == Kind::kAbsent) {
      if (key.required) throw ParamError(key.path, "is required: " + key.doc);
      out.values_.emplace(key.path, std::move(value));
      continue;
    }
    value.given = true;
    switch (key.kind) {
      case FDCC_PARAM_NUMBER:
        if (v.kind != Kind::kNumber) throw ParamError(key.path, "must be a number");
        check_number(key, key.path, v.number);
        value.number = v.number;
        break;
      case FDCC_PARAM_FLAG:
        if (v.kind != Kind::kFlag) throw ParamError(key.path, "must be true or false");
        value.number = v.flag ? 1.0 : 0.0;
        break;
      case FDCC_PARAM_LIST:
        if (v.kind != Kind::kList || v.items.empty()) throw ParamError(key.path, "must be a non-empty list");
        for (const ParamValue& item : v.items) {
          if (key.item_kind == FDCC_PARAM_NUMBER) {
            if (item.kind != Kind::kNumber) throw ParamError(key.path, "must contain only numbers");
            check_number(key, key.path, item.number);
            value.numbers.push_back(item.number);
          } else {
            if (item.kind != Kind::kText || item.text.empty()) throw ParamError(key.path, "must contain only names");
            for (const std::string& seen : value.texts) {
              if (seen == item.text) throw ParamError(key.path, "lists '" + item.text + "' twice");
            }
            value.texts.push_back(item.text);
          }
        }
        break;
      default:  // text, choice
        value.text = text_of(key, key.path, v);
        break;
    }
    out.values_.emplace(key.path, std::move(value));
  }
  return out;
}

}  // namespace fdcc_bridge
