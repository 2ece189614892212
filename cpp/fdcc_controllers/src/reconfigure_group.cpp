#include "fdcc_controllers/reconfigure_group.h"

#include <dynamic_reconfigure/ConfigDescription.h>
#include <ros/console.h>

#include <fdcc/fdcc.h>

#include <cmath>
#include <limits>
#include <utility>

namespace fdcc_controllers {

namespace {

dynamic_reconfigure::GroupState default_group_state() {
  dynamic_reconfigure::GroupState g;
  g.name = "Default";
  g.state = true;
  g.id = 0;
  g.parent = 0;
  return g;
}

/// One value per entry, each in the list of its type.
dynamic_reconfigure::Config config_of(const std::vector<ReconfigureGroup::Entry>& entries,
                                      double (*pick)(const ReconfigureGroup::Entry&)) {
  dynamic_reconfigure::Config c;
  for (const auto& e : entries) {
    const double v = pick(e);
    if (e.kind == FDCC_PARAM_FLAG) {
      dynamic_reconfigure::BoolParameter b;
      b.name = e.name;
      b.value = v != 0.0;
      c.bools.push_back(b);
    } else if (e.kind == FDCC_PARAM_COUNT) {
      dynamic_reconfigure::IntParameter i;
      i.name = e.name;
      // An int's range: a count's infinite end is the largest int.
      i.value = std::isfinite(v) ? static_cast<int>(v) : std::numeric_limits<int>::max();
      c.ints.push_back(i);
    } else {
      dynamic_reconfigure::DoubleParameter d;
      d.name = e.name;
      d.value = v;
      c.doubles.push_back(d);
    }
  }
  c.groups.push_back(default_group_state());
  return c;
}

const char* type_of(int32_t kind) {
  return kind == FDCC_PARAM_FLAG ? "bool" : kind == FDCC_PARAM_COUNT ? "int" : "double";
}

/// Every value of a request, of any type, by name.
std::vector<std::pair<std::string, double>> values_of(const dynamic_reconfigure::Config& c) {
  std::vector<std::pair<std::string, double>> values;
  for (const auto& d : c.doubles) values.emplace_back(d.name, d.value);
  for (const auto& i : c.ints) values.emplace_back(i.name, i.value);
  for (const auto& b : c.bools) values.emplace_back(b.name, b.value ? 1.0 : 0.0);
  return values;
}

}  // namespace

ReconfigureGroup::ReconfigureGroup(const ros::NodeHandle& nh, std::vector<Entry> entries, std::mutex& mutex,
                                   Apply apply)
    : nh_(nh), entries_(std::move(entries)), mutex_(mutex), apply_(std::move(apply)) {
  dynamic_reconfigure::ConfigDescription description;
  dynamic_reconfigure::Group group;
  group.name = "Default";
  group.parent = 0;
  group.id = 0;
  for (const auto& e : entries_) {
    dynamic_reconfigure::ParamDescription p;
    p.name = e.name;
    p.type = type_of(e.kind);
    p.level = 0;
    p.description = e.description;
    group.parameters.push_back(p);
  }
  description.groups.push_back(group);
  description.min = config_of(entries_, [](const Entry& e) { return e.min; });
  description.max = config_of(entries_, [](const Entry& e) { return e.max; });
  {
    std::lock_guard<std::mutex> lock(mutex_);
    description.dflt = current();
  }
  descriptions_ = nh_.advertise<dynamic_reconfigure::ConfigDescription>("parameter_descriptions", 1, true);
  descriptions_.publish(description);
  updates_ = nh_.advertise<dynamic_reconfigure::Config>("parameter_updates", 1, true);
  publish_current();
  service_ = nh_.advertiseService("set_parameters", &ReconfigureGroup::on_set, this);
}

dynamic_reconfigure::Config ReconfigureGroup::current() const {
  return config_of(entries_, [](const Entry& e) { return *e.value; });
}

void ReconfigureGroup::publish_current() {
  dynamic_reconfigure::Config c;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    c = current();
  }
  for (const auto& d : c.doubles) nh_.setParam(d.name, d.value);
  for (const auto& i : c.ints) nh_.setParam(i.name, i.value);
  for (const auto& b : c.bools) nh_.setParam(b.name, static_cast<bool>(b.value));
  updates_.publish(c);
}

bool ReconfigureGroup::on_set(dynamic_reconfigure::Reconfigure::Request& req,
                              dynamic_reconfigure::Reconfigure::Response& res) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<double> before;
    for (const auto& e : entries_) before.push_back(*e.value);
    std::string why;
    bool ok = true;
    for (const auto& [name, value] : values_of(req.config)) {
      bool known = false;
      for (auto& e : entries_) {
        if (e.name != name) continue;
        known = true;
        if (!std::isfinite(value) || value < e.min || value > e.max) {
          why = name + " = " + std::to_string(value) + " is outside [" + std::to_string(e.min) + ", " +
                std::to_string(e.max) + "]";
          ok = false;
        } else {
          *e.value = value;
        }
      }
      if (!known) ROS_WARN("%s: no parameter '%s' to reconfigure", nh_.getNamespace().c_str(), name.c_str());
    }
    if (ok) ok = apply_(why);
    if (!ok) {
      for (std::size_t i = 0; i < entries_.size(); ++i) *entries_[i].value = before[i];
      ROS_WARN("%s: reconfiguration rejected, parameters unchanged: %s", nh_.getNamespace().c_str(), why.c_str());
    }
    res.config = current();
  }
  publish_current();
  return true;
}

}  // namespace fdcc_controllers
