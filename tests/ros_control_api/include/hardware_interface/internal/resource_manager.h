// Stand-in for ros_control's hardware_interface/internal/resource_manager.h (tests only).
#pragma once

#include <hardware_interface/internal/demangle_symbol.h>
#include <ros/console.h>

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace hardware_interface {

class ResourceManagerBase {
 public:
  virtual ~ResourceManagerBase() = default;
};

/// Handles by name.
template <class ResourceHandle>
class ResourceManager : public ResourceManagerBase {
 public:
  typedef ResourceManager<ResourceHandle> ResourceManagerType;

  std::vector<std::string> getNames() const {
    std::vector<std::string> names;
    names.reserve(resource_map_.size());
    for (const auto& entry : resource_map_) names.push_back(entry.first);
    return names;
  }

  void registerHandle(const ResourceHandle& handle) {
    auto found = resource_map_.find(handle.getName());
    if (found != resource_map_.end()) {
      ROS_WARN_STREAM("Replacing previously registered handle '" << handle.getName() << "' in '"
                                                                  << internal::demangledTypeName(*this) << "'.");
      found->second = handle;
      return;
    }
    resource_map_.emplace(handle.getName(), handle);
  }

  /// Throws std::logic_error for an unknown name.
  ResourceHandle getHandle(const std::string& name) {
    auto found = resource_map_.find(name);
    if (found == resource_map_.end()) {
      throw std::logic_error("Could not find resource '" + name + "' in '" + internal::demangledTypeName(*this) +
                             "'.");
    }
    return found->second;
  }

 protected:
  typedef std::map<std::string, ResourceHandle> ResourceMap;
  ResourceMap resource_map_;
};

}  // namespace hardware_interface
