// reconfigure_group.h: a dynamic_reconfigure server for a group of
// parameters in one namespace (e.g. stiffness/trans_x ... rot_z; numbers
// as doubles, counts as ints, flags as bools), speaking
// the dynamic_reconfigure protocol (set_parameters service, latched
// parameter_descriptions and parameter_updates), so rqt_reconfigure and
// `dynparam` work. Written by hand because the groups are the FZI YAML
// namespaces, which generated Config classes cannot express.
#pragma once

#include <dynamic_reconfigure/Config.h>
#include <dynamic_reconfigure/Reconfigure.h>
#include <ros/node_handle.h>
#include <ros/publisher.h>
#include <ros/service_server.h>

#include <cstdint>

#include <functional>
#include <mutex>
#include <string>
#include <vector>

namespace fdcc_controllers {

class ReconfigureGroup {
 public:
  struct Entry {
    std::string name;         ///< parameter name inside the namespace
    std::string description;  ///< shown by rqt_reconfigure
    double min;
    double max;
    double* value;  ///< the live value (guarded by the mutex given to the constructor)
    int32_t kind;   ///< FDCC_PARAM_NUMBER (a double), _COUNT (an int) or _FLAG (a bool)
  };
  /// Called with the mutex held after new values were written through the
  /// entries' pointers; returns false (and says why) to roll them back.
  using Apply = std::function<bool(std::string& why)>;

  /// Serves the entries under nh's namespace. Not real-time safe.
  ReconfigureGroup(const ros::NodeHandle& nh, std::vector<Entry> entries, std::mutex& mutex, Apply apply);

  /// Publishes the values as they are (after a change not made through
  /// this server); takes the mutex.
  void publish_current();

 private:
  bool on_set(dynamic_reconfigure::Reconfigure::Request& req, dynamic_reconfigure::Reconfigure::Response& res);
  dynamic_reconfigure::Config current() const;

  ros::NodeHandle nh_;
  std::vector<Entry> entries_;
  std::mutex& mutex_;
  Apply apply_;
  ros::Publisher descriptions_;
  ros::Publisher updates_;
  ros::ServiceServer service_;
};

}  // namespace fdcc_controllers
